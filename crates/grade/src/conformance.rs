//! The conformance run: every case rendered on one GPU with a pair of shaders, compared with the CPU
//! reference and the golden, and judged.

use std::path::{Path, PathBuf};

use golden::Case;
use gpu::Gpu;
use scene::{ReflectionModel, ShadingModel};

use crate::{CaseResult, Verdict};

/// Why the expected images of a run could not be prepared.
#[derive(Debug, thiserror::Error)]
pub enum GradeError {
    #[error("{case}: the CPU reference could not render it: {source}")]
    Reference { case: String, source: reference::RenderError },
    #[error("{0}; regenerate the goldens with: {bless}", bless = golden::BLESS_COMMAND)]
    Golden(#[from] framebuffer::PngError),
}

/// What a case must look like: the judge's expected images (the live reference, the other readings on
/// first need, the golden where committed) and why the golden cannot be used, if it cannot.
#[derive(Clone)]
pub struct Expected {
    pub case: Case,
    pub expected: judge::Expected,
    /// Why the golden cannot be trusted (unreadable, wrong size, edited, or missing under CI): the
    /// case is then an error that names the file and says to re-bless, never blamed on the render.
    pub golden_problem: Option<String>,
}

impl Expected {
    /// Renders the reference for every case in reflection model `reflection` and loads its golden from
    /// `golden_dir` (if given and present; the goldens are the contract's Phong reflection, so another
    /// model is held to the live reference only). Renders once, so a run over several adapters shares
    /// them.
    pub fn prepare(
        cases: Vec<Case>,
        golden_dir: Option<&Path>,
        reflection: ReflectionModel,
    ) -> Result<Vec<Expected>, GradeError> {
        let golden_dir = golden_dir.filter(|_| reflection == ReflectionModel::Phong);
        cases
            .into_iter()
            .map(|case| {
                let options = reference::Options { reflection, ..reference::Options::new(case.model) };
                let expected = judge::Expected::render(&case.frame, options)
                    .map_err(|source| GradeError::Reference { case: case.stem(), source })?;
                // Under CI every catalog scene must have its golden; elsewhere a missing one is only
                // not compared.
                let ci = std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "0" && v != "false");
                let (golden, golden_problem) = match golden_dir {
                    None => (None, None),
                    Some(dir) if ci => match golden::require_expected(dir, &case) {
                        Ok(g) => (Some(g), None),
                        Err(p) => (None, Some(p.to_string())),
                    },
                    Some(dir) => match golden::load_expected(dir, &case) {
                        Ok(g) => (g, None),
                        Err(p) => (None, Some(p.to_string())),
                    },
                };
                Ok(Expected { case, expected: expected.with_golden(golden), golden_problem })
            })
            .collect()
    }

    /// The reflection model the case is judged in.
    pub fn reflection(&self) -> ReflectionModel {
        self.expected.options.reflection
    }

    /// The case's file stem, with the reflection model where it is not the contract's
    /// (`cube.phong`, `cube.phong.lambert`): failure images of two models never share a name.
    pub fn stem(&self) -> String {
        match self.reflection() {
            ReflectionModel::Phong => self.case.stem(),
            other => format!("{}.{other}", self.case.stem()),
        }
    }
}

/// The WGSL rendered for each shading model.
#[derive(Clone, Debug)]
pub struct ShaderPair {
    /// (path, source) of the Gouraud shader.
    pub gouraud: (String, String),
    /// (path, source) of the Phong shader.
    pub phong: (String, String),
    /// Render each frame specialised for what it needs ([`scene::Frame::specialisation`]: pipeline
    /// constants, no depth buffer for a convex mesh). Only for shaders known to follow the contract, the
    /// project's own: the skips assume that a shader reads only `count` lights, so a mistaken one that
    /// reads the decoy slots would have its mistake hidden on a scene without lights (no normals).
    pub specialise: bool,
}

impl ShaderPair {
    /// The project's own shaders, `shaders/gouraud.wgsl` and `shaders/phong.wgsl`.
    pub fn project() -> Self {
        ShaderPair::project_in(ReflectionModel::Phong)
    }

    /// The project's own shaders in reflection model `reflection` ([`shaders::model_answer_in`]).
    pub fn project_in(reflection: ReflectionModel) -> Self {
        let own = |m| {
            let (path, source) = shaders::model_answer_in(m, reflection);
            (path.to_string(), source.to_string())
        };
        ShaderPair { gouraud: own(ShadingModel::Gouraud), phong: own(ShadingModel::Phong), specialise: true }
    }

    /// The (path, source) for `model`.
    pub fn for_model(&self, model: ShadingModel) -> (&str, &str) {
        let (path, source) = match model {
            ShadingModel::Gouraud => &self.gouraud,
            ShadingModel::Phong => &self.phong,
        };
        (path, source)
    }
}

/// When to compute the perceptual (FLIP) score of a case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlipPolicy {
    /// Only for cases that fail: the score and heat map help a reader judge how visible the error is.
    OnFailure,
    /// For every case (reports, the time-vs-error study).
    Always,
    /// Never (tests that only need the verdict: FLIP would be most of their time).
    Never,
}

/// A file-name-safe form of an adapter description.
fn slug(text: &str) -> String {
    let s: String =
        text.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect();
    s.split('-').filter(|p| !p.is_empty()).collect::<Vec<_>>().join("-")
}

/// Renders every expected case on `gpu` with `shaders` (specialised to each scene's needs, where the
/// shader declares the overrides), compares with the reference and the golden, and judges each case.
/// Failures leave expected/actual/diff PNGs under `artifacts_dir/<adapter>/` (`None`: no images, for
/// runs that need only the verdicts).
pub fn conform(
    expected: &[Expected],
    gpu: &Gpu,
    shaders: &ShaderPair,
    artifacts_dir: Option<&Path>,
    perceptual: FlipPolicy,
) -> Vec<CaseResult> {
    let adapter = gpu.adapter().to_string();
    let dir: Option<PathBuf> = artifacts_dir.map(|d| d.join(slug(&adapter)));
    expected.iter().map(|e| judge(e, gpu, shaders, &adapter, dir.as_deref(), perceptual)).collect()
}

/// The rows of `expected` on an adapter whose device could not be opened: one error each, so an
/// adapter never drops out of a run silently.
pub fn unopened(expected: &[Expected], adapter: &str, why: &str) -> Vec<CaseResult> {
    expected
        .iter()
        .map(|e| CaseResult {
            scene: e.case.scene.clone(),
            model: e.case.model.name().to_string(),
            reflection: e.reflection().name().to_string(),
            adapter: adapter.to_string(),
            format: String::new(),
            shader: String::new(),
            reference: None,
            reading: None,
            golden: None,
            verdict: Verdict::Error { message: format!("the adapter could not be opened: {why}") },
            perceptual: None,
            artifacts: None,
            flip_map: None,
            ill_conditioned: None,
        })
        .collect()
}

fn judge(
    e: &Expected,
    gpu: &Gpu,
    shaders: &ShaderPair,
    adapter: &str,
    dir: Option<&Path>,
    perceptual: FlipPolicy,
) -> CaseResult {
    let (path, source) = shaders.for_model(e.case.model);
    let mut result = CaseResult {
        scene: e.case.scene.clone(),
        model: e.case.model.name().to_string(),
        reflection: e.reflection().name().to_string(),
        adapter: adapter.to_string(),
        format: gpu.format().name().to_string(),
        shader: path.to_string(),
        reference: None,
        reading: None,
        golden: None,
        verdict: Verdict::Pass,
        perceptual: None,
        artifacts: None,
        flip_map: None,
        ill_conditioned: None,
    };
    if let Some(problem) = &e.golden_problem {
        result.verdict = Verdict::Error { message: problem.clone() };
        return result;
    }
    let specialisation = shaders.specialise.then(|| e.case.frame.specialisation());
    let render = match gpu.render(&e.case.frame, source, path, specialisation) {
        Ok(r) => r,
        Err(err) => {
            result.verdict = Verdict::Error { message: err.to_string() };
            return result;
        }
    };
    let judged = match judge::judge(&e.case.frame, &e.expected, &render.image, render.format) {
        Ok(j) => j,
        Err(err) => {
            result.verdict = Verdict::Error { message: err.to_string() };
            return result;
        }
    };
    result.reading = judged.reading.map(|r| r.name().to_string());
    let (reference, golden) = (&judged.comparison, &judged.golden);
    let mut reasons = Vec::new();
    if !reference.passed() {
        reasons.push(format!("against the CPU reference: {reference}"));
    }
    if let Some(g) = golden.as_ref().filter(|g| !g.passed()) {
        reasons.push(format!("against the golden: {g}"));
    }
    if let Some(c) = judged.ill_conditioned() {
        let causes: Vec<String> = c.causes.iter().map(|c| c.to_string()).collect();
        let note = format!(
            "ill-conditioned: f32 on a GPU is estimated to lose {:.1e} here (tolerance {:.1e}): {}",
            c.estimated_colour_error,
            judged.tolerance.max_abs,
            causes.join("; ")
        );
        reasons.push(note.clone());
        result.ill_conditioned = Some(note);
    }
    let expected = &e.expected.reference;
    if !judged.passed() {
        result.verdict = Verdict::Fail { reason: reasons.join("\n") };
        let stem = e.stem();
        let written = dir.map(|dir| {
            compare::write_failure_artifacts(dir, &stem, &expected.image, &render.image, &expected.mask, reference)
        });
        match written {
            Some(Ok(a)) => result.artifacts = Some(a),
            Some(Err(err)) => {
                result.verdict = Verdict::Fail {
                    reason: format!("{}\n(could not write the failure images: {err})", reasons.join("\n")),
                }
            }
            None => {}
        }
    }
    if perceptual == FlipPolicy::Always || (perceptual == FlipPolicy::OnFailure && !result.verdict.passed()) {
        if let Ok(flip) = compare::perceptual(&expected.image, &render.image, &expected.mask) {
            result.perceptual = Some(flip.score);
            if let Some(dir) = dir.filter(|_| !result.verdict.passed()) {
                let path = dir.join(format!("{}.flip.png", e.stem()));
                if framebuffer::write_rgba16_png(&path, &flip.heat_map).is_ok() {
                    result.flip_map = Some(path);
                }
            }
        }
    }
    result.reference = Some(judged.comparison);
    result.golden = judged.golden;
    result
}

/// The project's GLSL ES answers of one built-in interface (`shaders/glsl/<name>/`), translated into
/// the contract's WGSL and named by their vertex files, with what the translation says about the
/// scenes they can draw (which uniforms they declare, what the interface's rule sets).
#[derive(Clone, Debug)]
pub struct GlslAnswers {
    pub profile: glsl::Profile,
    pub pair: ShaderPair,
    /// The Phong answer's translation (both answers of an interface declare the same uniforms).
    pub translated: glsl::Translated,
    /// The reflection model the answers are written in.
    pub reflection: ReflectionModel,
}

impl GlslAnswers {
    /// The answers of `profile` in the contract's Phong reflection; `Err` says why one does not translate.
    pub fn of(profile: glsl::Profile) -> Result<Self, String> {
        GlslAnswers::of_in(profile, ReflectionModel::Phong)
    }

    /// The answers of `profile` in reflection model `reflection` (`glsl::answers::Answer::sources_in`).
    pub fn of_in(profile: glsl::Profile, reflection: ReflectionModel) -> Result<Self, String> {
        let translate = |model| {
            let answer = glsl::answers::answer(profile, model);
            let sources = answer
                .sources_in(reflection)
                .ok_or_else(|| format!("shaders/glsl/{}: its {reflection} edits no longer apply", answer.name))?;
            let file = sources.file().to_string();
            glsl::front_end_as(&sources, Some(profile.interface())).map(|t| (file, t)).map_err(|problems| {
                format!("shaders/glsl/{} ({reflection}) does not translate: {problems:?}", answer.name)
            })
        };
        let (gouraud, phong) = (translate(ShadingModel::Gouraud)?, translate(ShadingModel::Phong)?);
        let pair = ShaderPair {
            gouraud: (gouraud.0, gouraud.1.wgsl),
            phong: (phong.0, phong.1.wgsl.clone()),
            specialise: true,
        };
        Ok(GlslAnswers { profile, pair, translated: phong.1, reflection })
    }

    /// Whether they can draw `frame` in the reflection model they are written in.
    pub fn draws(&self, frame: &scene::Frame) -> bool {
        let t = &self.translated;
        t.interface.expresses_with(frame, &t.declared, &t.substitutions, self.reflection).is_ok()
    }

    /// `frame` as they are graded on it: their interface's rule for what it leaves out applied.
    pub fn frame(&self, frame: &scene::Frame) -> scene::Frame {
        glsl::defaults::apply(&self.translated.substitutions, frame)
    }
}
