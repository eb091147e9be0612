//! Gradescope's autograder `results.json`
//! (<https://gradescope-autograders.readthedocs.io/en/latest/specs/>): the overall `score`,
//! `execution_time` and `output`, and one test per scene with `name`, `score`, `max_score`, `status`
//! (`passed`/`failed`), `output` and `visibility`.

use outcome::Graded;
use serde_json::{json, Value};

use crate::json::{number, pretty};
use crate::text::{overview, scene_output, scene_test_name, seconds, submission_test};

/// `graded` as a Gradescope `results.json`: one test per scene (named `model: scene`), and a rejected
/// submission (or a tool error before any scene) as one failed test carrying the problems. The top-level
/// `score` is the grader's score, so Gradescope shows it whatever it makes of the tests.
pub fn gradescope(graded: &Graded) -> String {
    let mut tests: Vec<Value> = graded
        .scenes
        .iter()
        .map(|scene| {
            json!({
                "name": scene_test_name(scene),
                "score": number(scene.points),
                "max_score": number(scene.max_points),
                "status": if scene.status.passed() { "passed" } else { "failed" },
                "output": scene_output(scene, graded.lang),
                "visibility": "visible",
            })
        })
        .collect();
    if let Some(test) = submission_test(graded) {
        tests.push(json!({
            "name": test.name,
            "score": 0.0,
            "max_score": number(graded.max_score),
            "status": "failed",
            "output": test.output,
            "visibility": "visible",
        }));
    }
    pretty(&json!({
        "score": number(graded.score),
        "execution_time": seconds(graded.seconds),
        "output": overview(graded),
        "tests": tests,
    }))
}
