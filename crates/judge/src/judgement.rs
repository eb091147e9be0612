//! Holding one image to its [`Expected`] images: the verdict and the numbers behind it.

use compare::{CompareError, Comparison, Tolerance};
use framebuffer::{Image, TargetFormat};
use outcome::NonFinite;
use reference::{Conditioning, PhongNormal};
use scene::Frame;

use crate::{golden_tolerance, non_finite, tolerance_for, Expected};

/// The judgement of one image, as plain data: conformance's table row and the grader's messages are
/// written from it.
#[derive(Clone, Debug)]
pub struct Judgement {
    /// The tolerance of the render's target format ([`tolerance_for`]).
    pub tolerance: Tolerance,
    /// The image against the reference of the reading it was judged by.
    pub comparison: Comparison,
    /// The contract's other reading the image matched, when the project's own did not; `None`: judged
    /// by the project's reading (the default, and every failure).
    pub reading: Option<PhongNormal>,
    /// The image against the golden ([`golden_tolerance`]), when there is one and the image was judged
    /// by the project's reading (the golden records that reading only).
    pub golden: Option<Comparison>,
    /// NaN or infinite pixels, with the first.
    pub non_finite: Option<NonFinite>,
    /// For a failure only (the estimate costs more than the render): how much f32 arithmetic on a GPU
    /// may legitimately lose on this frame (`reference::conditioning`). The verdict stands either way.
    pub conditioning: Option<Conditioning>,
    /// For a failure only: the image would pass were both it and the references clamped to [0, 1] as
    /// a WebGL canvas stores them ([`canvas_comparison`]) — what the student sees in the browser looks
    /// right, and every difference lies in colours below 0 or above 1 (or NaN). The verdict stands.
    pub hidden_on_canvas: bool,
}

impl Judgement {
    /// Whether the image conforms: within tolerance of a reading's reference and of the golden.
    pub fn passed(&self) -> bool {
        self.comparison.passed() && self.golden.as_ref().is_none_or(Comparison::passed)
    }

    /// The conditioning estimate of a failure, when it says f32 legitimately loses more than the tolerance.
    pub fn ill_conditioned(&self) -> Option<&Conditioning> {
        self.conditioning.as_ref().filter(|c| c.ill_conditioned)
    }
}

/// Judges `image`, rendered from `frame` into a target of `format`, against `expected`.
///
/// The rule: the image is compared with the reference in the project's reading under its mask (exempt
/// pixels both images cover are held to the reference's colour or an alternative it recorded); if that
/// fails, with each other reading the contract accepts, and the first that passes is the one reported.
/// Judged by the project's reading, the image is also held to the golden, so a conforming render is
/// always checked against the committed image too. A failure gets its conditioning estimate.
///
/// Errors only when the images cannot be compared at all (different sizes, an invalid tolerance).
pub fn judge(
    frame: &Frame,
    expected: &Expected,
    image: &Image,
    format: TargetFormat,
) -> Result<Judgement, CompareError> {
    let tolerance = tolerance_for(format);
    let against = |r: &reference::Render| compare::compare_with(&r.image, &r.alternatives, image, &r.mask, &tolerance);
    let mut comparison = against(&expected.reference)?;
    let mut reading = None;
    if !comparison.passed() {
        for (other, render) in expected.readings(frame).skip(1) {
            let c = against(render)?;
            if c.passed() {
                (comparison, reading) = (c, Some(other));
                break;
            }
        }
    }
    let golden = match (&expected.golden, reading) {
        // The golden is the live reference in 16 bits: the live render's alternatives stand for its own.
        (Some((golden, mask)), None) => Some(compare::compare_with(
            golden,
            &expected.reference.alternatives,
            image,
            mask,
            &golden_tolerance(format),
        )?),
        _ => None,
    };
    let mut judgement = Judgement {
        tolerance,
        comparison,
        reading,
        golden,
        non_finite: non_finite(image),
        conditioning: None,
        hidden_on_canvas: false,
    };
    if !judgement.passed() {
        judgement.conditioning = Some(expected.conditioning(frame, judgement.tolerance.max_abs));
        // Where no colour of the image or of a reading lies outside [0, 1], clamping changes nothing:
        // the canvas comparisons would be the ones just made, and none of them is hidden.
        let in_range = |pixels: &[[f32; 4]]| pixels.iter().flatten().all(|c| (0.0..=1.0).contains(c));
        let all_in_range = in_range(&image.pixels)
            && expected.readings(frame).all(|(_, r)| {
                in_range(&r.image.pixels) && r.alternatives.iter().all(|(_, a)| in_range(std::slice::from_ref(a)))
            });
        judgement.hidden_on_canvas = if all_in_range {
            judgement.comparison.passed()
        } else {
            canvas_comparison(frame, expected, image, &judgement.tolerance)?.passed()
        };
    }
    Ok(judgement)
}

/// `image` held to the nearest of `expected`'s readings with both clamped as an 8-bit canvas stores
/// them (`Image::on_canvas`; the readings' alternatives too): the comparison with the smallest error,
/// a passing one if any passes. Clamping never moves two colours apart, so this passes whenever the
/// unclamped comparison does, and can only hide differences below 0 or above 1.
pub fn canvas_comparison(
    frame: &Frame,
    expected: &Expected,
    image: &Image,
    tolerance: &Tolerance,
) -> Result<Comparison, CompareError> {
    let shown = image.on_canvas();
    let mut best: Option<Comparison> = None;
    for (_, r) in expected.readings(frame) {
        let alternatives: Vec<_> =
            r.alternatives.iter().map(|&(i, rgba)| (i, rgba.map(framebuffer::canvas_channel))).collect();
        let c = compare::compare_with(&r.image.on_canvas(), &alternatives, &shown, &r.mask, tolerance)?;
        let better = match &best {
            None => true,
            Some(b) => (c.passed() && !b.passed()) || (c.passed() == b.passed() && c.max_error() < b.max_error()),
        };
        if better {
            best = Some(c);
        }
    }
    Ok(best.expect("every expectation has the project's reading"))
}

/// How far an image is from the nearest reading the contract accepts: a mistake is only as wrong as
/// that, since any reading passes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest {
    /// The largest per-channel error over the compared pixels against the nearest reading; `None` when
    /// the image has non-finite pixels (infinitely wrong).
    pub error: Option<f32>,
    /// That reading.
    pub reading: PhongNormal,
    /// Against it, the pixels whose error exceeds `strict` (non-finite ones included): the evidence a
    /// margin rests on. 0 when `strict` is `None`.
    pub evidence: u64,
}

/// The nearest of `expected`'s readings to `image` (only the project's with `first_only`), compared
/// under `tolerance`; with `strict`, the pixels over it against that reading.
pub fn nearest_reading(
    frame: &Frame,
    expected: &Expected,
    image: &Image,
    tolerance: &Tolerance,
    first_only: bool,
    strict: Option<f32>,
) -> Result<Nearest, CompareError> {
    let mut best: Option<(Option<f32>, PhongNormal, &reference::Render)> = None;
    let readings: Box<dyn Iterator<Item = _>> = if first_only {
        Box::new(std::iter::once((expected.options.phong_normal, &expected.reference)))
    } else {
        Box::new(expected.readings(frame))
    };
    for (reading, r) in readings {
        let c = compare::compare_with(&r.image, &r.alternatives, image, &r.mask, tolerance)?;
        let e = (c.non_finite == 0).then(|| c.max_error());
        let better = match (&best, e) {
            (None, _) => true,
            (Some((None, _, _)), Some(_)) => true,
            (Some((Some(b), _, _)), Some(e)) => e < *b,
            _ => false,
        };
        if better {
            best = Some((e, reading, r));
        }
    }
    let (error, reading, nearest) = best.expect("every expectation has the project's reading");
    let evidence = match strict {
        Some(max_abs) => {
            let strict = Tolerance { max_abs, ..tolerance.clone() };
            let c = compare::compare_with(&nearest.image, &nearest.alternatives, image, &nearest.mask, &strict)?;
            (c.over_tolerance + c.non_finite) as u64
        }
        None => 0,
    };
    Ok(Nearest { error, reading, evidence })
}
