//! A picture of where two images differ, for a student or instructor to open.

use framebuffer::{Image, Mask};

use crate::error::{check_shapes, CompareError};

/// Heat-map colour of a pixel the mask exempts: pure blue, which the black–red–yellow–white ramp never
/// produces.
pub const HEAT_EXEMPT: [f32; 4] = [0.0, 0.0, 1.0, 1.0];

/// Heat-map colour of a pixel with a NaN or infinite channel in either image: magenta, also off the ramp.
pub const HEAT_NON_FINITE: [f32; 4] = [1.0, 0.0, 1.0, 1.0];

/// The smallest scale the log part of the ramp divides by: one 16-bit code. Below it the images' own
/// storage cannot tell values apart, and an exact tolerance (`scale = 0`) would otherwise put every error
/// at white.
const MIN_LOG_SCALE: f64 = 1.0 / 65535.0;

/// An opaque image of `err = max over c of |actual[c] - expected[c]|` per pixel, coloured relative to
/// `scale` (normally the tolerance's `max_abs`):
///
/// - `err = 0`: black;
/// - `0 < err <= scale`: dark red to red, `r = 0.25 + 0.75 * err / scale`, so a within-tolerance
///   difference is visible but dim;
/// - `err > scale`: red → yellow → white on a log scale, `u = ln(err / s) / ln(1 / s)` with
///   `s = max(scale, 1/65535)`, clamped to `[0, 1]`: red at `u = 0`, yellow at `u = 1/2`, white at `u = 1`
///   (an error of 1.0). Each step of the ramp is a constant factor of error, so a 10× and a 100× overshoot
///   look different.
///
/// Exempt pixels are [`HEAT_EXEMPT`], non-finite ones [`HEAT_NON_FINITE`]. The values are display colours,
/// not linear radiance: [`framebuffer::write_rgba16_png`] stores them as they are, so a viewer shows exactly
/// these colours.
pub fn heat_map(expected: &Image, actual: &Image, mask: &Mask, scale: f32) -> Result<Image, CompareError> {
    check_shapes(expected, actual, mask)?;
    let pixels = expected
        .pixels
        .iter()
        .zip(&actual.pixels)
        .zip(&mask.flags)
        .map(|((e, a), &flags)| {
            if flags != 0 {
                HEAT_EXEMPT
            } else if !e.iter().chain(a).all(|v| v.is_finite()) {
                HEAT_NON_FINITE
            } else {
                // f64, as in `compare`, so a pixel is red here exactly when `compare` calls it within tolerance.
                let err = (0..4).map(|c| (f64::from(a[c]) - f64::from(e[c])).abs()).fold(0.0, f64::max);
                ramp(err, f64::from(scale))
            }
        })
        .collect();
    Ok(Image { width: expected.width, height: expected.height, pixels })
}

/// The colour of a finite error `err >= 0` relative to `scale`; see [`heat_map`].
fn ramp(err: f64, scale: f64) -> [f32; 4] {
    if err == 0.0 {
        return [0.0, 0.0, 0.0, 1.0];
    }
    if err <= scale {
        return [(0.25 + 0.75 * err / scale) as f32, 0.0, 0.0, 1.0];
    }
    let s = scale.max(MIN_LOG_SCALE);
    let u = if s >= 1.0 { 1.0 } else { ((err / s).ln() / (1.0 / s).ln()).clamp(0.0, 1.0) as f32 };
    if u <= 0.5 {
        [1.0, 2.0 * u, 0.0, 1.0]
    } else {
        [1.0, 1.0, 2.0 * u - 1.0, 1.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use framebuffer::Exemption;

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[test]
    fn ramp_marks_tolerance_red_geometric_midpoint_yellow_and_full_error_white() {
        let scale = 0.01;
        assert_eq!(ramp(0.0, scale), [0.0, 0.0, 0.0, 1.0]);
        assert!(close(ramp(0.005, scale), [0.625, 0.0, 0.0, 1.0]));
        assert_eq!(ramp(scale, scale), [1.0, 0.0, 0.0, 1.0]);
        // sqrt(0.01) = 0.1 lies halfway, in log terms, between the tolerance and an error of 1.
        assert!(close(ramp(0.1, scale), [1.0, 1.0, 0.0, 1.0]), "{:?}", ramp(0.1, scale));
        assert!(close(ramp(1.0, scale), [1.0, 1.0, 1.0, 1.0]));
        assert!(close(ramp(5.0, scale), [1.0, 1.0, 1.0, 1.0]));
        // An exact tolerance: the smallest error is already over it, so red, not white.
        assert!(close(ramp(1.0 / 65535.0, 0.0), [1.0, 0.0, 0.0, 1.0]));
    }

    #[test]
    fn heat_map_colours_each_kind_of_pixel() {
        let expected = Image::new(2, 2, [0.5, 0.5, 0.5, 1.0]);
        let mut actual = expected.clone();
        actual.set(1, 0, [0.5, 0.5, 0.75, 1.0]);
        actual.set(0, 1, [f32::NAN, 0.5, 0.5, 1.0]);
        actual.set(1, 1, [0.0; 4]);
        let mut mask = Mask::none(2, 2);
        mask.exempt(1, 1, Exemption::Coverage);
        let map = heat_map(&expected, &actual, &mask, 0.25).unwrap();
        assert_eq!((map.width, map.height), (2, 2));
        assert_eq!(map.get(0, 0), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(map.get(1, 0), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(map.get(0, 1), HEAT_NON_FINITE);
        assert_eq!(map.get(1, 1), HEAT_EXEMPT);
    }
}
