//! NaN and infinite pixels: a submission's image that has them is infinitely wrong, and says where.

use framebuffer::Image;
use outcome::NonFinite;

/// NaN or infinite pixels of `image` (any channel), with the first in row order.
pub fn non_finite(image: &Image) -> Option<NonFinite> {
    let mut found: Option<NonFinite> = None;
    for (i, p) in image.pixels.iter().enumerate() {
        if p.iter().any(|v| !v.is_finite()) {
            let entry = found
                .get_or_insert(NonFinite { count: 0, first: ((i as u32) % image.width, (i as u32) / image.width) });
            entry.count += 1;
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_pixels_are_counted_from_the_first() {
        let mut image = Image::new(4, 3, [0.5, 0.5, 0.5, 1.0]);
        assert_eq!(non_finite(&image), None);
        image.set(2, 1, [f32::NAN, 0.0, 0.0, 1.0]);
        image.set(1, 2, [0.0, f32::INFINITY, 0.0, 1.0]);
        assert_eq!(non_finite(&image), Some(NonFinite { count: 2, first: (2, 1) }));
    }
}
