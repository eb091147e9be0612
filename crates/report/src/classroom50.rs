//! Classroom 50's `result.json` (`classroom50/result/v1`, the `foundation50/classroom50` wiki,
//! "Advanced Autograding"), the format of the partner solution GitHub named when it retired GitHub
//! Classroom on 2026-08-28. The autograder writes it into the student's checkout; the runner checks its
//! identity (`classroom`, `assignment`, `owner`) against the repository, stamps `assignment_type` and
//! `owner`, and collects `score` / `max-score` into the classroom's `scores.json`.

use outcome::{Graded, PlatformOptions};
use serde_json::{json, Value};

use crate::json::pretty;
use crate::submission::Submission;
use crate::text::{finite, hint_text, round6, scene_output, scene_test_name, submission_test};

/// The schema this module writes.
pub const CLASSROOM50_SCHEMA: &str = "classroom50/result/v1";

/// What the Classroom 50 runner tells the autograder about the run, from its environment
/// (`CLASSROOM`, `ASSIGNMENT`, `SUBMISSION_TAG`, `COMMIT_URL`, `RELEASE_URL`, `REVIEW_URL`), and when the
/// submission was made and graded (UTC ISO 8601). A field the runner did not set is left out.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Classroom50Run {
    /// The classroom's short name (`CLASSROOM`).
    pub classroom: Option<String>,
    /// The assignment's slug (`ASSIGNMENT`).
    pub assignment: Option<String>,
    /// The submit tag (`SUBMISSION_TAG`).
    pub submission: Option<String>,
    /// The graded commit's URL (`COMMIT_URL`).
    pub commit: Option<String>,
    /// The submission's release URL (`RELEASE_URL`).
    pub release: Option<String>,
    /// The diff from the starter code (`REVIEW_URL`, else the commit's URL).
    pub review: Option<String>,
    /// The submission instant (the graded commit's committer date).
    pub datetime: Option<String>,
    /// When this grading ran.
    pub graded_at: Option<String>,
}

/// Points as the schema types them: an integer where the rubric's points are whole (they are by
/// default), else the number rounded to 6 decimals.
fn points(value: f64) -> Value {
    let v = round6(finite(value));
    if v.fract() == 0.0 && v.abs() < 1e15 {
        json!(v as i64)
    } else {
        json!(v)
    }
}

/// One submission (every model a student handed in) as Classroom 50's `result.json`: one test per scene
/// (`test-name` `model: scene`, `passed`, `score`, `max-score`) with the reason and, when it failed, the
/// hint in an extra `message` (the runner keeps extra fields as they are), and a rejected model as one
/// failed test carrying its problems.
pub fn classroom50(models: &[Graded], _options: &PlatformOptions, run: &Classroom50Run) -> String {
    let submission = Submission { models };
    let mut tests: Vec<Value> = Vec::new();
    for graded in models {
        for scene in &graded.scenes {
            let mut message = scene_output(scene, graded.lang);
            if let Some(hint) = crate::text::hint_for(graded, scene) {
                message.push_str("\n\n");
                message.push_str(&hint_text(hint, graded.lang));
            }
            tests.push(json!({
                "test-name": scene_test_name(scene),
                "passed": scene.status.passed(),
                "score": points(scene.points),
                "max-score": points(scene.max_points),
                "status": scene.status.code(),
                "message": message,
            }));
        }
        if let Some(test) = submission_test(graded) {
            tests.push(json!({
                "test-name": test.name,
                "passed": false,
                "score": 0,
                "max-score": points(graded.max_score),
                "status": graded.status.code(),
                "message": test.output,
            }));
        }
    }
    let mut result = json!({ "schema": CLASSROOM50_SCHEMA });
    for (key, value) in [
        ("classroom", &run.classroom),
        ("assignment", &run.assignment),
        ("submission", &run.submission),
        ("commit", &run.commit),
        ("release", &run.release),
        ("review", &run.review),
        ("datetime", &run.datetime),
        ("graded_at", &run.graded_at),
    ] {
        if let Some(v) = value {
            result[key] = json!(v);
        }
    }
    result["score"] = points(submission.score());
    result["max-score"] = points(submission.max_score());
    result["status"] = json!(submission.status().code());
    result["message"] = json!(submission.overview_text());
    result["tests"] = Value::Array(tests);
    pretty(&result)
}
