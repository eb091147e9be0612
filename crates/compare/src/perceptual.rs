//! A perceptual score: NVIDIA's FLIP, which weighs a difference by how visible it is to a viewer rather
//! than by its size in numbers. It is separate from [`crate::compare`] because it costs far more.

use framebuffer::{Image, Mask};
use serde::{Deserialize, Serialize};

use crate::error::{check_shapes, CompareError};
use crate::HEAT_EXEMPT;

/// FLIP statistics over the compared (non-exempt) pixels. FLIP errors lie in `[0, 1]`; 0 means the viewer
/// sees no difference.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PerceptualScore {
    /// `sum of flip[i] / n` over the `n` compared pixels; 0 if there are none. The FLIP authors' advice for a
    /// single number.
    pub mean: f32,
    /// The 99th percentile by nearest rank: the `ceil(0.99 n)`-th smallest FLIP error; a small, intensely
    /// wrong region shows here when the mean hides it. 0 if there are none.
    pub p99: f32,
    /// The largest FLIP error of a compared pixel; 0 if there are none.
    pub max: f32,
    /// `n`, the number of compared pixels the statistics cover.
    pub pixels: usize,
}

/// A FLIP score and the per-pixel FLIP error as a picture.
#[derive(Clone, Debug, PartialEq)]
pub struct Perceptual {
    /// The statistics, for reports.
    pub score: PerceptualScore,
    /// The FLIP error map through FLIP's magma colour map (near-black = no visible difference, pale yellow =
    /// maximal), exempt pixels [`HEAT_EXEMPT`]; opaque display colours, stored as they are by
    /// [`framebuffer::write_rgba16_png`].
    pub heat_map: Image,
}

/// Runs FLIP on the colour of the two images and pools its error over the pixels `mask` does not exempt.
///
/// FLIP judges what a viewer sees, so each image is first put on a display: linear RGB clamped to `[0, 1]`,
/// sRGB-encoded, rounded to 8 bits (NaN shows as 0). Alpha is not seen; coverage differences are counted by
/// [`crate::compare`]. The viewing condition is FLIP's default, [`nv_flip::DEFAULT_PIXELS_PER_DEGREE`]
/// (about 67 pixels per degree: a 0.7 m wide 4K monitor seen from 0.7 m).
///
/// Cost: about 0.25 s per 256x256 pair on one core (FLIP's C++, built here without OpenMP; measured by the
/// timing test), some 15 times [`crate::compare`]'s, which is why it is a separate call: run it on failures
/// and for reports, not on every pair of a test run.
///
/// Errors as [`crate::compare`] does on shape mismatches.
pub fn perceptual(expected: &Image, actual: &Image, mask: &Mask) -> Result<Perceptual, CompareError> {
    check_shapes(expected, actual, mask)?;
    let (width, height) = (expected.width, expected.height);
    if width == 0 || height == 0 {
        // FLIP's filters have nothing to work on; an empty image has no visible difference.
        let score = PerceptualScore { mean: 0.0, p99: 0.0, max: 0.0, pixels: 0 };
        return Ok(Perceptual { score, heat_map: Image::new(width, height, [0.0; 4]) });
    }

    let error_map = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(width, height, &to_display_rgb8(expected)),
        nv_flip::FlipImageRgb8::with_data(width, height, &to_display_rgb8(actual)),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let errors = error_map.to_vec();
    let colours = error_map.apply_color_lut(&nv_flip::magma_lut()).to_vec();

    let mut compared: Vec<f32> =
        errors.iter().zip(&mask.flags).filter(|(_, &flags)| flags == 0).map(|(&e, _)| e).collect();
    let score = pool(&mut compared);

    let pixels = colours
        .chunks_exact(3)
        .zip(&mask.flags)
        .map(|(rgb, &flags)| match flags {
            0 => [rgb[0], rgb[1], rgb[2], 255].map(|c| c as f32 / 255.0),
            _ => HEAT_EXEMPT,
        })
        .collect();
    Ok(Perceptual { score, heat_map: Image { width, height, pixels } })
}

/// Mean, nearest-rank 99th percentile and maximum of `values` (sorted in place).
fn pool(values: &mut [f32]) -> PerceptualScore {
    let n = values.len();
    if n == 0 {
        return PerceptualScore { mean: 0.0, p99: 0.0, max: 0.0, pixels: 0 };
    }
    values.sort_unstable_by(f32::total_cmp);
    let mean = (values.iter().map(|&v| f64::from(v)).sum::<f64>() / n as f64) as f32;
    let rank = (0.99 * n as f64).ceil() as usize;
    PerceptualScore { mean, p99: values[rank.clamp(1, n) - 1], max: values[n - 1], pixels: n }
}

/// The image as an 8-bit sRGB display would show it, RGB only, row-major.
fn to_display_rgb8(image: &Image) -> Vec<u8> {
    image.pixels.iter().flat_map(|p| [p[0], p[1], p[2]].map(encode_srgb8)).collect()
}

/// `round(255 * srgb(clamp(v, 0, 1)))` with the sRGB transfer function (IEC 61966-2-1); NaN → 0.
fn encode_srgb8(v: f32) -> u8 {
    if v.is_nan() {
        return 0;
    }
    let v = v.clamp(0.0, 1.0);
    let encoded = if v <= 0.003_130_8 { 12.92 * v } else { 1.055 * v.powf(1.0 / 2.4) - 0.055 };
    (encoded * 255.0).round() as u8
}

#[cfg(test)]
mod tests {
    use super::*;
    use framebuffer::Exemption;
    use std::time::Instant;

    /// A smooth, lit-sphere-like 256x256 test picture, so FLIP sees realistic frequencies.
    fn gradient(size: u32) -> Image {
        let mut image = Image::new(size, size, [0.0; 4]);
        for y in 0..size {
            for x in 0..size {
                let (u, v) = (x as f32 / size as f32, y as f32 / size as f32);
                image.set(x, y, [u, v, 0.5 * (u + v), 1.0]);
            }
        }
        image
    }

    #[test]
    fn srgb_encoding_matches_known_codes() {
        assert_eq!([0.0, 1.0, 0.5, 0.2159, -1.0, 7.0, f32::NAN].map(encode_srgb8), [0, 255, 188, 128, 0, 255, 0]);
    }

    #[test]
    fn identical_images_score_zero() {
        let image = gradient(64);
        let p = perceptual(&image, &image, &Mask::none(64, 64)).unwrap();
        assert_eq!(p.score, PerceptualScore { mean: 0.0, p99: 0.0, max: 0.0, pixels: 64 * 64 });
        // Magma's first entry, for an error of 0, is the near-black (0, 0, 4).
        assert_eq!(p.heat_map.get(10, 10), [0.0, 0.0, 4.0 / 255.0, 1.0]);
        // FLIP's filters clamp at the border, so even a single pixel works.
        let (black, white) = (Image::new(1, 1, [0.0, 0.0, 0.0, 1.0]), Image::new(1, 1, [1.0; 4]));
        let p = perceptual(&black, &white, &Mask::none(1, 1)).unwrap();
        assert!(p.score.mean > 0.5 && p.score.pixels == 1, "{:?}", p.score);
    }

    #[test]
    fn a_visible_square_scores_in_the_tail_and_the_mask_removes_it() {
        let expected = gradient(64);
        let mut actual = expected.clone();
        for y in 20..30 {
            for x in 20..30 {
                actual.set(x, y, [1.0, 0.0, 0.0, 1.0]);
            }
        }
        let p = perceptual(&expected, &actual, &Mask::none(64, 64)).unwrap();
        // 100 of 4096 pixels (2.4%) differ strongly: the 99th percentile sits in them, the mean is small.
        assert!(p.score.p99 > 0.5, "{:?}", p.score);
        assert!(p.score.mean > 0.0 && p.score.mean < 0.1, "{:?}", p.score);
        assert!(p.score.max <= 1.0);
        assert_ne!(p.heat_map.get(25, 25), p.heat_map.get(5, 5));

        let mut mask = Mask::none(64, 64);
        for y in 16..34 {
            for x in 16..34 {
                mask.exempt(x, y, Exemption::Depth);
            }
        }
        let masked = perceptual(&expected, &actual, &mask).unwrap();
        assert_eq!(masked.score.pixels, 64 * 64 - 18 * 18);
        assert!(masked.score.p99 < p.score.p99, "{:?} vs {:?}", masked.score, p.score);
        assert_eq!(masked.heat_map.get(25, 25), HEAT_EXEMPT);
    }

    #[test]
    fn nearest_rank_percentile() {
        let mut values: Vec<f32> = (1..=200).rev().map(|i| i as f32 / 200.0).collect();
        let s = pool(&mut values);
        // ceil(0.99 * 200) = 198th smallest of 1/200 .. 200/200.
        assert_eq!((s.p99, s.max, s.pixels), (198.0 / 200.0, 1.0, 200));
        assert!((s.mean - 100.5 / 200.0).abs() < 1e-6);
    }

    #[test]
    fn timing_of_flip_and_compare_on_256x256() {
        let expected = gradient(256);
        let mut actual = expected.clone();
        actual.set(100, 100, [0.0, 1.0, 0.0, 1.0]);
        let mask = Mask::none(256, 256);
        let start = Instant::now();
        let p = perceptual(&expected, &actual, &mask).unwrap();
        let flip_time = start.elapsed();
        let start = Instant::now();
        let c = crate::compare(&expected, &actual, &mask, &crate::Tolerance::exact()).unwrap();
        let compare_time = start.elapsed();
        eprintln!("256x256: perceptual (FLIP) {flip_time:?}, compare {compare_time:?}");
        assert!(p.score.max > 0.0);
        assert_eq!(c.over_tolerance, 1);
    }
}
