//! What a class got wrong, as plain data: how many students made each known mistake (and who), how the
//! scores spread, and how often each scene passes in each model. The class page draws it
//! ([`crate::plots`]); `gradebook.json` carries it as its `summary`, so another tool can take it.

use std::collections::{BTreeMap, BTreeSet};

use outcome::{Diagnosis, Graded, Lang, Localizer, Message, Status};
use serde::{Deserialize, Serialize};

use crate::text::{finite, hint_id};

/// How many bins the score histogram has: tenths of the points available.
pub const SCORE_BINS: usize = 10;

/// One mistake (or other diagnosis) the hints named, and the students whose submissions showed it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MistakeCount {
    /// The mistake's id (`specular-unguarded`), or the hint's id for another diagnosis (`term-diffuse`).
    pub id: String,
    /// Its name in the class's language.
    pub name: String,
    /// The students, each once (a student whose two models show it counts once).
    pub students: Vec<String>,
}

/// How often one scene passed in one model.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ScenePassRate {
    /// The scene's file stem.
    pub scene: String,
    /// The model it was judged as: `gouraud` or `phong`.
    pub model: String,
    /// Submissions in which the scene passed.
    pub passed: usize,
    /// Submissions in which it was graded at all (not rejected before rendering).
    pub graded: usize,
}

/// The class at a glance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClassSummary {
    /// Rows graded (a student's `phong.wgsl` and `gouraud.wgsl` are two).
    pub submissions: usize,
    /// Students (each once, whatever they handed in).
    pub students: usize,
    /// Rows by status code (`passed`, `failed`, `rejected`, `tool-error`).
    pub by_status: BTreeMap<String, usize>,
    /// Each student's share of the points over every model they handed in, in [`SCORE_BINS`] bins of
    /// equal width over [0, 1] (the last holds 1 itself).
    pub score_histogram: Vec<usize>,
    /// The known mistakes by the number of students who made them, most first.
    pub mistakes: Vec<MistakeCount>,
    /// Every scene and model graded, in catalog order.
    pub scenes: Vec<ScenePassRate>,
    /// The same, as sentences in the class's language, for the top of the class page.
    pub sentences: Vec<String>,
}

/// The hint's mistakes as (id, name): each known mistake named (one, or both of two), else the hint's
/// own id and name.
fn named(graded: &Graded, lang: Lang) -> Vec<(String, String)> {
    let mut out = page_mistakes(graded, lang);
    out.extend(hint_mistakes(graded, lang));
    out
}

/// A WebGL page's own mistakes, as (id, name): the first failing mesh's normals and draw's normal
/// matrix, when they are one of the usual mistakes.
fn page_mistakes(graded: &Graded, lang: Lang) -> Vec<(String, String)> {
    let Some(page) = &graded.page else { return Vec::new() };
    let localizer = Localizer::get(lang);
    let normals = page.normals.iter().find(|m| !m.passed).and_then(|m| m.mistake.clone()).map(|m| ("normals", m));
    let matrix = page.normal_matrices.iter().find(|m| !m.passed && m.mistake.as_deref().is_some_and(|k| k != "other"));
    let matrix = matrix.and_then(|m| m.mistake.clone()).map(|m| ("normal-matrix", m));
    normals
        .into_iter()
        .chain(matrix)
        .filter_map(|(kind, code)| {
            let id = format!("page-{kind}-{code}");
            let name = localizer.render_known(&Message::new(format!("page-mistake-{kind}-{code}-name")))?;
            Some((id, name))
        })
        .collect()
}

/// The hint's mistakes.
fn hint_mistakes(graded: &Graded, lang: Lang) -> Vec<(String, String)> {
    let Some(hint) = &graded.hint else { return Vec::new() };
    let localizer = Localizer::get(lang);
    let name_of = |id: &str| {
        localizer.render_known(&Message::new(format!("mistake-{id}-name"))).unwrap_or_else(|| id.to_string())
    };
    match &hint.diagnosis {
        Diagnosis::Mistake { id } => vec![(id.clone(), name_of(id))],
        Diagnosis::Mistakes { ids } => ids.iter().map(|id| (id.clone(), name_of(id))).collect(),
        Diagnosis::Rounding | Diagnosis::Unexplained => Vec::new(),
        _ => vec![(hint_id(hint), hint.name.text.clone())],
    }
}

/// The summary of `graded` (a class's rows), in the language of its rows.
pub fn class_summary(graded: &[Graded]) -> ClassSummary {
    let lang = graded.first().map_or(Lang::default(), |g| g.lang);
    let mut by_status = BTreeMap::new();
    for status in [Status::Passed, Status::Failed, Status::Rejected, Status::ToolError] {
        by_status.insert(status.code().to_string(), graded.iter().filter(|g| g.status == status).count());
    }
    // Per student: points over every model, and the mistakes shown.
    let mut points: BTreeMap<&str, (f64, f64)> = BTreeMap::new();
    let mut mistakes: BTreeMap<String, (String, BTreeSet<String>)> = BTreeMap::new();
    for g in graded {
        let entry = points.entry(g.student.as_str()).or_default();
        entry.0 += finite(g.score);
        entry.1 += finite(g.max_score);
        for (id, name) in named(g, lang) {
            mistakes.entry(id).or_insert_with(|| (name, BTreeSet::new())).1.insert(g.student.clone());
        }
    }
    let mut score_histogram = vec![0; SCORE_BINS];
    for (score, max) in points.values() {
        let share = if *max > 0.0 { (score / max).clamp(0.0, 1.0) } else { 0.0 };
        score_histogram[((share * SCORE_BINS as f64) as usize).min(SCORE_BINS - 1)] += 1;
    }
    let mut mistakes: Vec<MistakeCount> = mistakes
        .into_iter()
        .map(|(id, (name, students))| MistakeCount { id, name, students: students.into_iter().collect() })
        .collect();
    mistakes.sort_by(|a, b| b.students.len().cmp(&a.students.len()).then_with(|| a.id.cmp(&b.id)));
    let mut scenes: Vec<ScenePassRate> = Vec::new();
    for g in graded {
        for s in &g.scenes {
            let at = match scenes.iter().position(|r| r.scene == s.scene && r.model == s.model) {
                Some(at) => at,
                None => {
                    scenes.push(ScenePassRate { scene: s.scene.clone(), model: s.model.clone(), passed: 0, graded: 0 });
                    scenes.len() - 1
                }
            };
            scenes[at].graded += 1;
            scenes[at].passed += usize::from(s.status.passed());
        }
    }
    let students = points.len();
    let localizer = Localizer::get(lang);
    let mut sentences = vec![localizer.render(
        &Message::new("class-summary-passed")
            .arg("passed", by_status[Status::Passed.code()])
            .arg("total", graded.len()),
    )];
    sentences.extend(mistakes.iter().take(5).map(|m| {
        localizer.render(
            &Message::new("class-summary-mistake")
                .arg("count", m.students.len())
                .arg("total", students)
                .arg("name", m.name.as_str()),
        )
    }));
    if let Some(worst) = scenes.iter().filter(|r| r.graded > 0 && r.passed < r.graded).min_by(|a, b| {
        (a.passed * b.graded).cmp(&(b.passed * a.graded)).then_with(|| (&a.scene, &a.model).cmp(&(&b.scene, &b.model)))
    }) {
        sentences.push(
            localizer.render(
                &Message::new("class-summary-scene")
                    .arg("scene", format!("{}: {}", worst.model, worst.scene))
                    .arg("passed", worst.passed)
                    .arg("graded", worst.graded),
            ),
        );
    }
    ClassSummary { submissions: graded.len(), students, by_status, score_histogram, mistakes, scenes, sentences }
}
