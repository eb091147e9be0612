//! GitHub Classroom's autograding result, the JSON a grader step hands the autograding reporter
//! (`classroom-resources/autograding-grading-reporter`, base64-encoded in the step's `result`
//! output): `{version: 1, status, max_score, tests: [{name, status, score, message, test_code,
//! filename, line_no, duration}]}` (as `autograding-io-grader` writes it; `duration` in milliseconds),
//! statuses `pass`, `fail` or `error`. The reporter adds up the tests' `score` against `max_score`, and
//! prints `name - line N` unless `line_no` is 0 — a result without `line_no` prints "line undefined" on
//! every row — so a scene's test has line 0 and a rejection the line of its first problem.
//!
//! GitHub Classroom was retired on 2026-08-28; this format serves the classrooms that still run the
//! reporter action. Its successor's format is [`crate::classroom50`].

use outcome::{Graded, PlatformOptions, SceneStatus, Status};
use serde_json::{json, Value};

use crate::json::{number, pretty};
use crate::submission::Submission;
use crate::text::{hint_text, scene_output, scene_test_name, seconds, submission_test};

/// One submission (every model a student handed in) as a GitHub Classroom autograding result: status
/// `pass` when every scene passed, `error` when the tool failed, `fail` otherwise; one test per scene
/// whose `message` says why it failed and, for a failing scene, what the hint found; a rejected model as
/// one failed test carrying its problems, at the first problem's line. The options are the assignment's;
/// this format has no visibility of its own (a classroom's results are the student's).
pub fn github_classroom(models: &[Graded], _options: &PlatformOptions) -> String {
    let submission = Submission { models };
    let status = match submission.status() {
        Status::Passed => "pass",
        Status::Failed | Status::Rejected => "fail",
        Status::ToolError => "error",
    };
    let mut tests: Vec<Value> = Vec::new();
    for graded in models {
        for scene in &graded.scenes {
            let status = match scene.status {
                SceneStatus::Pass => "pass",
                SceneStatus::Fail | SceneStatus::TimedOut | SceneStatus::NotRun => "fail",
                SceneStatus::Error => "error",
            };
            let mut message = scene_output(scene, graded.lang);
            if let Some(hint) = crate::text::hint_for(graded, scene) {
                message.push_str("\n\n");
                message.push_str(&hint_text(hint, graded.lang));
            }
            tests.push(json!({
                "name": scene_test_name(scene),
                "status": status,
                "score": number(scene.points),
                "message": message,
                "test_code": format!("shadecheck grade {}", graded.file),
                "filename": graded.file,
                "line_no": 0,
                "duration": (seconds(scene.seconds) * 1e3).round(),
            }));
        }
        if let Some(test) = submission_test(graded) {
            let line = graded.problems.iter().find_map(|p| p.location.as_ref().map(|l| l.line)).unwrap_or(0);
            tests.push(json!({
                "name": test.name,
                "status": if test.tool_error { "error" } else { "fail" },
                "score": 0.0,
                "message": test.output,
                "test_code": format!("shadecheck grade {}", graded.file),
                "filename": graded.file,
                "line_no": line,
                "duration": 0.0,
            }));
        }
    }
    pretty(&json!({
        "version": 1,
        "status": status,
        "message": submission.summary(),
        "max_score": number(submission.max_score()),
        "tests": tests,
    }))
}
