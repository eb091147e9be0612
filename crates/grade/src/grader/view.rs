//! Stage 5 for one scene: the submission's image judged by the one judge (`judge::judge`, which
//! conformance and `measure` call too), and the grader's view of that judgement — the numbers and the
//! message a student needs.

use framebuffer::{Image, TargetFormat};
use outcome::message::{sci, Message};
use outcome::{SceneResult, SceneStatus, Text};

use super::scenes::GradeScene;
use crate::Lang;

/// Judges `image` (rendered from `scene` into a target of `format`) as `expected.model()` and words
/// the judgement for the student in `lang`; a passing scene earns `points`.
pub fn scene_result(
    scene: &GradeScene,
    expected: &judge::Expected,
    image: &Image,
    format: TargetFormat,
    points: f64,
    lang: Lang,
) -> Result<SceneResult, String> {
    let judged = judge::judge(&scene.frame, expected, image, format).map_err(|e| format!("{}: {e}", scene.name))?;
    let comparison = &judged.comparison;
    let reading = judged.reading.map(|r| r.name().to_string());
    let passed = judged.passed();
    let (error, tol) = (comparison.max_error(), judged.tolerance.max_abs);
    let worst = comparison.worst.first().map(|p| (p.x, p.y));
    let message = match (&judged.non_finite, passed, &reading) {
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
        scene: scene.name.clone(),
        description: scene.description.clone(),
        model: expected.model().name().to_string(),
        status: if passed { SceneStatus::Pass } else { SceneStatus::Fail },
        max_error: Some(error),
        rmse: Some(comparison.max_rmse()),
        tolerance: Some(tol),
        compared: comparison.compared as u64,
        exempt: comparison.exempt.total as u64,
        exempt_differing: comparison.exempt_differing as u64,
        exempt_worst: comparison.exempt_worst.as_ref().map(|p| (p.x, p.y, p.error)),
        worst_pixel: worst,
        non_finite: judged.non_finite,
        reading,
        points: if passed { points } else { 0.0 },
        max_points: points,
        message: Text::new(message, lang),
        images: None,
        seconds: 0.0,
        ill_conditioned: judged.ill_conditioned().map(|c| super::conditioning::note(c, tol, lang)),
        hidden_on_canvas: judged.hidden_on_canvas.then(|| Text::new(Message::new("scene-note-canvas"), lang)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use reference::Render;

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
        // The f16 target's tolerance, 1e-3: 0.1 off on the blue channel is well over it.
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/cube.toml");
        let frame = scene::Scene::load(std::path::Path::new(path)).unwrap().frame().unwrap();
        let scene = GradeScene { name: "cube".into(), description: String::new(), frame };
        let expected = judge::Expected::new(expected, reference::Options::new(scene::ShadingModel::Gouraud));
        let judged =
            |image: &Image| scene_result(&scene, &expected, image, TargetFormat::Rgba16Float, 1.0, Lang::En).unwrap();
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

    #[test]
    fn a_difference_only_below_zero_fails_with_a_note_that_the_canvas_hides_it() {
        let reference = Image::new(4, 4, [0.0, 0.5, 0.5, 1.0]);
        let expected = Render {
            image: reference.clone(),
            mask: framebuffer::Mask::none(4, 4),
            stats: Default::default(),
            alternatives: Vec::new(),
        };
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/cube.toml");
        let frame = scene::Scene::load(std::path::Path::new(path)).unwrap().frame().unwrap();
        let scene = GradeScene { name: "cube".into(), description: String::new(), frame };
        let expected = judge::Expected::new(expected, reference::Options::new(scene::ShadingModel::Gouraud));
        let judged =
            |image: &Image, lang| scene_result(&scene, &expected, image, TargetFormat::Rgba16Float, 1.0, lang).unwrap();
        // An unclamped n·l: red below zero where the reference is black, and 1.3 where it is 0.5.
        let mut hidden = reference.clone();
        hidden.set(1, 1, [-0.2, 0.5, 0.5, 1.0]);
        let r = judged(&hidden, Lang::En);
        assert_eq!(r.status, SceneStatus::Fail);
        assert!((r.max_error.unwrap() - 0.2).abs() < 1e-6);
        let note = r.hidden_on_canvas.expect("the canvas clamps -0.2 to the reference's 0");
        assert_eq!(note.message.id, "scene-note-canvas");
        assert!(note.text.contains("below 0 or above 1"), "{}", note.text);
        assert!(judged(&hidden, Lang::PtBr).hidden_on_canvas.unwrap().text.contains("abaixo de 0 ou acima de 1"));
        // A difference the canvas shows gets no note.
        let mut shown = hidden.clone();
        shown.set(2, 2, [0.0, 0.3, 0.5, 1.0]);
        let r = judged(&shown, Lang::En);
        assert_eq!((r.status, r.hidden_on_canvas), (SceneStatus::Fail, None));
        // A passing scene gets none either.
        assert_eq!(judged(&reference, Lang::En).hidden_on_canvas, None);
    }
}
