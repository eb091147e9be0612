//! The mutation matrix: for each known mistake and catalog scene, how far the mistaken shader's image
//! lies from the reference, as a multiple of the tolerance (its separation margin).

use serde::{Deserialize, Serialize};

use crate::sweep::Coordinates;

/// A mistake counts as caught on a scene when its max error is at least this many times the widest
/// tolerance: the promise `grade::mistakes::Mistake::exposed_by` makes (and
/// `tests/it/conformance.rs::a_wrong_shader_is_rejected` checks).
pub const MIN_MARGIN: f32 = 10.0;

/// A caught mistake must be caught on at least this many scenes.
pub const MIN_SCENES: usize = 2;

/// The mutation matrix at one point of the sweep, for one model: a row per known mistake that applies
/// to the model, a column per scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Matrix {
    pub at: Coordinates,
    pub scenes: Vec<String>,
    pub rows: Vec<Row>,
}

/// One mistake's errors, scene by scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The mistake's id (`grade::mistakes::KNOWN`).
    pub mistake: String,
    /// Per scene, the max per-channel error against the nearest accepted reference reading; `None`
    /// where the image holds NaN or infinite pixels (infinitely wrong).
    pub errors: Vec<Option<f32>>,
    /// Per scene, the pixels whose error (against that nearest reading) exceeds [`MIN_MARGIN`] times
    /// the widest tolerance: how much of the image the margin rests on.
    #[serde(default)]
    pub evidence: Vec<u64>,
}

/// `error` over `tolerance`; infinite for a non-finite image.
pub fn margin(error: Option<f32>, tolerance: f32) -> f32 {
    error.map_or(f32::INFINITY, |e| e / tolerance)
}

impl Row {
    /// The margins over `tolerance`, scene by scene.
    pub fn margins(&self, tolerance: f32) -> Vec<f32> {
        self.errors.iter().map(|&e| margin(e, tolerance)).collect()
    }
}

/// The `k`-th largest of `values` (0: the largest), or 0 if there are fewer.
pub fn kth_largest(values: &[f32], k: usize) -> f32 {
    let mut sorted = values.to_vec();
    sorted.sort_by(|a, b| b.total_cmp(a));
    sorted.get(k).copied().unwrap_or(0.0)
}

/// How well one matrix (or the element-wise minimum of several) catches its mistakes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Score {
    /// Rows (mistake × model).
    pub mistakes: usize,
    /// Rows with a margin ≥ [`MIN_MARGIN`] on at least one scene …
    pub caught_once: usize,
    /// … and on at least [`MIN_SCENES`] scenes.
    pub caught: usize,
    /// The smallest, over rows, of the row's [`MIN_SCENES`]-th best margin: the criterion's slack.
    pub weakest: f32,
    /// The row it belongs to, `mistake (model)`.
    pub weakest_row: String,
}

/// Margins per row label (`mistake (model)`), over scenes: the input of [`Margins::score`] and of the quick subset.
#[derive(Clone, Debug, PartialEq)]
pub struct Margins {
    pub scenes: Vec<String>,
    pub rows: Vec<(String, Vec<f32>)>,
}

impl Margins {
    /// The margins of `matrices` (one per model, all on one adapter or combined), over `tolerance`.
    pub fn of(matrices: &[&Matrix], tolerance: f32) -> Margins {
        let scenes = matrices.first().map(|m| m.scenes.clone()).unwrap_or_default();
        let rows = matrices
            .iter()
            .flat_map(|m| m.rows.iter().map(move |r| (format!("{} ({})", r.mistake, m.at.model), r.margins(tolerance))))
            .collect();
        Margins { scenes, rows }
    }

    /// The element-wise minimum of `all` (the same rows and scenes): a margin every adapter keeps.
    pub fn min_of(all: &[Margins]) -> Margins {
        let mut out = all.first().cloned().unwrap_or(Margins { scenes: Vec::new(), rows: Vec::new() });
        for other in &all[1.min(all.len())..] {
            for ((label, row), (other_label, other_row)) in out.rows.iter_mut().zip(&other.rows) {
                debug_assert_eq!(label, other_label);
                for (a, b) in row.iter_mut().zip(other_row) {
                    *a = a.min(*b);
                }
            }
        }
        out
    }

    /// One row per mistake (rows are labelled `mistake (model)`): the element-wise minimum over its
    /// models, so a scene that catches the row catches the mistake in every model it applies to.
    pub fn by_mistake(&self) -> Margins {
        let mut rows: Vec<(String, Vec<f32>)> = Vec::new();
        for (label, row) in &self.rows {
            let id = label.split(' ').next().unwrap_or_default();
            match rows.iter_mut().find(|(l, _)| l == id) {
                Some((_, merged)) => merged.iter_mut().zip(row).for_each(|(a, b)| *a = a.min(*b)),
                None => rows.push((id.to_string(), row.clone())),
            }
        }
        Margins { scenes: self.scenes.clone(), rows }
    }

    /// How many mistakes are caught, and with what slack.
    pub fn score(&self) -> Score {
        let mut score = Score {
            mistakes: self.rows.len(),
            caught_once: 0,
            caught: 0,
            weakest: f32::INFINITY,
            weakest_row: String::new(),
        };
        for (label, row) in &self.rows {
            let over = row.iter().filter(|&&m| m >= MIN_MARGIN).count();
            score.caught_once += usize::from(over >= 1);
            score.caught += usize::from(over >= MIN_SCENES);
            let kth = kth_largest(row, MIN_SCENES - 1);
            if kth < score.weakest || score.weakest_row.is_empty() {
                score.weakest = kth;
                score.weakest_row = label.clone();
            }
        }
        score
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mistake_is_caught_on_two_scenes_with_ten_times_the_tolerance() {
        let m = Margins {
            scenes: vec!["a".into(), "b".into(), "c".into()],
            rows: vec![
                ("twice".into(), vec![50.0, 10.0, 1.0]),
                ("once".into(), vec![f32::INFINITY, 9.9, 0.0]),
                ("never".into(), vec![2.0, 3.0, 4.0]),
            ],
        };
        let s = m.score();
        assert_eq!((s.mistakes, s.caught_once, s.caught), (3, 2, 1));
        assert_eq!((s.weakest, s.weakest_row.as_str()), (3.0, "never"));
        let other = Margins {
            rows: vec![("twice".into(), vec![5.0, 20.0, 1.0]), m.rows[1].clone(), m.rows[2].clone()],
            ..m.clone()
        };
        assert_eq!(Margins::min_of(&[m.clone(), other]).rows[0].1, vec![5.0, 10.0, 1.0]);
        let models = Margins {
            rows: vec![("x (gouraud)".into(), vec![5.0, 20.0, 1.0]), ("x (phong)".into(), vec![50.0, 10.0, 1.0])],
            ..m
        };
        assert_eq!(models.by_mistake().rows, vec![("x".to_string(), vec![5.0, 10.0, 1.0])]);
        assert_eq!(margin(None, 1e-3), f32::INFINITY);
        assert_eq!(margin(Some(0.25), 0.0078125), 32.0); // 2⁻² / 2⁻⁷, exact in f32
    }
}
