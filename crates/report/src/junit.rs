//! JUnit XML, the test-report format CI systems and CodeGrade read: `<testsuites>` holding one
//! `<testsuite>` per submission (named by the student), one `<testcase>` per scene with a `<failure>`,
//! `<error>` child when it did not pass, and the overall text in `<system-out>`.
//!
//! What a student must read sits inside the failing `<testcase>`, where GitLab, Jenkins and CodeGrade
//! show it (a suite's own `<system-out>` is shown by few): the failure's text ends with the hint, and the
//! case's `<system-out>` names its images as `[[ATTACHMENT|path]]` lines. A scene that was not run (the
//! time ran out before it) is a failure, not `<skipped>`: a skipped case is left out of a score, which
//! would raise the score of a submission that timed out.

use std::fmt::Write as _;

use outcome::{Graded, SceneResult, SceneStatus};

use crate::escape::{escape, escape_attr};
use crate::text::{
    hint_id, hint_text, overview, points_text, scene_numbers, scene_test_name, seconds, submission_test,
};

/// How one test case came out, as JUnit counts it.
enum Outcome {
    Passed,
    Failure,
    Error,
}

fn outcome(scene: &SceneResult) -> Outcome {
    match scene.status {
        SceneStatus::Pass => Outcome::Passed,
        SceneStatus::Fail | SceneStatus::TimedOut | SceneStatus::NotRun => Outcome::Failure,
        SceneStatus::Error => Outcome::Error,
    }
}

/// A test case ready to print.
struct Case {
    name: String,
    classname: String,
    time: f64,
    outcome: Outcome,
    /// The one-line reason (the `message` attribute) and the full text (the element's content).
    message: String,
    text: String,
    kind: &'static str,
    /// The case's images, as `[[ATTACHMENT|path]]` lines.
    attachments: Vec<String>,
}

/// Every submission in `graded` as one JUnit XML document: a `<testsuite>` per submission (in the order
/// given), a `<testcase>` per scene (`classname` = `student.model`), a rejected submission as one
/// failing test case carrying its problems, and a tool error as an `<error>`. Properties carry the file,
/// status, score and hint id. All text is XML-escaped; characters XML cannot hold become U+FFFD.
pub fn junit(graded: &[Graded]) -> String {
    let suites: Vec<(&Graded, Vec<Case>)> = graded.iter().map(|g| (g, cases(g))).collect();
    let count = |f: fn(&Outcome) -> bool| suites.iter().flat_map(|(_, c)| c).filter(|c| f(&c.outcome)).count();
    let tests: usize = suites.iter().map(|(_, c)| c.len()).sum();
    let failures = count(|o| matches!(o, Outcome::Failure));
    let errors = count(|o| matches!(o, Outcome::Error));
    let time: f64 = graded.iter().map(|g| seconds(g.seconds)).sum();

    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<testsuites name=\"shadecheck\" tests=\"{tests}\" failures=\"{failures}\" errors=\"{errors}\" \
         skipped=\"0\" time=\"{time:.3}\">"
    );
    for (g, cases) in &suites {
        suite(&mut out, g, cases);
    }
    out.push_str("</testsuites>\n");
    out
}

fn cases(graded: &Graded) -> Vec<Case> {
    let mut cases: Vec<Case> = graded
        .scenes
        .iter()
        .map(|scene| {
            let outcome = outcome(scene);
            let kind = match outcome {
                Outcome::Error => "error",
                _ => scene.status.code(),
            };
            let mut text = scene_numbers(scene, graded.lang);
            if let Some(hint) = crate::text::hint_for(graded, scene) {
                text.push_str("\n\n");
                text.push_str(&hint_text(hint, graded.lang));
            }
            let attachments = scene
                .images
                .iter()
                .flat_map(|i| [&i.reference, &i.submission, &i.diff])
                .map(|p| format!("[[ATTACHMENT|{}]]", p.display()))
                .collect();
            Case {
                name: scene_test_name(scene),
                classname: format!("{}.{}", graded.student, scene.model),
                time: seconds(scene.seconds),
                outcome,
                message: scene.message.text.clone(),
                text,
                kind,
                attachments,
            }
        })
        .collect();
    if let Some(test) = submission_test(graded) {
        cases.push(Case {
            name: test.name,
            classname: format!("{}.{}", graded.student, crate::text::model_name(graded)),
            time: 0.0,
            outcome: if test.tool_error { Outcome::Error } else { Outcome::Failure },
            message: test.message,
            text: test.output,
            kind: if test.tool_error { "tool-error" } else { "rejected" },
            attachments: Vec::new(),
        });
    }
    cases
}

fn suite(out: &mut String, graded: &Graded, cases: &[Case]) {
    let failures = cases.iter().filter(|c| matches!(c.outcome, Outcome::Failure)).count();
    let errors = cases.iter().filter(|c| matches!(c.outcome, Outcome::Error)).count();
    let _ = writeln!(
        out,
        "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{failures}\" errors=\"{errors}\" skipped=\"0\" \
         time=\"{:.3}\">",
        escape_attr(&graded.student),
        cases.len(),
        seconds(graded.seconds)
    );
    out.push_str("    <properties>\n");
    let mut properties = vec![
        ("file", graded.file.clone()),
        ("status", graded.status.code().to_string()),
        ("score", points_text(graded.score)),
        ("max_score", points_text(graded.max_score)),
    ];
    if let Some(model) = &graded.judged_model {
        properties.push(("judged_model", model.clone()));
    }
    if let Some(hint) = &graded.hint {
        properties.push(("hint", hint_id(hint)));
    }
    if let Some(adapter) = &graded.adapter {
        properties.push(("adapter", adapter.clone()));
    }
    for (name, value) in properties {
        let _ = writeln!(out, "      <property name=\"{name}\" value=\"{}\"/>", escape_attr(&value));
    }
    out.push_str("    </properties>\n");
    for case in cases {
        let _ = write!(
            out,
            "    <testcase name=\"{}\" classname=\"{}\" file=\"{}\" time=\"{:.3}\"",
            escape_attr(&case.name),
            escape_attr(&case.classname),
            escape_attr(&graded.file),
            case.time
        );
        let element = match case.outcome {
            Outcome::Passed => {
                out.push_str("/>\n");
                continue;
            }
            Outcome::Failure => "failure",
            Outcome::Error => "error",
        };
        let _ = writeln!(
            out,
            ">\n      <{element} message=\"{}\" type=\"{}\">{}</{element}>",
            escape_attr(&case.message),
            case.kind,
            escape(&case.text)
        );
        if !case.attachments.is_empty() {
            let _ = writeln!(out, "      <system-out>{}</system-out>", escape(&case.attachments.join("\n")));
        }
        out.push_str("    </testcase>\n");
    }
    let _ = writeln!(out, "    <system-out>{}</system-out>", escape(&overview(graded)));
    out.push_str("  </testsuite>\n");
}
