//! PrairieLearn's external grading `results.json`
//! (<https://prairielearn.readthedocs.io/en/latest/externalGrading/#grading-results>): `gradable`,
//! `score` in [0, 1], `message`, `output`, and `tests[]` with `name`, `description`, `points`,
//! `max_points`, `message`, `output` and `images[]` (`{label, url}`, the url a `data:` URI).
//!
//! PrairieLearn limits the file to 1 MB, so the images are embedded within [`IMAGE_BUDGET`] bytes:
//! failing scenes first, each scene's three images all or none; a scene left out says so in its output.

use outcome::{Graded, SceneImages, Status};
use serde_json::{json, Value};

use crate::json::{number, pretty};
use crate::labels::labels;
use crate::png::{display_png, ImageKind};
use crate::text::{overview, scene_output, scene_test_name, submission_test};

/// The most bytes of `data:` URIs one results file embeds (PrairieLearn's limit is 1 MB for the file).
pub const IMAGE_BUDGET: usize = 700 * 1024;

/// `graded` as a PrairieLearn `results.json`. `gradable` is false only when the tool itself failed (the
/// student is then not charged an attempt); a rejected submission is gradable and scores 0. Each scene
/// with images carries its reference, submission and diff heat map as 8-bit sRGB PNG data URIs.
pub fn prairielearn(graded: &Graded) -> String {
    let l = labels(graded.lang);
    let gradable = graded.status != Status::ToolError;
    let fraction = if graded.max_score > 0.0 && graded.score.is_finite() {
        (graded.score / graded.max_score).clamp(0.0, 1.0)
    } else {
        0.0
    };

    // Images: failing scenes first, then passing ones, while the budget lasts.
    let mut order: Vec<usize> = (0..graded.scenes.len()).collect();
    order.sort_by_key(|&i| graded.scenes[i].status.passed());
    let mut images: Vec<Option<Value>> = vec![None; graded.scenes.len()];
    let mut notes: Vec<Option<String>> = vec![None; graded.scenes.len()];
    let mut budget = IMAGE_BUDGET;
    for i in order {
        let scene = &graded.scenes[i];
        let Some(paths) = &scene.images else { continue };
        match scene_images(paths, &scene_test_name(scene), graded) {
            Ok((list, size)) if size <= budget => {
                budget -= size;
                images[i] = Some(Value::Array(list));
            }
            Ok(_) => notes[i] = Some(l.images_left_out.to_string()),
            Err(e) => notes[i] = Some(format!("{}: {e}", l.image_unavailable)),
        }
    }

    let mut tests: Vec<Value> = graded
        .scenes
        .iter()
        .enumerate()
        .map(|(i, scene)| {
            let mut output = scene_output(scene, graded.lang);
            if let Some(note) = &notes[i] {
                output.push('\n');
                output.push_str(note);
            }
            let mut test = json!({
                "name": scene_test_name(scene),
                "description": scene.description,
                "points": number(scene.points),
                "max_points": number(scene.max_points),
                "message": scene.message.text,
                "output": output,
            });
            if let Some(list) = images[i].take() {
                test["images"] = list;
            }
            test
        })
        .collect();
    if let Some(test) = submission_test(graded) {
        tests.push(json!({
            "name": test.name,
            "points": 0.0,
            "max_points": number(graded.max_score),
            "message": test.message,
            "output": test.output,
        }));
    }

    let mut message = graded.summary.text.clone();
    if let Some(hint) = &graded.hint {
        message.push_str(&format!("\n{}: {} — {}", l.hint, hint.name.text, hint.advice.text));
    }
    let mut results = json!({
        "gradable": gradable,
        "score": number(fraction),
        "message": message,
        "output": overview(graded),
        "tests": tests,
    });
    if !gradable {
        results["format_errors"] = json!([graded.summary.text]);
    }
    pretty(&results)
}

/// A scene's three images as PrairieLearn image objects, and their total size in bytes.
fn scene_images(paths: &SceneImages, name: &str, graded: &Graded) -> Result<(Vec<Value>, usize), crate::ReportError> {
    let l = labels(graded.lang);
    let mut list = Vec::with_capacity(3);
    let mut size = 0;
    for (label, path, kind) in [
        (l.reference, &paths.reference, ImageKind::Linear),
        (l.submission, &paths.submission, ImageKind::Linear),
        (l.diff, &paths.diff, ImageKind::HeatMap),
    ] {
        let url = display_png(path, kind)?.data_uri();
        size += url.len();
        list.push(json!({ "label": format!("{name} — {label}"), "url": url }));
    }
    Ok((list, size))
}
