//! Events (from a worker, or from an in-process run) into a [`Graded`]: whatever arrived, so a worker
//! that timed out or died still yields the scenes it finished and names the one it was in.

use crate::Lang;
use outcome::message::Message;
use outcome::{Diagnosis, Graded, Problem, SceneResult, SceneStatus, Stage, Status, Text, SCHEMA_VERSION};

use super::job::Event;

/// How a run ended, besides its events.
#[derive(Clone, Debug, PartialEq)]
pub enum Ending {
    /// The worker sent `Done`.
    Finished,
    /// The wall-clock limit ran out after `seconds`.
    TimedOut { seconds: f64 },
    /// The worker stopped without `Done`: `what` says how (a signal, an exit code, its last words).
    Died { what: String },
}

/// What is known about the submission before any event.
#[derive(Clone, Debug)]
pub struct Header {
    pub student: String,
    pub file: String,
    pub expect: Option<scene::ShadingModel>,
    /// The reflection model the assignment names.
    pub reflection: scene::ReflectionModel,
    /// The name of the assignment (`grade --assignment`), if one was given.
    pub assignment: Option<String>,
    pub lang: Lang,
    /// The points the catalog is worth, for a submission rejected before any scene was planned.
    pub max_score: f64,
}

/// Builds the [`Graded`] of `events`.
pub fn assemble(header: &Header, events: &[Event], ending: &Ending, seconds: f64) -> Graded {
    let lang = header.lang;
    let mut graded = Graded {
        schema: SCHEMA_VERSION,
        tool_version: env!("CARGO_PKG_VERSION").to_string(),
        student: header.student.clone(),
        file: header.file.clone(),
        expected_model: header.expect.map(|m| m.name().to_string()),
        judged_model: header.expect.map(|m| m.name().to_string()),
        reflection: header.reflection.name().to_string(),
        assignment: header.assignment.clone(),
        status: Status::Passed,
        stage: Stage::Validate,
        problems: Vec::new(),
        scenes: Vec::new(),
        score: 0.0,
        max_score: 0.0,
        hint: None,
        summary: Text::new(Message::new("summary-passed"), lang),
        adapter: None,
        lang,
        seconds,
        language: None,
        notes: Vec::new(),
        skipped: Vec::new(),
        page: None,
    };
    let mut plan: Vec<(String, String)> = Vec::new();
    let mut started: Option<String> = None;
    let mut done: Vec<Vec<SceneResult>> = Vec::new();
    let mut judged = false;
    let mut tool_error: Option<String> = None;
    for event in events {
        match event {
            Event::Rejected { problems } => {
                graded.stage = problems.iter().map(|p| p.stage).max().unwrap_or(Stage::Validate);
                graded.problems = problems.clone();
            }
            Event::Plan { scenes } => {
                graded.stage = Stage::Render;
                plan = scenes.clone();
            }
            Event::Glsl { language, notes, skipped } => {
                graded.language = Some(language.clone());
                graded.notes = notes.clone();
                graded.skipped = skipped.clone();
            }
            Event::Adapter { name } => graded.adapter = Some(name.clone()),
            Event::SceneStart { scene } => started = Some(scene.clone()),
            Event::SceneDone { results } => {
                started = None;
                done.push(results.clone());
            }
            Event::Judged { model, results } => {
                graded.judged_model = Some(model.clone());
                graded.scenes = results.clone();
                judged = true;
            }
            Event::Hint { hint } => graded.hint = hint.clone(),
            Event::ToolError { what } => tool_error = Some(what.clone()),
            Event::Done => {}
        }
    }
    if !graded.problems.is_empty() {
        graded.status = Status::Rejected;
        graded.max_score = header.max_score;
        graded.summary = rejected_summary(&graded.problems, lang);
        return graded;
    }
    if let (Ending::TimedOut { seconds }, true) = (ending, plan.is_empty() && !judged) {
        // Out of time before the scenes were even planned — still reading, translating and checking the
        // shader, or loading the scenes (a preprocessor bomb, a tiny --timeout): say so; the catalog's
        // points are still what it was worth.
        graded.status = Status::Failed;
        graded.max_score = header.max_score;
        let message = Message::new("summary-timed-out-early").arg("seconds", format!("{seconds:.1}"));
        graded.summary = Text::new(message, lang);
        return graded;
    }
    if !judged {
        // Not every scene finished: take the finished ones as the model asked for (or the first tried),
        // the one in progress as timed out (or failed with the worker), the rest as not run.
        let model = header
            .expect
            .map(|m| m.name().to_string())
            .or_else(|| done.first().and_then(|r| r.first()).map(|r| r.model.clone()));
        graded.judged_model = model.clone();
        for results in &done {
            if let Some(r) = results.iter().find(|r| Some(&r.model) == model.as_ref()).or(results.first()) {
                graded.scenes.push(r.clone());
            }
        }
        let model = model.unwrap_or_default();
        for (name, description) in plan.iter().skip(graded.scenes.len()) {
            let in_progress = started.as_deref() == Some(name.as_str());
            let (status, message) = match (ending, in_progress) {
                (Ending::TimedOut { seconds }, true) => (
                    SceneStatus::TimedOut,
                    Message::new("scene-timed-out").arg("scene", name.as_str()).arg("seconds", format!("{seconds:.1}")),
                ),
                (Ending::Died { what }, true) => {
                    (SceneStatus::Error, Message::new("scene-error").arg("what", what.as_str()))
                }
                (_, true) if tool_error.is_some() => (
                    SceneStatus::Error,
                    Message::new("scene-error").arg("what", tool_error.clone().unwrap_or_default()),
                ),
                _ => (SceneStatus::NotRun, Message::new("scene-not-run")),
            };
            let max_points = graded.scenes.first().map_or(1.0, |s| s.max_points);
            graded.scenes.push(SceneResult::without_figures(
                name,
                description.clone(),
                &model,
                status,
                (0.0, max_points),
                Text::new(message, lang),
            ));
        }
    }
    // `+ 0.0`: the sum of no scenes is -0.0 in IEEE arithmetic, which reports would print as "-0".
    graded.score = graded.scenes.iter().map(|s| s.points).sum::<f64>() + 0.0;
    graded.max_score = graded.scenes.iter().map(|s| s.max_points).sum::<f64>() + 0.0;
    let (passed, total) = (graded.passed_scenes(), graded.scenes.len());
    let numbers = |id: &str| {
        Message::new(id)
            .arg("passed", passed)
            .arg("total", total)
            .arg("score", format!("{}", graded.score))
            .arg("max", format!("{}", graded.max_score))
    };
    let timed_out = graded.scenes.iter().find(|s| s.status == SceneStatus::TimedOut);
    graded.status = if total > 0 && passed == total { Status::Passed } else { Status::Failed };
    graded.summary = if let Some(s) = timed_out {
        let seconds = match ending {
            Ending::TimedOut { seconds } => format!("{seconds:.1}"),
            _ => String::new(),
        };
        Text::new(numbers("summary-timed-out").arg("scene", s.scene.as_str()).arg("seconds", seconds), lang)
    } else if let (Some(what), false) = (&tool_error, judged && total > 0) {
        graded.status = Status::ToolError;
        Text::new(Message::new("summary-tool-error").arg("what", what.as_str()), lang)
    } else if let (Ending::Died { what }, false) = (ending, judged) {
        if graded.scenes.is_empty() {
            graded.status = Status::ToolError;
        }
        Text::new(Message::new("summary-tool-error").arg("what", what.as_str()), lang)
    } else if graded.status == Status::Passed {
        Text::new(numbers("summary-passed"), lang)
    } else if looks_unfinished(&graded) {
        Text::new(numbers("summary-not-done"), lang)
    } else {
        Text::new(numbers("summary-failed"), lang)
    };
    graded
}

/// A submission whose images are the reference without its diffuse term: what the templates render.
fn looks_unfinished(graded: &Graded) -> bool {
    matches!(&graded.hint, Some(h) if h.diagnosis == Diagnosis::Unfinished)
}

fn rejected_summary(problems: &[Problem], lang: Lang) -> Text {
    let first = problems.first().map(|p| p.message.text.clone()).unwrap_or_default();
    Text::new(Message::new("summary-rejected").arg("count", problems.len()).arg("first", first), lang)
}
