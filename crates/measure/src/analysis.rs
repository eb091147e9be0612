//! What the sweep says: the curve (time against error per image size × tessellation × arithmetic), its
//! Pareto front, the defaults it chooses, the scenes that expose each mistake, and the quick subset.

use serde::{Deserialize, Serialize};

use crate::matrix::{margin, Margins, Score, MIN_MARGIN, MIN_SCENES};
use crate::sweep::{Coordinates, Sweep};
use crate::variant::CATALOG_TESSELLATION;
use reference::Precision;

/// One point of the curve: an image size, tessellation and reference arithmetic, over both models and
/// every adapter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    pub side: u32,
    pub tessellation: f64,
    pub precision: Precision,
    /// Seconds to grade one submission over the catalog, the mean over models and adapters.
    pub seconds: f64,
    /// The largest noise floor over models and adapters, as a fraction of that adapter's tolerance.
    pub noise_ratio: f32,
    /// The mutation score with the margins every adapter keeps (element-wise minimum).
    pub score: Score,
    /// On the Pareto front of time against the weakest margin, among the points of its arithmetic
    /// ([`pareto`]).
    pub pareto: bool,
    /// The smallest evidence of a mistake: over rows (mistake × model) and adapters, the pixels over
    /// [`MIN_MARGIN`] × the widest tolerance on the row's [`MIN_SCENES`]-th best catching scene (0 for a
    /// row caught on fewer). See [`MIN_EVIDENCE`].
    #[serde(default)]
    pub evidence: u64,
    /// The row it belongs to, `mistake (model)`.
    #[serde(default)]
    pub evidence_row: String,
}

/// The fewest pixels a mistake's margin may rest on, on each of its [`MIN_SCENES`] catching scenes: an
/// 8×8 patch. The margin is a maximum, which one pixel can carry; the evidence says how much of the
/// image carries it, so a mistake that shows only in a small region (a highlight, a rim) — and those
/// not yet in the catalog — needs pixels there to be seen at all. It is a judgement, not a measurement:
/// the report prints the evidence of every point beside it.
pub const MIN_EVIDENCE: u64 = 64;

impl CurvePoint {
    /// Every mistake caught with margin ≥ 10× on at least two scenes.
    pub fn catches_all(&self) -> bool {
        self.score.caught == self.score.mistakes
    }

    /// [`CurvePoint::catches_all`], each on at least [`MIN_EVIDENCE`] pixels.
    pub fn catches_all_visibly(&self) -> bool {
        self.catches_all() && self.evidence >= MIN_EVIDENCE
    }
}

fn same_point(at: &Coordinates, side: u32, milli: u32, precision: Precision) -> bool {
    at.side == side && at.tessellation_milli == milli && at.precision == precision
}

/// The margins at (side, tessellation, precision) on each adapter, both models together.
pub fn margins_per_adapter(sweep: &Sweep, side: u32, milli: u32, precision: Precision) -> Vec<(String, Margins)> {
    sweep
        .adapters
        .iter()
        .map(|adapter| {
            let ms: Vec<_> = sweep
                .matrices
                .iter()
                .filter(|m| same_point(&m.at, side, milli, precision) && &m.at.adapter == adapter)
                .collect();
            (adapter.clone(), Margins::of(&ms, sweep.widest_tolerance))
        })
        .collect()
}

/// The margins every adapter keeps at (side, tessellation, precision).
pub fn margins(sweep: &Sweep, side: u32, milli: u32, precision: Precision) -> Margins {
    let per: Vec<Margins> = margins_per_adapter(sweep, side, milli, precision).into_iter().map(|(_, m)| m).collect();
    Margins::min_of(&per)
}

/// The smallest [`CurvePoint::evidence`] at (side, tessellation, precision) and its row.
fn weakest_evidence(sweep: &Sweep, side: u32, milli: u32, precision: Precision) -> (u64, String) {
    let mut weakest = (u64::MAX, String::new());
    for m in sweep.matrices.iter().filter(|m| same_point(&m.at, side, milli, precision)) {
        for row in &m.rows {
            let mut counts: Vec<u64> = row
                .errors
                .iter()
                .zip(&row.evidence)
                .filter(|(e, _)| margin(**e, sweep.widest_tolerance) >= MIN_MARGIN)
                .map(|(_, n)| *n)
                .collect();
            counts.sort_unstable_by(|a, b| b.cmp(a));
            let n = counts.get(MIN_SCENES - 1).copied().unwrap_or(0);
            if n < weakest.0 {
                weakest = (n, format!("{} ({})", row.mistake, m.at.model));
            }
        }
    }
    if weakest.0 == u64::MAX {
        weakest.0 = 0;
    }
    weakest
}

/// The curve: one point per size × tessellation × arithmetic swept, with its Pareto flag.
pub fn curve(sweep: &Sweep) -> Vec<CurvePoint> {
    let mut out = Vec::new();
    for &side in &sweep.config.sizes {
        for &factor in &sweep.config.tessellations {
            let milli = (factor * 1000.0).round() as u32;
            for &precision in &sweep.config.precisions {
                let here: Vec<_> = sweep.points.iter().filter(|p| same_point(&p.at, side, milli, precision)).collect();
                if here.is_empty() {
                    continue;
                }
                let seconds = here.iter().map(|p| p.cost.total()).sum::<f64>() / here.len() as f64;
                let noise_ratio = here
                    .iter()
                    .map(|p| p.noise.max_error.map_or(f32::INFINITY, |e| e / p.tolerance))
                    .fold(0.0, f32::max);
                let score = margins(sweep, side, milli, precision).score();
                let (evidence, evidence_row) = weakest_evidence(sweep, side, milli, precision);
                out.push(CurvePoint {
                    side,
                    tessellation: factor,
                    precision,
                    seconds,
                    noise_ratio,
                    score,
                    pareto: false,
                    evidence,
                    evidence_row,
                });
            }
        }
    }
    let mut flags = vec![false; out.len()];
    for precision in Precision::ALL {
        let idx: Vec<usize> = (0..out.len()).filter(|&i| out[i].precision == precision).collect();
        let xy: Vec<(f64, f64)> = idx.iter().map(|&i| (out[i].seconds, f64::from(out[i].score.weakest))).collect();
        for (k, front) in pareto(&xy, true).into_iter().enumerate() {
            flags[idx[k]] = front;
        }
    }
    for (p, f) in out.iter_mut().zip(flags) {
        p.pareto = f;
    }
    out
}

/// Two measured values this close (relatively) are taken as equal by [`pareto`]: margins and noise
/// floors move by a fraction of a percent from run to run, and a front of such ties says nothing.
pub const SAME: f64 = 0.01;

/// Which of `points` (time, value) are on the Pareto front: no other point is at most as slow with a
/// value at least as good (within [`SAME`]) and better in one of the two. `larger_is_better`: the value
/// is maximised (a margin), else minimised (an error).
pub fn pareto(points: &[(f64, f64)], larger_is_better: bool) -> Vec<bool> {
    let at_least_as_good = |q: f64, p: f64| {
        if larger_is_better {
            q >= p * (1.0 - SAME)
        } else {
            q <= p * (1.0 + SAME)
        }
    };
    let clearly_better = |q: f64, p: f64| {
        if larger_is_better {
            q > p * (1.0 + SAME)
        } else {
            q < p * (1.0 - SAME)
        }
    };
    points
        .iter()
        .map(|&(t, v)| {
            !points.iter().any(|&(qt, qv)| qt <= t && at_least_as_good(qv, v) && (qt < t || clearly_better(qv, v)))
        })
        .collect()
}

/// The defaults the curve chooses: the cheapest (side, tessellation) at which, against the f64 reference
/// the grader uses, every known mistake is caught with margin ≥ 10× on at least two scenes on every
/// adapter. `None` if no swept point does.
pub fn chosen_defaults(curve: &[CurvePoint]) -> Option<&CurvePoint> {
    curve
        .iter()
        .filter(|p| p.precision == Precision::F64 && p.catches_all())
        .min_by(|a, b| a.seconds.total_cmp(&b.seconds))
}

/// [`chosen_defaults`] with every mistake also caught on at least [`MIN_EVIDENCE`] pixels
/// ([`CurvePoint::catches_all_visibly`]).
pub fn chosen_visible_defaults(curve: &[CurvePoint]) -> Option<&CurvePoint> {
    curve
        .iter()
        .filter(|p| p.precision == Precision::F64 && p.catches_all_visibly())
        .min_by(|a, b| a.seconds.total_cmp(&b.seconds))
}

/// The catalog as written: its image side at tessellation 1, against the f64 reference.
pub fn catalog_point(sweep: &Sweep) -> (u32, u32) {
    (sweep.catalog_side, (CATALOG_TESSELLATION * 1000.0).round() as u32)
}

/// The scenes on which a mistake (row) is caught, with their margins, best first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Exposure {
    /// `mistake (model)`.
    pub row: String,
    pub mistake: String,
    /// `(scene, margin every adapter keeps)` for the scenes at or over [`MIN_MARGIN`], best first.
    pub scenes: Vec<(String, f32)>,
    /// The scenes `grade::mistakes::KNOWN` lists for it, with their margins.
    pub listed: Vec<(String, f32)>,
}

/// The exposures of every row of `margins`.
pub fn exposures(margins: &Margins) -> Vec<Exposure> {
    margins
        .rows
        .iter()
        .map(|(row, values)| {
            let mistake = row.split(' ').next().unwrap_or_default().to_string();
            let mut scenes: Vec<(String, f32)> = margins
                .scenes
                .iter()
                .zip(values)
                .filter(|(_, &m)| m >= MIN_MARGIN)
                .map(|(s, &m)| (s.clone(), m))
                .collect();
            scenes.sort_by(|a, b| b.1.total_cmp(&a.1));
            let listed = grade::mistakes::KNOWN
                .iter()
                .find(|m| m.id == mistake)
                .map(|m| m.exposed_by)
                .unwrap_or_default()
                .iter()
                .map(|s| {
                    let at = margins.scenes.iter().position(|n| n == s);
                    (s.to_string(), at.map_or(f32::NAN, |i| values[i]))
                })
                .collect();
            Exposure { row: row.clone(), mistake, scenes, listed }
        })
        .collect()
}

/// The smallest set of scenes on which every row is caught (margin ≥ [`MIN_MARGIN`] on at least one of
/// them; [`crate::Measurement::new`] passes one row per mistake, the minimum over its models), found exactly: every subset of 1, 2, … scenes is tried in turn, and among the smallest that
/// cover, the one whose weakest row has the largest best margin wins (ties: the first in catalog
/// order). `None` if some row is caught on no scene at all, or there are no rows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quick {
    pub scenes: Vec<String>,
    /// Over rows, the smallest of the row's best margin within the subset.
    pub weakest: f32,
    pub weakest_row: String,
    /// Subsets tried.
    pub tried: u64,
}

/// See [`Quick`].
pub fn quick_subset(margins: &Margins) -> Option<Quick> {
    let n = margins.scenes.len();
    let rows = &margins.rows;
    if rows.is_empty() || rows.iter().any(|(_, v)| v.iter().all(|&m| m < MIN_MARGIN)) {
        return None;
    }
    // Which rows each scene catches, as bit sets over rows (any number of rows).
    let words = rows.len().div_ceil(64);
    let catches: Vec<Vec<u64>> = (0..n)
        .map(|s| {
            let mut bits = vec![0u64; words];
            for (r, (_, v)) in rows.iter().enumerate() {
                if v[s] >= MIN_MARGIN {
                    bits[r / 64] |= 1 << (r % 64);
                }
            }
            bits
        })
        .collect();
    let full: Vec<u64> = (0..words)
        .map(|w| {
            let count = (rows.len() - w * 64).min(64);
            if count == 64 {
                u64::MAX
            } else {
                (1u64 << count) - 1
            }
        })
        .collect();
    let weakest_of = |subset: &[usize]| -> (f32, String) {
        rows.iter()
            .map(|(label, v)| (subset.iter().map(|&s| v[s]).fold(0.0, f32::max), label.clone()))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap_or((f32::INFINITY, String::new()))
    };
    let mut tried = 0u64;
    for k in 1..=n {
        let mut best: Option<(Vec<usize>, f32, String)> = None;
        let mut subset: Vec<usize> = (0..k).collect();
        loop {
            tried += 1;
            let mut union = vec![0u64; words];
            for &s in &subset {
                for (u, c) in union.iter_mut().zip(&catches[s]) {
                    *u |= c;
                }
            }
            if union == full {
                let (weakest, row) = weakest_of(&subset);
                if best.as_ref().is_none_or(|b| weakest > b.1) {
                    best = Some((subset.clone(), weakest, row));
                }
            }
            // The next k-combination of 0..n in lexicographic order.
            let Some(i) = (0..k).rev().find(|&i| subset[i] < n - k + i) else { break };
            subset[i] += 1;
            for j in i + 1..k {
                subset[j] = subset[j - 1] + 1;
            }
        }
        if let Some((subset, weakest, weakest_row)) = best {
            let scenes = subset.iter().map(|&s| margins.scenes[s].clone()).collect();
            return Some(Quick { scenes, weakest, weakest_row, tried });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quick_subset_is_the_smallest_cover_with_the_largest_slack() {
        let m = Margins {
            scenes: ["a", "b", "c", "d"].map(String::from).to_vec(),
            rows: vec![
                ("x (phong)".into(), vec![20.0, 0.0, 0.0, 11.0]),
                ("y (phong)".into(), vec![0.0, 30.0, 12.0, 0.0]),
                ("z (phong)".into(), vec![0.0, 15.0, 40.0, 0.0]),
            ],
        };
        // No one scene covers; {a, b}, {a, c}, {b, d} and {c, d} do, with weakest best margins 15, 12, 11
        // and 11: {a, b} wins.
        let q = quick_subset(&m).unwrap();
        assert_eq!(q.scenes, vec!["a", "b"]);
        assert_eq!((q.weakest, q.weakest_row.as_str()), (15.0, "z (phong)"));
        assert_eq!(q.tried, 4 + 6);
        let uncatchable = Margins { rows: vec![("w (gouraud)".into(), vec![9.0, 9.0, 9.0, 9.0])], ..m.clone() };
        assert_eq!(quick_subset(&uncatchable), None);
        let e = exposures(&m);
        // Time against a margin: the slow point with a margin as large (within 1%) is dominated.
        let front = pareto(&[(1.0, 44.0), (2.0, 44.2), (3.0, 60.0), (4.0, 50.0)], true);
        assert_eq!(front, vec![true, false, true, false]);
        assert_eq!(pareto(&[(1.0, 0.5), (2.0, 0.2)], false), vec![true, true]);
        assert_eq!(e[2].scenes, vec![("c".to_string(), 40.0), ("b".to_string(), 15.0)]);
    }
}
