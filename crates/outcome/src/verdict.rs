//! Verdicts as plain data: what was compared, the numbers, and the outcome.

use std::path::PathBuf;

use compare::{Artifacts, Comparison, PerceptualScore};
use serde::{Deserialize, Serialize};

/// The outcome of one case (scene × model × adapter).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "verdict", rename_all = "lowercase")]
pub enum Verdict {
    /// Within tolerance of the reference and the golden.
    Pass,
    /// Rendered, but over tolerance; `reason` says against what and by how much.
    Fail { reason: String },
    /// Could not be rendered or compared at all (shader error, device error); `message` says what to do.
    Error { message: String },
}

impl Verdict {
    pub fn passed(&self) -> bool {
        matches!(self, Verdict::Pass)
    }

    /// `PASS`, `FAIL`, `ERROR`: for tables.
    pub fn label(&self) -> &'static str {
        match self {
            Verdict::Pass => "PASS",
            Verdict::Fail { .. } => "FAIL",
            Verdict::Error { .. } => "ERROR",
        }
    }
}

/// One case's result: what ran where, both comparisons, the verdict, and the files a failure left.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// The scene's file stem, e.g. `directional`.
    pub scene: String,
    /// `gouraud` or `phong`: the shading method.
    pub model: String,
    /// `lambert`, `phong` or `blinn-phong`: the reflection model (`phong` in results written before
    /// it was a dimension).
    #[serde(default = "phong_reflection")]
    pub reflection: String,
    /// The adapter, as `backend/name/driver version`.
    pub adapter: String,
    /// The colour target format the GPU rendered into.
    pub format: String,
    /// The shader file that was rendered.
    pub shader: String,
    /// GPU render vs the live CPU reference, under the reference's mask.
    pub reference: Option<Comparison>,
    /// The contract's Phong reading the render matched, when it was not the project's own
    /// (`unnormalized` or `object-space`; see `reference::PhongNormal`). `None` for the default reading.
    pub reading: Option<String>,
    /// GPU render vs the committed golden, under the golden's mask (absent if no golden was given).
    pub golden: Option<Comparison>,
    pub verdict: Verdict,
    /// NVIDIA FLIP of the GPU render against the reference (mean, 99th percentile), computed for
    /// failures and on request (`grade::FlipPolicy`): at ~0.25 s per 256² image it would dominate
    /// a conformance run of cases that pass.
    pub perceptual: Option<PerceptualScore>,
    /// Expected/actual/diff images written on failure.
    pub artifacts: Option<Artifacts>,
    /// For a failing case: why f32 arithmetic on a GPU legitimately loses more than the tolerance on
    /// this scene (`reference::conditioning`'s causes), when it does — the failure may then be the
    /// scene's, not the shader's. `None` for a case that passed or is well conditioned.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ill_conditioned: Option<String>,
    /// FLIP's heat map, written beside the other artifacts when FLIP was computed for a failure.
    pub flip_map: Option<PathBuf>,
}

/// The reflection model of a result that does not say: the contract's.
fn phong_reflection() -> String {
    "phong".to_string()
}

/// Every case of a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConformanceReport {
    pub results: Vec<CaseResult>,
}

/// A shader's short name in the table: its file name, with the profile folder for the GLSL answers
/// (`phong.wgsl`, `book/phong.vert`).
fn shader_label(path: &str) -> String {
    let p = std::path::Path::new(path);
    let file = p.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
    match p.parent().and_then(|d| d.file_name()).map(|d| d.to_string_lossy().into_owned()) {
        Some(dir) if dir == "book" || dir == "lights" => format!("{dir}/{file}"),
        _ => file,
    }
}

impl ConformanceReport {
    /// True when every case passed (and there was at least one).
    pub fn passed(&self) -> bool {
        !self.results.is_empty() && self.results.iter().all(|r| r.verdict.passed())
    }

    /// The results as a fixed-width table: scene, model, adapter, max error, RMSE, exempt pixels, exempt
    /// pixels with a wrong colour ("ex.diff", each a failure), tolerance, verdict. Errors and failures are
    /// explained below the table.
    pub fn table(&self) -> String {
        // Columns as wide as their widest entry: every row names its adapter in full (backend, name,
        // driver and version), never truncated.
        let width = |f: &dyn Fn(&CaseResult) -> usize, header: &str| {
            self.results.iter().map(f).chain([header.len()]).max().unwrap_or(0)
        };
        let (ws, wa) = (width(&|r| r.scene.len(), "scene"), width(&|r| r.adapter.chars().count(), "adapter"));
        let wh = width(&|r| shader_label(&r.shader).chars().count(), "shader");
        let mut out = format!(
            "{:<ws$} {:<8} {:<wh$} {:<wa$} {:>10} {:>10} {:>7} {:>7} {:>9}  {}\n",
            "scene", "model", "shader", "adapter", "max err", "rmse", "exempt", "ex.diff", "tolerance", "verdict"
        );
        for r in &self.results {
            let (max, rmse, exempt, differing, tol) = match &r.reference {
                Some(c) => (
                    if c.non_finite > 0 {
                        format!("{} NaN/Inf", c.non_finite)
                    } else {
                        format!("{:.2e}", c.max_error())
                    },
                    format!("{:.2e}", c.max_rmse()),
                    c.exempt.total.to_string(),
                    c.exempt_differing.to_string(),
                    format!("{:.1e}", c.tolerance.max_abs),
                ),
                None => ("-".into(), "-".into(), "-".into(), "-".into(), "-".into()),
            };
            out += &format!(
                "{:<ws$} {:<8} {:<wh$} {:<wa$} {:>10} {:>10} {:>7} {:>7} {:>9}  {}\n",
                r.scene,
                r.model,
                shader_label(&r.shader),
                r.adapter,
                max,
                rmse,
                exempt,
                differing,
                tol,
                r.verdict.label()
            );
        }
        // Each failure explained below the table; an error shared by many cases (a shader that does
        // not compile fails every case the same way) is printed once, with the cases it cost.
        let mut errors: Vec<(&str, Vec<String>)> = Vec::new();
        for r in self.results.iter().filter(|r| !r.verdict.passed()) {
            let why = match &r.verdict {
                Verdict::Fail { reason } => reason.clone(),
                Verdict::Error { message } => {
                    let case = format!("{} {} on {}", r.scene, r.model, r.adapter);
                    match errors.iter_mut().find(|(m, _)| *m == message.as_str()) {
                        Some((_, cases)) => cases.push(case),
                        None => errors.push((message.as_str(), vec![case])),
                    }
                    continue;
                }
                Verdict::Pass => unreachable!(),
            };
            out += &format!("\n{} {} on {}: {}\n", r.scene, r.model, r.adapter, why);
            if let Some(p) = &r.perceptual {
                out += &format!("  FLIP: mean {:.4}, 99th percentile {:.4}\n", p.mean, p.p99);
            }
            if let Some(a) = &r.artifacts {
                out += &format!(
                    "  expected: {}\n  actual:   {}\n  diff:     {}\n",
                    a.expected.display(),
                    a.actual.display(),
                    a.diff.display()
                );
            }
            if let Some(flip) = &r.flip_map {
                out += &format!("  FLIP map: {}\n", flip.display());
            }
        }
        for (message, cases) in &errors {
            let which =
                if cases.len() == 1 { cases[0].clone() } else { format!("{} cases ({} …)", cases.len(), cases[0]) };
            out += &format!("\n{which}: {message}\n");
        }
        let passed = self.results.iter().filter(|r| r.verdict.passed()).count();
        out += &format!("\n{passed} of {} cases passed\n", self.results.len());
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use framebuffer::{Image, Mask};

    fn result(verdict: Verdict) -> CaseResult {
        let expected = Image::new(2, 2, [0.25, 0.5, 0.75, 1.0]);
        let mut actual = expected.clone();
        actual.set(1, 0, [0.25, 0.5, 0.8, 1.0]);
        let tolerance = compare::Tolerance::new("test", 1e-4, "a test");
        let comparison = compare::compare(&expected, &actual, &Mask::none(2, 2), &tolerance).unwrap();
        CaseResult {
            scene: "directional-one".into(),
            model: "phong".into(),
            reflection: "phong".into(),
            adapter: "vulkan/llvmpipe".into(),
            format: "rgba32float".into(),
            shader: "shaders/phong.wgsl".into(),
            reference: Some(comparison),
            reading: None,
            golden: None,
            verdict,
            perceptual: None,
            artifacts: None,
            flip_map: None,
            ill_conditioned: None,
        }
    }

    #[test]
    fn a_report_survives_json_unchanged() {
        let report = ConformanceReport {
            results: vec![result(Verdict::Pass), result(Verdict::Fail { reason: "over tolerance".into() })],
        };
        let text = serde_json::to_string(&report).unwrap();
        assert_eq!(serde_json::from_str::<ConformanceReport>(&text).unwrap(), report);
        assert!(!report.passed());
        assert!(!ConformanceReport::default().passed(), "an empty run proves nothing and does not pass");
    }

    #[test]
    fn an_error_shared_by_many_cases_is_printed_once() {
        let error = || {
            let mut r = result(Verdict::Error { message: "student.wgsl:1:1: expected global item".into() });
            r.reference = None;
            r
        };
        let report = ConformanceReport { results: vec![error(), error(), error()] };
        let table = report.table();
        assert_eq!(table.matches("expected global item").count(), 1, "{table}");
        assert!(table.contains("3 cases (directional-one phong on vulkan/llvmpipe …)"), "{table}");
    }

    #[test]
    fn the_table_counts_exempt_pixels_with_a_wrong_colour() {
        // Pixel (1, 0) exempt: the blue that is off there is not in the max error, but it is counted apart
        // and fails.
        let expected = Image::new(2, 2, [0.25, 0.5, 0.75, 1.0]);
        let mut actual = expected.clone();
        actual.set(1, 0, [0.25, 0.5, 0.8, 1.0]);
        let mut mask = Mask::none(2, 2);
        mask.exempt(1, 0, framebuffer::Exemption::Coverage);
        let tolerance = compare::Tolerance::new("test", 1e-4, "a test");
        let comparison = compare::compare(&expected, &actual, &mask, &tolerance).unwrap();
        assert_eq!((comparison.over_tolerance, comparison.exempt_differing), (0, 1));
        let mut r = result(Verdict::Fail { reason: format!("against the CPU reference: {comparison}") });
        r.reference = Some(comparison);
        let table = ConformanceReport { results: vec![r] }.table();
        assert!(table.contains("ex.diff"), "{table}");
        let row = table.lines().find(|l| l.starts_with("directional-one")).unwrap();
        let cells: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(cells[cells.len() - 5..], ["0.00e0", "1", "1", "1.0e-4", "FAIL"], "{table}");
        assert!(table.contains("and 1 exempt pixels both images cover with a wrong colour"), "{table}");
    }

    #[test]
    fn the_table_names_the_adapter_and_explains_failures() {
        let report = ConformanceReport { results: vec![result(Verdict::Fail { reason: "blue off by 0.05".into() })] };
        let table = report.table();
        assert!(table.contains("vulkan/llvmpipe") && table.contains("FAIL") && table.contains("5.00e-2"), "{table}");
        assert!(table.contains("blue off by 0.05") && table.contains("0 of 1 cases passed"), "{table}");
    }
}
