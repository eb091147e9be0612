//! Stage 5 for one scene: the submission's image held to the reference, with the numbers a student
//! needs and non-finite pixels reported as such.

use framebuffer::Image;
use reference::{Options, PhongNormal, Render};
use scene::{Frame, ShadingModel};

use crate::message::{sci, Message};
use crate::outcome::{NonFinite, SceneResult, SceneStatus, Text};
use crate::Lang;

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

/// The other Phong readings the contract allows (see `reference::PhongNormal`).
const OTHER_READINGS: [(PhongNormal, &str); 2] =
    [(PhongNormal::Unnormalized, "unnormalized"), (PhongNormal::ObjectSpace, "object-space")];

/// Judges `image` (rendered from `frame` into a target of precision `tolerance`) as `model` against
/// `expected`. Under Phong a failing image is also held to the contract's other readings.
#[allow(clippy::too_many_arguments)]
pub fn judge(
    scene: &str,
    description: &str,
    frame: &Frame,
    model: ShadingModel,
    expected: &Render,
    image: &Image,
    tolerance: &compare::Tolerance,
    points: f64,
    lang: Lang,
) -> Result<SceneResult, String> {
    let mut comparison =
        compare::compare_with(&expected.image, &expected.alternatives, image, &expected.mask, tolerance)
            .map_err(|e| format!("{scene}: {e}"))?;
    let mut reading = None;
    if !comparison.passed() && model == ShadingModel::Phong {
        for (phong_normal, name) in OTHER_READINGS {
            let options = Options { phong_normal, ..Options::new(model) };
            let Ok(other) = reference::render(frame, &options) else { continue };
            if let Ok(c) = compare::compare_with(&other.image, &other.alternatives, image, &other.mask, tolerance) {
                if c.passed() {
                    comparison = c;
                    reading = Some(name.to_string());
                    break;
                }
            }
        }
    }
    let non_finite = non_finite(image);
    let passed = comparison.passed();
    let (error, tol) = (comparison.max_error(), tolerance.max_abs);
    let worst = comparison.worst.first().map(|p| (p.x, p.y));
    let message = match (&non_finite, passed, &reading) {
        (Some(nf), _, _) => {
            Message::new("nonfinite-pixels").arg("count", nf.count as f64).arg("x", nf.first.0).arg("y", nf.first.1)
        }
        (None, true, Some(r)) => Message::new("scene-pass-reading")
            .arg("reading", r.as_str())
            .arg("error", sci(error.into()))
            .arg("tolerance", sci(tol.into())),
        (None, true, None) => {
            Message::new("scene-pass").arg("error", sci(error.into())).arg("tolerance", sci(tol.into()))
        }
        (None, false, _) if comparison.over_tolerance == 0 => {
            // Only exempt pixels differ: the compared ones are all within tolerance.
            let w = comparison.exempt_worst.as_ref();
            Message::new("scene-fail-exempt")
                .arg("count", comparison.exempt_differing)
                .arg("x", w.map_or(0, |p| p.x))
                .arg("y", w.map_or(0, |p| p.y))
                .arg("error", sci(w.map_or(0.0, |p| p.error).into()))
                .arg("tolerance", sci(tol.into()))
        }
        (None, false, _) if comparison.coverage_mismatches > 0 && comparison.max_abs[3] >= error => {
            Message::new("scene-fail-coverage").arg("count", comparison.coverage_mismatches)
        }
        (None, false, _) => {
            let (x, y) = worst.unwrap_or_default();
            Message::new("scene-fail")
                .arg("error", sci(error.into()))
                .arg("x", x)
                .arg("y", y)
                .arg("ratio", format!("{:.1}", error / tol))
                .arg("tolerance", sci(tol.into()))
        }
    };
    Ok(SceneResult {
        scene: scene.to_string(),
        description: description.to_string(),
        model: model.name().to_string(),
        status: if passed { SceneStatus::Pass } else { SceneStatus::Fail },
        max_error: Some(error),
        rmse: Some(comparison.max_rmse()),
        tolerance: Some(tol),
        compared: comparison.compared as u64,
        exempt: comparison.exempt.total as u64,
        exempt_differing: comparison.exempt_differing as u64,
        exempt_worst: comparison.exempt_worst.as_ref().map(|p| (p.x, p.y, p.error)),
        worst_pixel: worst,
        non_finite,
        reading,
        points: if passed { points } else { 0.0 },
        max_points: points,
        message: Text::new(message, lang),
        images: None,
        seconds: 0.0,
        ill_conditioned: if passed { None } else { super::conditioning::ill_conditioned(frame, tol, lang) },
    })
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

    #[test]
    fn a_wrong_colour_on_an_exempt_pixel_fails_the_scene_and_says_where() {
        let image = Image::new(4, 4, [0.5, 0.5, 0.5, 1.0]);
        let mut mask = framebuffer::Mask::none(4, 4);
        mask.exempt(1, 2, framebuffer::Exemption::Coverage);
        mask.exempt(3, 3, framebuffer::Exemption::Coverage);
        // (3, 3) may show another surface, whose colour the submission has there.
        let expected = Render {
            image: image.clone(),
            mask,
            stats: Default::default(),
            alternatives: vec![(15, [0.0, 0.0, 0.0, 1.0])],
        };
        let mut submitted = image.clone();
        submitted.set(3, 3, [0.0, 0.0, 0.0, 1.0]);
        let tolerance = compare::Tolerance::new("test", 1e-3, "a test");
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/cube.toml");
        let frame = scene::Scene::load(std::path::Path::new(path)).unwrap().frame().unwrap();
        let judged = |image: &Image| {
            judge("cube", "", &frame, ShadingModel::Gouraud, &expected, image, &tolerance, 1.0, Lang::En).unwrap()
        };
        let ok = judged(&submitted);
        assert_eq!((ok.status, ok.exempt_differing, ok.exempt_worst), (SceneStatus::Pass, 0, None));
        submitted.set(1, 2, [0.5, 0.5, 0.4, 1.0]);
        let wrong = judged(&submitted);
        assert_eq!((wrong.status, wrong.exempt, wrong.exempt_differing), (SceneStatus::Fail, 2, 1));
        assert_eq!(wrong.exempt_worst.map(|(x, y, _)| (x, y)), Some((1, 2)));
        assert_eq!(wrong.message.message.id, "scene-fail-exempt");
        assert!(
            wrong.message.text.contains("at (1, 2)") && wrong.message.text.contains("1 pixel on an edge"),
            "{}",
            wrong.message.text
        );
        assert_eq!(wrong.points, 0.0);
    }
}
