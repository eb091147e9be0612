//! Gradescope's autograder `results.json`
//! (<https://gradescope-autograders.readthedocs.io/en/latest/specs/>): the overall `score`,
//! `execution_time`, `output` with its `output_format`, `visibility`, `extra_data`, and one test per
//! scene with `name`, `score`, `max_score`, `status` (`passed`/`failed`), `output`, `output_format`,
//! `tags`, `visibility` and `extra_data`.

use outcome::{Graded, PlatformOptions, TextFormat, Visibility};
use serde_json::{json, Value};

use crate::json::{number, pretty};
use crate::markdown::{escape_md, prose_then_code};
use crate::submission::Submission;
use crate::text::{hint_id, scene_output, scene_test_name, seconds, submission_test};

/// What a scene's test keeps for other tools: scene, model, status and, where measured, its error and
/// tolerance (finite numbers only).
fn scene_data(scene: &outcome::SceneResult) -> Value {
    let mut data = json!({ "scene": scene.scene, "model": scene.model, "status": scene.status.code() });
    for (key, value) in [("max_error", scene.max_error), ("tolerance", scene.tolerance)] {
        if let Some(v) = value {
            data[key] = number(f64::from(v));
        }
    }
    data
}

/// One submission (every model a student handed in: `phong.wgsl` and `gouraud.wgsl` are one
/// `results.json`) as Gradescope's `results.json`: one test per scene (named `model: scene`), and a
/// rejected model (or a tool error before any scene) as one failed test carrying the problems, always
/// visible. A scene's test is visible when `options` says so, else it follows `options.others`. Texts
/// are plain (`output_format: "text"`, so Gradescope interprets no markup in `vec3<f32>`) or Markdown
/// with every diagnostic fenced. The top-level `score` is the grader's, so Gradescope shows it whatever
/// it makes of the tests; `extra_data` carries the hint's mistake ids and the schema-v1 JSON of each model.
pub fn gradescope(models: &[Graded], options: &PlatformOptions) -> String {
    let submission = Submission { models };
    let format = options.output_format;
    let write = |text: String| match format {
        TextFormat::Text => text,
        TextFormat::Markdown => prose_then_code(&text),
    };
    let mut tests: Vec<Value> = Vec::new();
    for graded in models {
        let hint = graded.hint.as_ref().map(hint_id);
        for scene in &graded.scenes {
            let mut tags = vec![scene.model.clone(), scene.status.code().to_string()];
            if let (Some(id), Some(_)) = (&hint, crate::text::hint_for(graded, scene)) {
                tags.push(id.clone());
            }
            tests.push(json!({
                "name": scene_test_name(scene),
                "name_format": "text",
                "score": number(scene.points),
                "max_score": number(scene.max_points),
                "status": if scene.status.passed() { "passed" } else { "failed" },
                "output": write(scene_output(scene, graded.lang)),
                "output_format": format.as_str(),
                "tags": tags,
                "visibility": options.visibility_of(&scene.scene).as_str(),
                "extra_data": scene_data(scene),
            }));
        }
        if let Some(test) = submission_test(graded) {
            tests.push(json!({
                "name": test.name,
                "name_format": "text",
                "score": 0.0,
                "max_score": number(graded.max_score),
                "status": "failed",
                "output": write(test.output),
                "output_format": format.as_str(),
                "tags": [crate::text::model_name(graded), graded.status.code()],
                // Why nothing was rendered is never hidden: it is what the student must fix first.
                "visibility": Visibility::Visible.as_str(),
            }));
        }
    }
    let output = match format {
        TextFormat::Text => submission.overview_text(),
        TextFormat::Markdown => submission
            .sections()
            .into_iter()
            .map(|(heading, text)| {
                let body = prose_then_code(&text);
                match heading {
                    Some(h) => format!("### {}\n\n{body}", escape_md(&h)),
                    None => body,
                }
            })
            .collect::<Vec<_>>()
            .join("\n\n"),
    };
    let hints: Vec<String> = models.iter().filter_map(|g| g.hint.as_ref().map(hint_id)).collect();
    pretty(&json!({
        "score": number(submission.score()),
        "execution_time": seconds(submission.seconds()),
        "output": output,
        "output_format": format.as_str(),
        "test_output_format": format.as_str(),
        "test_name_format": "text",
        "visibility": "visible",
        // The autograder's own stdout is the tool's log, not feedback.
        "stdout_visibility": "hidden",
        "extra_data": {
            "student": submission.student(),
            "status": submission.status().code(),
            "hints": hints,
            "graded": serde_json::to_value(models).unwrap_or(Value::Null),
        },
        "tests": tests,
    }))
}
