//! Time against error: the sweep of image size × tessellation × shading model × reference arithmetic ×
//! adapter, each point measured for the time to grade one submission and for the error a conformance
//! suite cares about — the noise floor of a correct shader and the mutation score of the known
//! mistakes; the defaults the curve chooses; the smallest scene subset that still catches every
//! mistake (`grade --quick`); and the report: `docs/benchmarks.md`, its plot, the mutation matrix as
//! JSON and the quick list.
//!
//! The crate sits at the top of the data flow: it drives `scene`, `reference`, `gpu`, `compare` and
//! `grade`, and nothing depends on it but the binary (`shadecheck measure`).

pub mod analysis;
pub mod canvas;
mod error;
pub mod machine;
mod markdown;
mod markdown_assignments;
mod markdown_skips;
mod markdown_speed;
pub mod matrix;
pub mod pairs;
pub mod plot;
pub mod reflections;
pub mod skips;
pub mod speed;
pub mod sweep;
pub mod timing;
pub mod variant;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

pub use analysis::{chosen_defaults, chosen_visible_defaults, curve, quick_subset, CurvePoint, Quick, MIN_EVIDENCE};
pub use error::MeasureError;
pub use machine::Machine;
pub use markdown::markdown;
pub use matrix::{Matrix, MIN_MARGIN, MIN_SCENES};
pub use pairs::PairStudy;
pub use reference::Precision;
pub use reflections::ClampStudy;
pub use skips::{SkipMeasure, SkipSide};
pub use sweep::{run, Config, Sweep};
pub use timing::{time_grade, GradeTiming, Submission};

/// The file names [`write()`] writes into its folder.
pub const MARKDOWN: &str = "benchmarks.md";
pub const PLOT: &str = "time-vs-error.png";
pub const MATRIX_JSON: &str = "mutation-matrix.json";
pub const QUICK_LIST: &str = "quick-scenes.txt";

/// A measurement and what follows from it: plain data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    /// The command that made it, as the docs quote it.
    pub command: String,
    pub sweep: Sweep,
    pub curve: Vec<CurvePoint>,
    /// The quick subset, from the catalog as written (f64 reference, every adapter).
    pub quick: Option<Quick>,
    pub timings: Vec<GradeTiming>,
    /// What each skip of the scene-needs analysis saves, on the CPU and on each adapter.
    #[serde(default)]
    pub skips: Vec<SkipMeasure>,
    /// Timed runs behind each skip figure.
    #[serde(default)]
    pub skip_repeats: usize,
    /// The mutation matrix in every reflection model, plain and as an 8-bit canvas shows it.
    #[serde(default)]
    pub clamping: Option<ClampStudy>,
    /// The hints of every compatible pair of known mistakes.
    #[serde(default)]
    pub pairs: Option<PairStudy>,
    /// What grading costs, whole process, by cache state and processors ([`speed`]).
    #[serde(default)]
    pub speed: Option<speed::SpeedStudy>,
}

impl Measurement {
    /// The curve, the chosen defaults and the quick subset of `sweep`; `timings` and `skips` are added
    /// later ([`Measurement::timings`] needs the quick list in the binary; [`skips::measure`] times anew).
    pub fn new(command: String, sweep: Sweep) -> Measurement {
        let curve = analysis::curve(&sweep);
        let (side, milli) = analysis::catalog_point(&sweep);
        let quick = quick_subset(&analysis::margins(&sweep, side, milli, Precision::F64).by_mistake());
        Measurement {
            command,
            sweep,
            curve,
            quick,
            timings: Vec::new(),
            skips: Vec::new(),
            skip_repeats: 0,
            clamping: None,
            pairs: None,
            speed: None,
        }
    }

    /// Adds the reflection models' matrices, and chooses the quick subset anew so that it catches the
    /// known mistakes of every reflection model, not only the contract's (each row the smallest margin
    /// over the shading models and adapters, per reflection model).
    pub fn with_reflections(mut self, study: ClampStudy) -> Measurement {
        let mut rows: Vec<(String, Vec<f32>)> = Vec::new();
        for f in study.folded() {
            let label = format!("{} [{}]", f.mistake, f.reflection);
            match rows.iter_mut().find(|(l, _)| *l == label) {
                Some((_, merged)) => merged.iter_mut().zip(&f.margins).for_each(|(a, b)| *a = a.min(*b)),
                None => rows.push((label, f.margins.clone())),
            }
        }
        if let Some(quick) = quick_subset(&matrix::Margins { scenes: study.scenes.clone(), rows }) {
            self.quick = Some(quick);
        }
        self.clamping = Some(study);
        self
    }

    /// The defaults the curve chooses ([`chosen_defaults`]).
    pub fn chosen(&self) -> Option<&CurvePoint> {
        chosen_defaults(&self.curve)
    }

    /// The mutation matrices of the catalog as written, every adapter and arithmetic.
    pub fn catalog_matrices(&self) -> Vec<&Matrix> {
        let (side, milli) = analysis::catalog_point(&self.sweep);
        self.sweep.matrices.iter().filter(|m| m.at.side == side && m.at.tessellation_milli == milli).collect()
    }

    /// The quick list's file: one scene per line, after a comment naming the command.
    pub fn quick_list(&self) -> Option<String> {
        self.quick.as_ref().map(|q| {
            format!(
                "# The scenes `shadecheck grade --quick` grades on: the smallest set on which every known mistake is\n\
                 # caught with margin >= {MIN_MARGIN}x (docs/benchmarks.md). Written by `{}`; do not edit.\n{}\n",
                self.command,
                q.scenes.join("\n")
            )
        })
    }
}

/// Writes [`MARKDOWN`], [`PLOT`], [`MATRIX_JSON`] and (when there is a subset) [`QUICK_LIST`] into
/// `dir`, each atomically; `font`: a TrueType font for the plot's text (none: a plot without text).
/// Returns the paths written.
pub fn write(report: &Measurement, dir: &Path, font: Option<Vec<u8>>) -> Result<Vec<PathBuf>, MeasureError> {
    let text = match font {
        Some(ttf) => plot::register_font(ttf).is_ok(),
        None => false,
    };
    let mut written = Vec::new();
    let png = plot::png(&report.curve, report.chosen(), chosen_visible_defaults(&report.curve), text)?;
    let mut put = |name: &str, bytes: &[u8]| -> Result<(), MeasureError> {
        let path = dir.join(name);
        files::write_atomic(&path, bytes)?;
        written.push(path);
        Ok(())
    };
    put(PLOT, &png)?;
    let matrices = serde_json::to_string_pretty(&report.catalog_matrices())?;
    put(MATRIX_JSON, matrices.as_bytes())?;
    if let Some(list) = report.quick_list() {
        put(QUICK_LIST, list.as_bytes())?;
    }
    put(MARKDOWN, markdown(report, PLOT).as_bytes())?;
    Ok(written)
}
