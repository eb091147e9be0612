//! GitHub Classroom's autograding result, the JSON a grader step hands the autograding reporter
//! (`classroom-resources/autograding-grading-reporter`, base64-encoded in the step's `result`
//! output): `{version: 1, status, max_score, tests: [{name, status, score, message}]}`, statuses
//! `pass`, `fail` or `error`. The reporter adds up the tests' `score` against `max_score`.

use outcome::{Graded, SceneStatus, Status};
use serde_json::{json, Value};

use crate::json::{number, pretty};
use crate::text::{scene_output, scene_test_name, submission_test};

/// `graded` as a GitHub Classroom autograding result: status `pass` when every scene passed, `error`
/// when the tool failed, `fail` otherwise; one test per scene, and a rejected submission as one failed
/// test carrying the problems.
pub fn github_classroom(graded: &Graded) -> String {
    let status = match graded.status {
        Status::Passed => "pass",
        Status::Failed | Status::Rejected => "fail",
        Status::ToolError => "error",
    };
    let mut tests: Vec<Value> = graded
        .scenes
        .iter()
        .map(|scene| {
            let status = match scene.status {
                SceneStatus::Pass => "pass",
                SceneStatus::Fail | SceneStatus::TimedOut | SceneStatus::NotRun => "fail",
                SceneStatus::Error => "error",
            };
            json!({
                "name": scene_test_name(scene),
                "status": status,
                "score": number(scene.points),
                "message": scene_output(scene, graded.lang),
            })
        })
        .collect();
    if let Some(test) = submission_test(graded) {
        tests.push(json!({
            "name": test.name,
            "status": if test.tool_error { "error" } else { "fail" },
            "score": 0.0,
            "message": test.output,
        }));
    }
    pretty(&json!({
        "version": 1,
        "status": status,
        "message": graded.summary.text,
        "max_score": number(graded.max_score),
        "tests": tests,
    }))
}
