//! The plain-text pieces every format shares: test names, a scene's numbers, the problems, the hint.

use outcome::message::sci;
use outcome::{Graded, Hint, Problem, SceneResult, Stage, Status};

use crate::labels::labels;

/// `model: scene` (e.g. `phong: non-uniform-scale`), the name each platform gives a scene's test.
pub(crate) fn scene_test_name(scene: &SceneResult) -> String {
    format!("{}: {}", scene.model, scene.scene)
}

/// The model a submission is graded as, for naming its tests: the judged one, else the expected one.
pub(crate) fn model_name(graded: &Graded) -> &str {
    graded.judged_model.as_deref().or(graded.expected_model.as_deref()).unwrap_or("shader")
}

/// `max_error / tolerance`, where both are known, finite and the tolerance positive.
pub(crate) fn ratio(scene: &SceneResult) -> Option<f64> {
    match (scene.max_error, scene.tolerance) {
        (Some(e), Some(t)) if e.is_finite() && t.is_finite() && t > 0.0 => Some(f64::from(e) / f64::from(t)),
        _ => None,
    }
}

/// An error value as the messages write it (`6.20e-2`), or `—` when unknown.
pub(crate) fn error_text(value: Option<f32>) -> String {
    value.map_or_else(|| "—".to_string(), |v| sci(f64::from(v)))
}

/// A ratio to the tolerance: `31.0×`, or `—`.
pub(crate) fn ratio_text(ratio: Option<f64>) -> String {
    match ratio {
        Some(r) if r >= 100.0 => format!("{r:.0}×"),
        Some(r) if r >= 10.0 => format!("{r:.1}×"),
        Some(r) => format!("{r:.2}×"),
        None => "—".to_string(),
    }
}

/// A point value without float noise: `2`, `2.5`, `0.333333`.
pub(crate) fn points_text(value: f64) -> String {
    format!("{}", round6(finite(value)))
}

/// `value`, or 0 where it is NaN or infinite (JSON and the platforms have no such numbers).
pub(crate) fn finite(value: f64) -> f64 {
    if value.is_finite() {
        value
    } else {
        0.0
    }
}

/// `value` rounded to 6 decimals, so sums of rubric points print as written (`0.3`, not `0.30000000000000004`).
pub(crate) fn round6(value: f64) -> f64 {
    let rounded = (value * 1e6).round() / 1e6;
    if rounded == 0.0 {
        0.0
    } else {
        rounded
    }
}

/// Seconds with millisecond precision, non-negative and finite.
pub(crate) fn seconds(value: f64) -> f64 {
    (finite(value).max(0.0) * 1e3).round() / 1e3
}

/// The exempt pixels as a count and a share of the scene's pixels, `12 (0.3%)`, and those of them with a
/// wrong colour: `12 (0.3%), 1 with a wrong colour, the worst at (4, 7)`.
pub(crate) fn exempt_text(scene: &SceneResult, lang: outcome::Lang) -> String {
    match exempt_parts(scene, lang) {
        (count, Some(differing)) => format!("{count}, {differing}"),
        (count, None) => count,
    }
}

/// [`exempt_text`]'s two parts: the count and share, and (when there are any) the wrong-colour ones.
pub(crate) fn exempt_parts(scene: &SceneResult, lang: outcome::Lang) -> (String, Option<String>) {
    let total = scene.compared + scene.exempt;
    let count = if total == 0 {
        scene.exempt.to_string()
    } else {
        format!("{} ({:.1}%)", scene.exempt, 100.0 * scene.exempt as f64 / total as f64)
    };
    let differing = (scene.exempt_differing > 0).then(|| {
        let mut text = format!("{} {}", scene.exempt_differing, labels(lang).exempt_differing);
        if let Some((x, y, _)) = scene.exempt_worst {
            text += &format!(" ({x}, {y})");
        }
        text
    });
    (count, differing)
}

/// The non-finite pixels: `0`, or `3 (first at 10, 4)`.
pub(crate) fn non_finite_text(scene: &SceneResult, lang: outcome::Lang) -> String {
    match scene.non_finite {
        Some(n) if n.count > 0 => format!("{} ({} {}, {})", n.count, labels(lang).first_at, n.first.0, n.first.1),
        _ => "0".to_string(),
    }
}

/// A scene's numbers on one line each: max error, tolerance, ratio, RMSE, pixels, non-finite pixels.
/// The hint a failing scene's test carries: the submission's, for a rendered scene (a page's check
/// carries its own in its message).
pub(crate) fn hint_for<'a>(graded: &'a outcome::Graded, scene: &SceneResult) -> Option<&'a outcome::Hint> {
    graded.hint.as_ref().filter(|_| !scene.status.passed() && !outcome::page::is_page_check(&scene.scene))
}

/// A page's check (`page-normals`, …) has no pixels to count: no numbers.
pub(crate) fn scene_numbers(scene: &SceneResult, lang: outcome::Lang) -> String {
    if outcome::page::is_page_check(&scene.scene) {
        return String::new();
    }
    let l = labels(lang);
    let mut lines = vec![
        format!("{}: {}", l.max_error, error_text(scene.max_error)),
        format!("{}: {}", l.tolerance, error_text(scene.tolerance)),
        format!("{}: {}", l.ratio, ratio_text(ratio(scene))),
        format!("{}: {}", l.rmse, error_text(scene.rmse)),
        format!("{}: {}", l.compared, scene.compared),
        format!("{}: {}", l.exempt, exempt_text(scene, lang)),
        format!("{}: {}", l.non_finite, non_finite_text(scene, lang)),
    ];
    if let Some((x, y)) = scene.worst_pixel {
        lines.push(format!("{}: ({x}, {y})", l.worst_pixel));
    }
    if let Some(reading) = &scene.reading {
        lines.push(format!("{}: {reading}", l.reading));
    }
    lines.join("\n")
}

/// A scene's message and numbers, the text of its test.
pub(crate) fn scene_output(scene: &SceneResult, lang: outcome::Lang) -> String {
    let numbers = scene_numbers(scene, lang);
    let mut out =
        if numbers.is_empty() { scene.message.text.clone() } else { format!("{}\n{numbers}", scene.message.text) };
    if let Some(ill) = &scene.ill_conditioned {
        out.push_str(&format!("\n{}", ill.note.text));
        for cause in &ill.causes {
            out.push_str(&format!("\n  - {}", cause.text));
        }
    }
    if let Some(note) = &scene.hidden_on_canvas {
        out.push_str(&format!("\n{}", note.text));
    }
    out
}

/// `read`, `validate`, `interface`, `render`.
pub(crate) fn stage_code(stage: Stage) -> &'static str {
    match stage {
        Stage::Read => "read",
        Stage::Validate => "validate",
        Stage::Interface => "interface",
        Stage::Render => "render",
    }
}

/// `file:line:column`, where the problem has a location.
pub(crate) fn location_text(problem: &Problem) -> Option<String> {
    problem.location.as_ref().map(|l| format!("{}:{}:{}", l.file, l.line, l.column))
}

/// The source line under a problem with a caret at its column, as a compiler prints it:
/// ```text
///   12 | let n = normalize(normal);
///      |         ^
/// ```
/// Tabs before the column are kept, so the caret lines up in any tab width.
pub(crate) fn source_excerpt(problem: &Problem) -> Option<String> {
    let location = problem.location.as_ref()?;
    let number = location.line.to_string();
    let gutter = " ".repeat(number.len());
    let source: String = location.source_line.chars().filter(|c| *c != '\n' && *c != '\r').collect();
    let before = location.column.saturating_sub(1) as usize;
    let pad: String =
        source.chars().chain(std::iter::repeat(' ')).take(before).map(|c| if c == '\t' { '\t' } else { ' ' }).collect();
    Some(format!("{number} | {source}\n{gutter} | {pad}^"))
}

/// One problem as text: its message (prefixed with its location unless the message starts with it),
/// the source excerpt, and the tool's own diagnostic.
pub(crate) fn problem_text(problem: &Problem) -> String {
    let mut out = String::new();
    match location_text(problem) {
        Some(at) if !problem.message.text.starts_with(&at) => out.push_str(&format!("{at}: {}", problem.message.text)),
        _ => out.push_str(&problem.message.text),
    }
    if let Some(excerpt) = source_excerpt(problem) {
        out.push('\n');
        out.push_str(&excerpt);
    }
    if let Some(detail) = problem.detail.as_deref().filter(|d| !d.trim().is_empty()) {
        out.push('\n');
        out.push_str(detail.trim_end());
    }
    out
}

/// Every problem, separated by blank lines.
pub(crate) fn problems_text(graded: &Graded) -> String {
    graded.problems.iter().map(problem_text).collect::<Vec<_>>().join("\n\n")
}

/// A stable identifier of what a hint says: the mistake's id, `wrong-model`, `term-<term>` or `unexplained`.
pub fn hint_id(hint: &Hint) -> String {
    hint.id()
}

/// How sure the hint is, in `lang` (`sure`, `likely`, `weak` are the stable codes in the JSON).
pub(crate) fn confidence_text(hint: &Hint, lang: outcome::Lang) -> String {
    outcome::Localizer::get(lang)
        .render(&outcome::Message::new("hint-confidence").arg("confidence", hint.confidence.as_str()))
}

/// What the hint diagnosed, in `lang`: the mistake's id (two joined by ` + `), or the kind of diagnosis in words.
pub(crate) fn diagnosis_text(hint: &Hint, lang: outcome::Lang) -> String {
    use outcome::{Diagnosis, Message};
    let message = match &hint.diagnosis {
        Diagnosis::Mistake { id } => return id.clone(),
        Diagnosis::Mistakes { ids } => return ids.join(" + "),
        Diagnosis::WrongModel { submitted, expected } => Message::new("diagnosis-wrong-model")
            .arg("submitted", submitted.as_str())
            .arg("expected", expected.as_str()),
        Diagnosis::Term { term, factor } => {
            Message::new("diagnosis-term").arg("term", term.as_str()).arg("factor", format!("{factor:.3}"))
        }
        Diagnosis::Unfinished => Message::new("diagnosis-unfinished"),
        Diagnosis::Rounding => Message::new("diagnosis-rounding"),
        Diagnosis::Unexplained => Message::new("diagnosis-unexplained"),
    };
    outcome::Localizer::get(lang).render(&message)
}

/// The hint as text: its name and advice, then how well it matched.
pub(crate) fn hint_text(hint: &Hint, lang: outcome::Lang) -> String {
    let l = labels(lang);
    let mut out = format!("{}: {}\n{}", l.hint, hint.name.text, hint.advice.text);
    out.push_str(&format!("\n{}: {}", l.confidence, confidence_text(hint, lang)));
    // A rounding diagnosis compares no images.
    if hint.diagnosis != outcome::Diagnosis::Rounding {
        out.push_str(&format!(
            "; {}: {} {} {}",
            l.distance,
            sci(hint.distance),
            l.distance_against,
            sci(hint.reference_distance)
        ));
    }
    if !hint.scenes.is_empty() {
        out.push_str(&format!(" ({}: {})", l.measured_on, hint.scenes.join(", ")));
    }
    out
}

/// The whole submission as text: summary, hint, problems and adapter, for a platform's overall output.
pub(crate) fn overview(graded: &Graded) -> String {
    let mut parts = vec![graded.summary.text.clone()];
    if let Some(language) = &graded.language {
        parts.push(language.text.clone());
    }
    if let Some(hint) = &graded.hint {
        parts.push(hint_text(hint, graded.lang));
    }
    for note in &graded.notes {
        parts.push(note.message.text.clone());
    }
    if !graded.skipped.is_empty() {
        let lines: Vec<String> = graded.skipped.iter().map(|s| format!("{}: {}", s.scene, s.reason.text)).collect();
        parts.push(lines.join("\n"));
    }
    if !graded.problems.is_empty() {
        parts.push(problems_text(graded));
    }
    if let Some(adapter) = &graded.adapter {
        parts.push(format!("{}: {adapter}", labels(graded.lang).adapter));
    }
    parts.join("\n\n")
}

/// The test that stands for the submission itself where there are no scenes to stand for it: a
/// rejected submission (its problems) or a tool error (its summary).
pub(crate) struct SubmissionTest {
    pub name: String,
    /// One line: the summary.
    pub message: String,
    /// Everything: summary and problems.
    pub output: String,
    /// The tool failed (an error, not a failure of the student's).
    pub tool_error: bool,
}

/// The [`SubmissionTest`] of `graded`, if it needs one: when it has problems, or when the tool failed
/// before any scene was judged.
pub(crate) fn submission_test(graded: &Graded) -> Option<SubmissionTest> {
    let tool_error = graded.status == Status::ToolError;
    if graded.problems.is_empty() && !(tool_error && graded.scenes.is_empty()) && graded.status != Status::Rejected {
        return None;
    }
    let stage = if tool_error { "grading" } else { stage_code(graded.stage) };
    let mut output = graded.summary.text.clone();
    if !graded.problems.is_empty() {
        output.push_str("\n\n");
        output.push_str(&problems_text(graded));
    }
    Some(SubmissionTest {
        name: format!("{}: {stage}", model_name(graded)),
        message: graded.summary.text.clone(),
        output,
        tool_error,
    })
}
