//! How far apart two renders of a scene are, for naming a mistake: the RMS difference over the pixels
//! the reference compares, all four channels. Two NaNs at the same place agree (a mistake that makes
//! NaN is recognised by its NaNs); a NaN against a number counts as a difference of 1.

use framebuffer::{Image, Mask};

/// Sum of squared channel differences and the number of channel samples, over pixels `mask` compares.
pub fn squared(a: &Image, b: &Image, mask: &Mask) -> (f64, u64) {
    let (mut sum, mut n) = (0.0f64, 0u64);
    if a.pixels.len() != b.pixels.len() {
        return (f64::INFINITY, 1);
    }
    for (i, (pa, pb)) in a.pixels.iter().zip(&b.pixels).enumerate() {
        let (x, y) = ((i as u32) % a.width, (i as u32) / a.width);
        if mask.is_exempt(x, y) {
            continue;
        }
        for c in 0..4 {
            let (u, v) = (pa[c], pb[c]);
            let d = match (u.is_finite(), v.is_finite()) {
                (true, true) => (f64::from(u) - f64::from(v)).clamp(-4.0, 4.0),
                (false, false) if u.is_nan() == v.is_nan() => 0.0,
                _ => 1.0,
            };
            sum += d * d;
        }
        n += 4;
    }
    (sum, n)
}

/// RMS over several scenes' `(sum, n)` pairs.
pub fn rms(parts: impl IntoIterator<Item = (f64, u64)>) -> f64 {
    let (sum, n) = parts.into_iter().fold((0.0, 0u64), |(s, k), (a, b)| (s + a, k + b));
    if n == 0 {
        0.0
    } else {
        (sum / n as f64).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_counts_compared_pixels_and_matches_nans() {
        let a = Image::new(2, 1, [0.5, 0.5, 0.5, 1.0]);
        let mut b = a.clone();
        b.set(0, 0, [0.7, 0.5, 0.5, 1.0]);
        let (s, n) = squared(&a, &b, &Mask::none(2, 1));
        assert_eq!(n, 8);
        assert!((rms([(s, n)]) - (0.04f64 / 8.0).sqrt()).abs() < 1e-7);
        let mut mask = Mask::none(2, 1);
        mask.exempt(0, 0, framebuffer::Exemption::Coverage);
        assert_eq!(squared(&a, &b, &mask), (0.0, 4));
        let mut x = a.clone();
        let mut y = a.clone();
        x.set(1, 0, [f32::NAN, 0.5, 0.5, 1.0]);
        assert_eq!(squared(&x, &a, &Mask::none(2, 1)).0, 1.0);
        y.set(1, 0, [f32::NAN, 0.5, 0.5, 1.0]);
        assert_eq!(squared(&x, &y, &Mask::none(2, 1)).0, 0.0);
    }
}
