//! The numbers of a comparison: per-channel error statistics over the pixels the mask leaves in, the counts
//! a verdict needs, and the worst pixels.

use framebuffer::{Exemption, Image, Mask};
use serde::{Deserialize, Serialize};

use crate::error::{check_shapes, CompareError};
use crate::json_float;
use crate::Tolerance;

/// How many of the worst pixels a [`Comparison`] keeps: enough to see a pattern in a report, few enough to
/// read.
pub const WORST_PIXELS: usize = 8;

/// Alpha difference above which a pixel is a coverage mismatch. Alpha is 1 where a fragment was written and
/// 0 where the clear colour remains, so a difference over one half means one image has a fragment there and
/// the other has none, whatever blending did to the rest.
pub const COVERAGE_ALPHA_THRESHOLD: f32 = 0.5;

/// Pixels the mask exempted, by reason. A pixel exempt for both reasons counts once in `total` and once in
/// each reason.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ExemptCounts {
    /// Pixels exempt for any reason.
    pub total: usize,
    /// Pixels exempt for [`Exemption::Coverage`].
    pub coverage: usize,
    /// Pixels exempt for [`Exemption::Depth`].
    pub depth: usize,
}

/// One differing pixel: where it is, both values, and its error.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PixelError {
    /// Column, from the left.
    pub x: u32,
    /// Row, from the top.
    pub y: u32,
    /// The expected (reference) linear RGBA value.
    #[serde(with = "json_float::rgba")]
    pub expected: [f32; 4],
    /// The actual linear RGBA value; may be NaN or infinite.
    #[serde(with = "json_float::rgba")]
    pub actual: [f32; 4],
    /// `max over c of |actual[c] - expected[c]|`; infinity when either value has a non-finite channel.
    #[serde(with = "json_float::scalar")]
    pub error: f32,
}

/// The result of comparing an actual image with an expected one under a [`Tolerance`].
///
/// "Compared pixels" are those the mask does not exempt. The statistics `max_abs` and `rmse` are taken over
/// the compared pixels whose values are all finite in both images (`compared - non_finite` of them), so one
/// NaN cannot poison them; non-finite pixels are counted in `non_finite` and in `over_tolerance` instead.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// The tolerance the pixels were judged against.
    pub tolerance: Tolerance,
    /// Width of both images.
    pub width: u32,
    /// Height of both images.
    pub height: u32,
    /// Pixels the mask does not exempt: `width * height - exempt.total`.
    pub compared: usize,
    /// Pixels the mask exempts, by reason.
    pub exempt: ExemptCounts,
    /// Per channel (R, G, B, A): `max over finite compared pixels of |actual - expected|`; 0 if there are none.
    pub max_abs: [f32; 4],
    /// Per channel (R, G, B, A): `sqrt(sum of (actual - expected)^2 / n)` over the `n` finite compared pixels;
    /// 0 if there are none.
    pub rmse: [f32; 4],
    /// Compared pixels with `|actual[c] - expected[c]| > tolerance.max_abs` for some channel `c`, or with a
    /// non-finite value.
    pub over_tolerance: usize,
    /// Compared pixels whose alpha differs by more than [`COVERAGE_ALPHA_THRESHOLD`]: one image drew a
    /// fragment there and the other did not.
    pub coverage_mismatches: usize,
    /// Compared pixels with a NaN or infinite channel in either image.
    pub non_finite: usize,
    /// Up to [`WORST_PIXELS`] compared pixels with a non-zero error, worst first; equal errors in row-major
    /// order (top row first, then left to right), so the list is the same on every run.
    pub worst: Vec<PixelError>,
    /// Exempt pixels that both images cover (alpha ≥ [`COVERAGE_ALPHA_THRESHOLD`] in each): their colour
    /// is checked too. An exempt pixel only one image covers is a coverage flip, which the mask allows.
    #[serde(default)]
    pub exempt_covered: usize,
    /// Exempt pixels both images cover whose colour is over tolerance of the expected one (or non-finite)
    /// and of every alternative given for the pixel: "exempt and differing". Each fails the comparison,
    /// so an exemption can never hide a wrong colour.
    #[serde(default)]
    pub exempt_differing: usize,
    /// Exempt pixels both images cover whose colour is over tolerance of the expected one but within it
    /// of an alternative (another surface a conforming GPU may show there, e.g. across a crease): allowed.
    #[serde(default)]
    pub exempt_alternative: usize,
    /// The exempt pixel both images cover with the largest non-zero error against its expected colour
    /// (the first in row-major order among equals), over tolerance or not, leaving out those an
    /// alternative accepts; `None` if none differs.
    #[serde(default)]
    pub exempt_worst: Option<PixelError>,
}

impl Comparison {
    /// Whether every compared pixel, and every exempt pixel both images cover, is within tolerance
    /// (`over_tolerance == 0` and `exempt_differing == 0`).
    pub fn passed(&self) -> bool {
        self.over_tolerance == 0 && self.exempt_differing == 0
    }

    /// The largest per-channel maximum error, `max over c of max_abs[c]` (finite pixels only).
    pub fn max_error(&self) -> f32 {
        self.max_abs.iter().copied().fold(0.0, f32::max)
    }

    /// The largest per-channel RMSE, `max over c of rmse[c]`.
    pub fn max_rmse(&self) -> f32 {
        self.rmse.iter().copied().fold(0.0, f32::max)
    }
}

/// Compares `actual` with `expected` pixel by pixel on linear float values and judges each compared pixel
/// against `tolerance`. A pixel `mask` exempts is left out of the statistics and of `over_tolerance`; where
/// both images cover it, its colour is still judged, into `exempt_differing`. See [`Comparison`] for what
/// each figure is. The same as [`compare_with`] without alternatives.
///
/// Differences are computed in f64 (exact for f32 inputs), so a difference that equals `max_abs` passes and
/// one a single f32 step larger fails. Never panics on NaN or infinite values.
///
/// Errors if the images differ in size (naming both), the mask is of another size, a buffer's length
/// disagrees with its dimensions, or the tolerance is negative or not finite.
pub fn compare(
    expected: &Image,
    actual: &Image,
    mask: &Mask,
    tolerance: &Tolerance,
) -> Result<Comparison, CompareError> {
    compare_with(expected, &[], actual, mask, tolerance)
}

/// [`compare`], where an exempt pixel both images cover may also match one of `alternatives`: (row-major
/// pixel index, RGBA) pairs sorted by index, the other colours a conforming renderer may show there
/// (another surface that could win the pixel). A pixel that matches neither its expected colour nor an
/// alternative is exempt and differing; one that matches an alternative only counts in
/// `exempt_alternative`. Alternatives of pixels the mask does not exempt are ignored.
pub fn compare_with(
    expected: &Image,
    alternatives: &[(u32, [f32; 4])],
    actual: &Image,
    mask: &Mask,
    tolerance: &Tolerance,
) -> Result<Comparison, CompareError> {
    check_shapes(expected, actual, mask)?;
    if !tolerance.is_valid() {
        return Err(CompareError::InvalidTolerance { name: tolerance.name.clone(), max_abs: tolerance.max_abs });
    }
    let max_abs_allowed = f64::from(tolerance.max_abs);
    let width = expected.width as usize;

    let mut exempt = ExemptCounts::default();
    let mut max_abs = [0.0f64; 4];
    let mut sum_sq = [0.0f64; 4];
    let mut finite = 0usize;
    let mut over_tolerance = 0;
    let mut coverage_mismatches = 0;
    let mut non_finite = 0;
    // (error, row-major index) of every differing pixel; the worst few are selected at the end.
    let mut differing: Vec<(f64, usize)> = Vec::new();
    let (mut exempt_covered, mut exempt_differing, mut exempt_alternative) = (0, 0, 0);
    let mut exempt_worst: Option<(f64, usize)> = None;

    for (i, (e, a)) in expected.pixels.iter().zip(&actual.pixels).enumerate() {
        if mask.flags[i] != 0 {
            exempt.total += 1;
            exempt.coverage += usize::from(mask.has(i, Exemption::Coverage));
            exempt.depth += usize::from(mask.has(i, Exemption::Depth));
            // NaN alpha is not "covered" here; a non-finite colour on a covered pixel is an error.
            let covered = |p: &[f32; 4]| p[3] >= COVERAGE_ALPHA_THRESHOLD;
            if covered(e) && covered(a) {
                exempt_covered += 1;
                let error = pixel_error(e, a);
                if error > max_abs_allowed {
                    let first = alternatives.partition_point(|&(p, _)| (p as usize) < i);
                    let others = alternatives[first..].iter().take_while(|&&(p, _)| p as usize == i);
                    if others.into_iter().any(|(_, alt)| pixel_error(alt, a) <= max_abs_allowed) {
                        exempt_alternative += 1;
                        continue;
                    }
                    exempt_differing += 1;
                }
                if error > 0.0 && exempt_worst.is_none_or(|(w, _)| error > w) {
                    exempt_worst = Some((error, i));
                }
            }
            continue;
        }
        if !e.iter().chain(a).all(|v| v.is_finite()) {
            non_finite += 1;
            over_tolerance += 1;
            differing.push((f64::INFINITY, i));
            continue;
        }
        let diff: [f64; 4] = std::array::from_fn(|c| (f64::from(a[c]) - f64::from(e[c])).abs());
        let error = diff.iter().copied().fold(0.0, f64::max);
        finite += 1;
        for c in 0..4 {
            max_abs[c] = max_abs[c].max(diff[c]);
            sum_sq[c] += diff[c] * diff[c];
        }
        over_tolerance += usize::from(error > max_abs_allowed);
        coverage_mismatches += usize::from(diff[3] > f64::from(COVERAGE_ALPHA_THRESHOLD));
        if error > 0.0 {
            differing.push((error, i));
        }
    }

    let rmse = sum_sq.map(|s| if finite == 0 { 0.0 } else { (s / finite as f64).sqrt() as f32 });
    let worst = worst_first(differing)
        .into_iter()
        .map(|(error, i)| PixelError {
            x: (i % width) as u32,
            y: (i / width) as u32,
            expected: expected.pixels[i],
            actual: actual.pixels[i],
            error: error as f32,
        })
        .collect();

    Ok(Comparison {
        tolerance: tolerance.clone(),
        width: expected.width,
        height: expected.height,
        compared: expected.pixels.len() - exempt.total,
        exempt,
        max_abs: max_abs.map(|m| m as f32),
        rmse,
        over_tolerance,
        coverage_mismatches,
        non_finite,
        worst,
        exempt_covered,
        exempt_differing,
        exempt_alternative,
        exempt_worst: exempt_worst.map(|(error, i)| PixelError {
            x: (i % width) as u32,
            y: (i / width) as u32,
            expected: expected.pixels[i],
            actual: actual.pixels[i],
            error: error as f32,
        }),
    })
}

/// `max over c of |a[c] - e[c]|` in f64, infinity if either pixel has a non-finite channel.
fn pixel_error(e: &[f32; 4], a: &[f32; 4]) -> f64 {
    if !e.iter().chain(a).all(|v| v.is_finite()) {
        return f64::INFINITY;
    }
    (0..4).map(|c| (f64::from(a[c]) - f64::from(e[c])).abs()).fold(0.0, f64::max)
}

/// The [`WORST_PIXELS`] entries with the largest error, largest first, ties by ascending index. The order is
/// total (errors are never NaN here), so the result does not depend on the unstable selection.
fn worst_first(mut differing: Vec<(f64, usize)>) -> Vec<(f64, usize)> {
    let order = |a: &(f64, usize), b: &(f64, usize)| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1));
    if differing.len() > WORST_PIXELS {
        differing.select_nth_unstable_by(WORST_PIXELS - 1, order);
        differing.truncate(WORST_PIXELS);
    }
    differing.sort_unstable_by(order);
    differing
}

#[cfg(test)]
mod tests {
    use super::*;

    const GREY: [f32; 4] = [0.5, 0.5, 0.5, 1.0];

    fn tol(max_abs: f32) -> Tolerance {
        Tolerance::new("test", max_abs, "test")
    }

    #[test]
    fn one_pixel_off_by_a_quarter_in_green() {
        let expected = Image::new(4, 4, GREY);
        let mut actual = expected.clone();
        actual.set(2, 1, [0.5, 0.75, 0.5, 1.0]);
        let c = compare(&expected, &actual, &Mask::none(4, 4), &tol(0.01)).unwrap();
        assert_eq!(c.max_abs, [0.0, 0.25, 0.0, 0.0]);
        // sqrt(0.25² / 16) = 0.0625, exactly representable.
        assert_eq!(c.rmse, [0.0, 0.0625, 0.0, 0.0]);
        assert_eq!((c.compared, c.over_tolerance, c.coverage_mismatches, c.non_finite), (16, 1, 0, 0));
        assert_eq!(c.worst, vec![PixelError { x: 2, y: 1, expected: GREY, actual: actual.get(2, 1), error: 0.25 }]);
        assert!(!c.passed());
        // The same difference within a looser tolerance passes, and the boundary itself is accepted.
        assert!(compare(&expected, &actual, &Mask::none(4, 4), &tol(0.25)).unwrap().passed());
        assert!(!compare(&expected, &actual, &Mask::none(4, 4), &tol(0.2499)).unwrap().passed());
    }

    #[test]
    fn exempt_pixels_are_counted_by_reason_and_not_compared() {
        let expected = Image::new(4, 4, GREY);
        let mut actual = expected.clone();
        actual.set(0, 0, [1.0, 0.0, 0.0, 0.0]);
        actual.set(3, 3, [0.0; 4]);
        let mut mask = Mask::none(4, 4);
        mask.exempt(0, 0, Exemption::Coverage);
        mask.exempt(3, 3, Exemption::Coverage);
        mask.exempt(3, 3, Exemption::Depth);
        mask.exempt(1, 0, Exemption::Depth);
        let c = compare(&expected, &actual, &mask, &Tolerance::exact()).unwrap();
        assert_eq!(c.exempt, ExemptCounts { total: 3, coverage: 2, depth: 2 });
        assert_eq!(c.compared, 13);
        assert_eq!((c.max_abs, c.rmse), ([0.0; 4], [0.0; 4]));
        assert!(c.passed() && c.worst.is_empty());
        // Without the mask the same pair fails in both pixels, and both are coverage mismatches.
        let c = compare(&expected, &actual, &Mask::none(4, 4), &Tolerance::exact()).unwrap();
        assert_eq!((c.over_tolerance, c.coverage_mismatches), (2, 2));
    }

    #[test]
    fn an_exempt_pixel_both_cover_must_match_its_colour_or_an_alternative() {
        let expected = Image::new(4, 4, GREY);
        let mut mask = Mask::none(4, 4);
        for x in 0..4 {
            mask.exempt(x, 0, Exemption::Coverage);
        }
        mask.exempt(3, 3, Exemption::Depth);
        let mut actual = expected.clone();
        // (0, 0): a coverage flip, allowed. (1, 0): within tolerance. (2, 0): a wrong colour on a pixel both
        // cover. (3, 0): the colour of the other surface there. (3, 3): a depth tie won by a wrong colour.
        actual.set(0, 0, [0.0; 4]);
        actual.set(1, 0, [0.505, 0.5, 0.5, 1.0]);
        actual.set(2, 0, [0.5, 0.75, 0.5, 1.0]);
        actual.set(3, 0, [0.25, 0.5, 0.5, 1.0]);
        actual.set(3, 3, [0.5, 0.5, 0.0, 1.0]);
        let alternatives = [(2, [0.0, 0.0, 0.0, 1.0]), (3, [0.9, 0.9, 0.9, 1.0]), (3, [0.25, 0.5, 0.5, 1.0])];
        let c = compare_with(&expected, &alternatives, &actual, &mask, &tol(0.01)).unwrap();
        assert_eq!((c.exempt.total, c.compared, c.over_tolerance), (5, 11, 0));
        assert_eq!((c.exempt_covered, c.exempt_differing, c.exempt_alternative), (4, 2, 1));
        assert_eq!(
            c.exempt_worst,
            Some(PixelError { x: 3, y: 3, expected: GREY, actual: actual.get(3, 3), error: 0.5 })
        );
        assert!(!c.passed());
        // The statistics of the compared pixels do not see the exempt ones.
        assert_eq!((c.max_abs, c.worst.len()), ([0.0; 4], 0));
        // Without alternatives the other surface's colour is differing too.
        let c = compare(&expected, &actual, &mask, &tol(0.01)).unwrap();
        assert_eq!((c.exempt_differing, c.exempt_alternative), (3, 0));
        // Right colours everywhere but the flip: passes, the worst exempt error is (1, 0)'s.
        actual.set(2, 0, GREY);
        actual.set(3, 3, GREY);
        let c = compare_with(&expected, &alternatives, &actual, &mask, &tol(0.01)).unwrap();
        assert!(c.passed(), "{c}");
        assert_eq!(c.exempt_worst.map(|p| (p.x, p.y)), Some((1, 0)));
        // A NaN on a covered exempt pixel is differing.
        actual.set(1, 0, [f32::NAN, 0.5, 0.5, 1.0]);
        assert_eq!(compare(&expected, &actual, &mask, &tol(0.01)).unwrap().exempt_differing, 2);
    }

    #[test]
    fn non_finite_values_fail_without_poisoning_the_statistics() {
        let expected = Image::new(4, 4, GREY);
        let mut actual = expected.clone();
        actual.set(1, 1, [f32::NAN, 0.5, 0.5, 1.0]);
        actual.set(2, 2, [0.5, f32::INFINITY, 0.5, 1.0]);
        actual.set(3, 3, [0.5, 0.5, 0.625, 1.0]);
        let c = compare(&expected, &actual, &Mask::none(4, 4), &tol(0.5)).unwrap();
        assert_eq!((c.non_finite, c.over_tolerance), (2, 2));
        assert_eq!(c.max_abs, [0.0, 0.0, 0.125, 0.0]);
        // 14 finite pixels, one off by 0.125 in blue: sqrt(0.125² / 14).
        assert_eq!(c.rmse[2], (0.125f64 * 0.125 / 14.0).sqrt() as f32);
        assert_eq!(c.rmse[0], 0.0);
        let order: Vec<_> = c.worst.iter().map(|p| (p.x, p.y, p.error)).collect();
        assert_eq!(order, vec![(1, 1, f32::INFINITY), (2, 2, f32::INFINITY), (3, 3, 0.125)]);
        assert!(!c.passed());
    }

    #[test]
    fn worst_pixels_are_the_largest_errors_with_ties_in_row_major_order() {
        let expected = Image::new(8, 8, [0.0, 0.0, 0.0, 1.0]);
        let mut actual = expected.clone();
        // 20 pixels with error 0.1 and three larger ones, placed so that the ties span several rows.
        for i in 0..20u32 {
            actual.set((i * 3) % 8, (i * 3) / 8, [0.1, 0.0, 0.0, 1.0]);
        }
        actual.set(7, 7, [0.0, 0.0, 0.5, 1.0]);
        actual.set(5, 6, [0.0, 0.3, 0.0, 1.0]);
        actual.set(0, 7, [0.0, 0.3, 0.0, 1.0]);
        let c = compare(&expected, &actual, &Mask::none(8, 8), &tol(0.0)).unwrap();
        let got: Vec<_> = c.worst.iter().map(|p| (p.x, p.y)).collect();
        assert_eq!(got, vec![(7, 7), (5, 6), (0, 7), (0, 0), (3, 0), (6, 0), (1, 1), (4, 1)]);
        assert_eq!(c.worst[0].error, 0.5);
        assert_eq!(c.over_tolerance, 23);
    }

    #[test]
    fn mismatched_sizes_are_an_error_naming_both() {
        let e = Image::new(4, 4, GREY);
        let a = Image::new(4, 3, GREY);
        let err = compare(&e, &a, &Mask::none(4, 4), &Tolerance::exact()).unwrap_err();
        assert!(err.to_string().contains("expected 4x4, actual 4x3"), "{err}");
        let err = compare(&e, &e, &Mask::none(2, 2), &Tolerance::exact()).unwrap_err();
        assert!(matches!(err, CompareError::MaskSizeMismatch { mask: (2, 2), image: (4, 4) }), "{err}");
        let bad = Image { width: 4, height: 4, pixels: vec![GREY; 15] };
        assert!(matches!(
            compare(&e, &bad, &Mask::none(4, 4), &Tolerance::exact()),
            Err(CompareError::Malformed { len: 15, .. })
        ));
    }

    #[test]
    fn an_invalid_tolerance_is_an_error_not_a_pass() {
        let e = Image::new(2, 2, GREY);
        let a = Image::new(2, 2, [0.0; 4]);
        let nan = Tolerance { name: "nan".into(), max_abs: f32::NAN, why: String::new() };
        assert!(matches!(compare(&e, &a, &Mask::none(2, 2), &nan), Err(CompareError::InvalidTolerance { .. })));
    }

    #[test]
    fn an_empty_image_compares_without_dividing_by_zero() {
        let e = Image::new(0, 0, GREY);
        let c = compare(&e, &e, &Mask::none(0, 0), &Tolerance::exact()).unwrap();
        assert_eq!((c.compared, c.rmse), (0, [0.0; 4]));
        assert!(c.passed());
    }

    #[test]
    fn comparison_round_trips_through_json_including_nan() {
        let expected = Image::new(2, 2, GREY);
        let mut actual = expected.clone();
        actual.set(1, 0, [f32::NAN, f32::NEG_INFINITY, 0.1, 1.0]);
        let c = compare(&expected, &actual, &Mask::none(2, 2), &tol(0.01)).unwrap();
        let json = serde_json::to_string(&c).unwrap();
        assert!(json.contains(r#""actual":["NaN","-inf",0.1,1.0],"error":"inf""#), "{json}");
        let back: Comparison = serde_json::from_str(&json).unwrap();
        assert_eq!(serde_json::to_string(&back).unwrap(), json);
        assert!(back.worst[0].actual[0].is_nan());
        assert_eq!(back.worst[0].actual[1], f32::NEG_INFINITY);
    }
}
