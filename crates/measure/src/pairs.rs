//! Hints for two mistakes at once: every compatible pair of known mistakes (both edits made in one
//! model answer, in each reflection model and shading model they apply to) graded as a student's
//! submission is, hints on, and what the hint names held against what is there. The figures the
//! assignments issue asks for: how often the hint names at least one of the two (target ≥ 90 %) and
//! how often it names something that is not there (target ≤ 5 %).

use std::path::PathBuf;
use std::time::Instant;

use grade::grader::{grade_source, Header, Submission};
use grade::mistakes::{Mistake, KNOWN};
use grade::{Diagnosis, Hint, Status};
use grade::{GradeOptions, Isolation};
use scene::{ReflectionModel, ShadingModel};
use serde::{Deserialize, Serialize};

use crate::MeasureError;

/// What the hint said of one pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Named {
    /// Both mistakes (or mistakes whose images are theirs).
    Both,
    /// One of the two, and nothing that is not there.
    One,
    /// A mistake, a pair or a diagnosis (the other shading model, an unfinished shader) that is not
    /// there — with or without one of the two.
    Absent,
    /// No mistake: the term fit or the region (a description, not a name).
    Description,
    /// The pair's images pass: the two edits cancel or change nothing the catalog sees.
    Passes,
}

/// One pair graded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairOutcome {
    pub reflection: String,
    pub model: String,
    pub first: String,
    pub second: String,
    /// The hint's id (`Hint::id`), `None` when it passed.
    pub hint: Option<String>,
    /// The hint's equivalents: mistakes whose images are the named ones'.
    pub equivalent: Vec<String>,
    pub confidence: Option<String>,
    pub named: Named,
}

/// Every pair, graded on one adapter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairStudy {
    pub adapter: String,
    /// Pairs whose edits cannot be made together (one edits the other's text), per reflection model.
    pub incompatible: usize,
    pub outcomes: Vec<PairOutcome>,
    pub seconds: f64,
}

/// Counts over some outcomes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Pairs that fail (the denominators).
    pub failing: usize,
    pub both: usize,
    pub one: usize,
    pub absent: usize,
    /// Absent, but one of the two named as well.
    pub absent_with_one: usize,
    pub description: usize,
    pub passes: usize,
}

impl Tally {
    /// The tally of `outcomes`.
    pub fn of<'a>(outcomes: impl IntoIterator<Item = &'a PairOutcome>) -> Tally {
        let mut t = Tally::default();
        for o in outcomes {
            match o.named {
                Named::Both => t.both += 1,
                Named::One => t.one += 1,
                Named::Absent => t.absent += 1,
                Named::Description => t.description += 1,
                Named::Passes => t.passes += 1,
            }
            if o.named == Named::Absent && names_one_of(o) {
                t.absent_with_one += 1;
            }
        }
        t.failing = t.both + t.one + t.absent + t.description;
        t
    }

    /// The fraction of failing pairs for which the hint names at least one of the two.
    pub fn names_one_rate(&self) -> f64 {
        rate(self.both + self.one + self.absent_with_one, self.failing)
    }

    /// The fraction of failing pairs for which the hint names something that is not there.
    pub fn absent_rate(&self) -> f64 {
        rate(self.absent, self.failing)
    }
}

fn rate(n: usize, of: usize) -> f64 {
    if of == 0 {
        0.0
    } else {
        n as f64 / of as f64
    }
}

/// Whether the hint of `o` names one of the pair (itself or through an equivalent).
fn names_one_of(o: &PairOutcome) -> bool {
    let pair = [o.first.as_str(), o.second.as_str()];
    let ids: Vec<&str> = o.hint.as_deref().map(|h| h.split('+').collect()).unwrap_or_default();
    ids.iter().chain(o.equivalent.iter().map(String::as_str).collect::<Vec<_>>().iter()).any(|id| pair.contains(id))
}

/// How the hint of a failing submission made with `first` and `second` compares with them. A named
/// mistake is there if it is one of the two, or if the hint says its images are the very same as one
/// of the two's (an equivalent, e.g. the reflection's sign and the eye vector's sign).
pub fn classify(hint: &Hint, first: &str, second: &str) -> Named {
    let pair = [first, second];
    match &hint.diagnosis {
        Diagnosis::Mistake { id } => {
            if pair.contains(&id.as_str()) || hint.equivalent.iter().any(|e| pair.contains(&e.as_str())) {
                Named::One
            } else {
                Named::Absent
            }
        }
        Diagnosis::Mistakes { ids } => {
            // Each named mistake that is not one of the two must be matched by a distinct one of the
            // two that the hint calls its equivalent.
            let unnamed = pair.iter().filter(|p| !ids.iter().any(|id| id == *p));
            let covered = unnamed.filter(|p| hint.equivalent.iter().any(|e| e == *p)).count();
            let strangers = ids.iter().filter(|id| !pair.contains(&id.as_str())).count();
            if strangers <= covered {
                Named::Both
            } else {
                Named::Absent
            }
        }
        Diagnosis::WrongModel { .. } | Diagnosis::Unfinished => Named::Absent,
        Diagnosis::Term { .. } | Diagnosis::Rounding | Diagnosis::Unexplained => Named::Description,
    }
}

/// The pairs of known mistakes that can be made in `model`'s answer in `reflection`, in catalog
/// order: `(first, second, source)`, and how many pairs' edits could not be made together.
pub fn pairs_in(
    model: ShadingModel,
    reflection: ReflectionModel,
) -> (Vec<(&'static Mistake, &'static Mistake, String)>, usize) {
    let (_, answer) = shaders::model_answer_in(model, reflection);
    let applicable: Vec<&Mistake> = KNOWN.iter().filter(|m| m.applies_in(model, reflection)).collect();
    let (mut pairs, mut incompatible) = (Vec::new(), 0);
    for (i, a) in applicable.iter().enumerate() {
        for b in &applicable[i + 1..] {
            match a.combined_with(b, answer) {
                Some(source) => pairs.push((*a, *b, source)),
                None => incompatible += 1,
            }
        }
    }
    (pairs, incompatible)
}

/// Grades every pair of every reflection and shading model on the adapter `grade` picks by default
/// (in this process, hints on, the known mistakes' renders kept in `cache` between pairs, as a batch
/// keeps them), reporting progress through `progress`.
///
/// Errors: a pair that the grader could not grade at all (no adapter, a scene that does not load).
pub fn measure(cache: PathBuf, progress: &dyn Fn(&str)) -> Result<PairStudy, MeasureError> {
    let started = Instant::now();
    let mut outcomes = Vec::new();
    let mut incompatible = 0;
    let mut adapter = String::new();
    for reflection in ReflectionModel::ALL {
        for model in ShadingModel::ALL {
            let (pairs, skipped) = pairs_in(model, reflection);
            incompatible += skipped;
            progress(&format!(
                "pairs of mistakes: {} {} ({} pairs, {:.0} s so far)",
                reflection.name(),
                model.name(),
                pairs.len(),
                started.elapsed().as_secs_f64()
            ));
            for (first, second, source) in pairs {
                let options = GradeOptions {
                    expect: Some(model),
                    reflection,
                    cache: Some(cache.clone()),
                    isolation: Isolation::InProcess,
                    ..GradeOptions::new(PathBuf::new())
                };
                let file = format!("{}+{}.wgsl", first.id, second.id);
                let header = Header {
                    student: file.clone(),
                    file: file.clone(),
                    expect: Some(model),
                    reflection,
                    assignment: None,
                    lang: grade::Lang::En,
                    max_score: 0.0,
                };
                let submission = Submission { file: file.clone(), source, glsl: None };
                let graded = grade_source(&header, submission, &options, Instant::now());
                if let Some(name) = &graded.adapter {
                    adapter.clone_from(name);
                }
                let named = match (&graded.status, &graded.hint) {
                    (Status::Passed, _) => Named::Passes,
                    (Status::Failed, Some(hint)) => classify(hint, first.id, second.id),
                    _ => {
                        return Err(MeasureError::Process {
                            command: format!("grading {file} ({} {})", reflection.name(), model.name()),
                            reason: format!("{:?} at stage {:?}: {:?}", graded.status, graded.stage, graded.problems),
                        })
                    }
                };
                outcomes.push(PairOutcome {
                    reflection: reflection.name().to_string(),
                    model: model.name().to_string(),
                    first: first.id.to_string(),
                    second: second.id.to_string(),
                    hint: graded.hint.as_ref().map(Hint::id),
                    equivalent: graded.hint.as_ref().map(|h| h.equivalent.clone()).unwrap_or_default(),
                    confidence: graded.hint.as_ref().map(|h| h.confidence.clone()),
                    named,
                });
            }
        }
    }
    Ok(PairStudy { adapter, incompatible, outcomes, seconds: started.elapsed().as_secs_f64() })
}

#[cfg(test)]
mod tests {
    use super::*;
    use grade::Text;
    use grade::{Lang, Message};

    fn hint(diagnosis: Diagnosis, equivalent: &[&str]) -> Hint {
        let text = Text::new(Message::new("hint-rounding"), Lang::En);
        Hint {
            diagnosis,
            distance: 0.0,
            reference_distance: 1.0,
            confidence: "sure".into(),
            scenes: Vec::new(),
            region: None,
            name: text.clone(),
            advice: text,
            runners_up: Vec::new(),
            equivalent: equivalent.iter().map(|s| s.to_string()).collect(),
        }
    }

    fn one(id: &str) -> Diagnosis {
        Diagnosis::Mistake { id: id.into() }
    }

    fn two(a: &str, b: &str) -> Diagnosis {
        Diagnosis::Mistakes { ids: vec![a.into(), b.into()] }
    }

    #[test]
    fn what_the_hint_names_is_held_to_the_pair() {
        let (a, b) = ("ambient-missing", "reflection-sign");
        assert_eq!(classify(&hint(one(a), &[]), a, b), Named::One);
        assert_eq!(classify(&hint(one("eye-vector-sign"), &[b]), a, b), Named::One, "an equivalent of one");
        assert_eq!(classify(&hint(one("shininess-halved"), &[]), a, b), Named::Absent);
        assert_eq!(classify(&hint(two(a, b), &[]), a, b), Named::Both);
        assert_eq!(classify(&hint(two(a, "eye-vector-sign"), &[b]), a, b), Named::Both);
        assert_eq!(classify(&hint(two(a, "shininess-halved"), &[]), a, b), Named::Absent);
        let wrong = Diagnosis::WrongModel { submitted: "gouraud".into(), expected: "phong".into() };
        assert_eq!(classify(&hint(wrong, &[]), a, b), Named::Absent);
        let term = Diagnosis::Term { term: "specular".into(), factor: 0.0 };
        assert_eq!(classify(&hint(term, &[]), a, b), Named::Description);
    }

    #[test]
    fn the_tally_counts_a_pair_named_with_something_absent_as_naming_one_too() {
        let outcome = |hint: &str, named| PairOutcome {
            reflection: "phong".into(),
            model: "phong".into(),
            first: "ambient-missing".into(),
            second: "reflection-sign".into(),
            hint: Some(hint.into()),
            equivalent: Vec::new(),
            confidence: Some("likely".into()),
            named,
        };
        let outcomes = [
            outcome("ambient-missing+reflection-sign", Named::Both),
            outcome("ambient-missing", Named::One),
            outcome("ambient-missing+shininess-halved", Named::Absent),
            outcome("term-specular", Named::Description),
        ];
        let t = Tally::of(&outcomes);
        assert_eq!((t.failing, t.both, t.one, t.absent, t.absent_with_one, t.description), (4, 1, 1, 1, 1, 1));
        assert_eq!(t.names_one_rate(), 0.75);
        assert_eq!(t.absent_rate(), 0.25);
    }

    #[test]
    fn every_reflection_and_shading_model_has_pairs_to_grade() {
        for reflection in ReflectionModel::ALL {
            for model in ShadingModel::ALL {
                let (pairs, _) = pairs_in(model, reflection);
                assert!(pairs.len() >= 45, "{} {}: {} pairs", reflection.name(), model.name(), pairs.len());
            }
        }
    }
}
