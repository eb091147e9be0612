//! What grading a submission produces, as plain serializable data: the JSON report (`--json`), the
//! course-platform formats and the HTML pages are all written from a [`Graded`].
//!
//! Schema: [`SCHEMA_VERSION`] is bumped on any change a reader could notice (a field removed, renamed or
//! retyped); new optional fields do not bump it. Every student-facing text is a [`Message`] (identifier
//! + arguments) with its rendering in `text`, so a reader may re-render it in another language.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::message::{Lang, Localizer, Message};
use crate::Exit;

/// The version of the [`Graded`] JSON schema (`docs/GRADE_JSON.md`).
pub const SCHEMA_VERSION: u32 = 1;

/// A message and its rendering in the report's language.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Text {
    #[serde(flatten)]
    pub message: Message,
    /// The message rendered in [`Graded::lang`].
    pub text: String,
}

impl Text {
    /// `message` rendered in `lang`.
    pub fn new(message: Message, lang: Lang) -> Self {
        let text = Localizer::get(lang).render(&message);
        Text { message, text }
    }
}

/// Where in the submission a problem is: the workspace's one source-location type.
pub use location::Location;

/// The stages a submission goes through, in order; grading stops at the first that fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Stage {
    /// Read: UTF-8, not empty, within the size limit.
    Read,
    /// naga parses and validates the WGSL.
    Validate,
    /// Static checks (loops that never end, private memory) and the contract's interface.
    Interface,
    /// The catalog scenes rendered on the GPU and compared with the reference.
    Render,
}

/// One problem that rejected a submission before rendering.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Problem {
    pub stage: Stage,
    pub message: Text,
    pub location: Option<Location>,
    /// The tool's own full diagnostic (naga's, with the source line underlined), where there is one.
    pub detail: Option<String>,
}

/// How a submission came out overall. Exit codes of `shadecheck grade`: see [`Status::exit`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Every scene passed.
    Passed,
    /// Rendered, and some scene failed (or timed out).
    Failed,
    /// Rejected before rendering (read, validate, interface).
    Rejected,
    /// The tool itself failed (no adapter, I/O, a crash of the worker not caused by the shader).
    ToolError,
}

impl Status {
    /// The exit code this outcome gives `shadecheck grade`.
    pub fn exit(self) -> Exit {
        match self {
            Status::Passed => Exit::Passed,
            Status::Failed => Exit::Failed,
            Status::Rejected => Exit::Rejected,
            Status::ToolError => Exit::ToolFailed,
        }
    }

    /// `passed`, `failed`, `rejected`, `tool-error`: the stable code in reports.
    pub fn code(self) -> &'static str {
        match self {
            Status::Passed => "passed",
            Status::Failed => "failed",
            Status::Rejected => "rejected",
            Status::ToolError => "tool-error",
        }
    }
}

/// The verdict of one scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SceneStatus {
    Pass,
    Fail,
    /// The submission's time ran out while this scene rendered.
    TimedOut,
    /// Not rendered: the time ran out before, or the worker stopped.
    NotRun,
    /// The scene could not be rendered for a reason of the tool (device lost, …).
    Error,
}

impl SceneStatus {
    pub fn passed(self) -> bool {
        self == SceneStatus::Pass
    }

    /// `pass`, `fail`, `timed-out`, `not-run`, `error`.
    pub fn code(self) -> &'static str {
        match self {
            SceneStatus::Pass => "pass",
            SceneStatus::Fail => "fail",
            SceneStatus::TimedOut => "timed-out",
            SceneStatus::NotRun => "not-run",
            SceneStatus::Error => "error",
        }
    }
}

impl SceneResult {
    /// A row with no image judged (a scene never rendered, a page's check): its verdict, points and
    /// message, every figure empty.
    pub fn without_figures(
        scene: &str,
        description: String,
        model: &str,
        status: SceneStatus,
        (points, max_points): (f64, f64),
        message: Text,
    ) -> SceneResult {
        SceneResult {
            scene: scene.to_string(),
            description,
            model: model.to_string(),
            status,
            max_error: None,
            rmse: None,
            tolerance: None,
            compared: 0,
            exempt: 0,
            exempt_differing: 0,
            exempt_worst: None,
            worst_pixel: None,
            non_finite: None,
            reading: None,
            points,
            max_points,
            message,
            images: None,
            seconds: 0.0,
            ill_conditioned: None,
            hidden_on_canvas: None,
        }
    }
}

/// Pixels that were NaN or ±infinity in the submission's image.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct NonFinite {
    pub count: u64,
    /// The first such pixel in row order: (x, y), row 0 at the top.
    pub first: (u32, u32),
}

/// The images of one scene, as PNG files (16-bit RGBA, linear values; the diff is an 8-bit heat map).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SceneImages {
    pub reference: PathBuf,
    pub submission: PathBuf,
    pub diff: PathBuf,
}

/// One catalog scene rendered with the submission and judged.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SceneResult {
    /// The scene's file stem, e.g. `non-uniform-scale`.
    pub scene: String,
    /// The scene's own description of what it exposes.
    pub description: String,
    /// The model the scene was judged as: `gouraud` or `phong`.
    pub model: String,
    pub status: SceneStatus,
    /// Largest per-channel |submission − reference| over the compared pixels (None if not rendered).
    pub max_error: Option<f32>,
    /// Root-mean-square error of the worst channel.
    pub rmse: Option<f32>,
    /// The tolerance `max_error` was held to.
    pub tolerance: Option<f32>,
    /// Pixels compared, and pixels exempt (within 1/256 px of an edge, depth ties).
    pub compared: u64,
    pub exempt: u64,
    /// Exempt pixels both images cover whose colour is over tolerance (of the reference and of every other
    /// surface that may show there): a wrong colour an exemption must not hide. Each fails the scene.
    #[serde(default)]
    pub exempt_differing: u64,
    /// Where the worst exempt pixel both images cover is, (x, y), and its error; reported whether or not
    /// it is over tolerance.
    #[serde(default)]
    pub exempt_worst: Option<(u32, u32, f32)>,
    /// Where the worst error is: (x, y).
    pub worst_pixel: Option<(u32, u32)>,
    /// NaN or infinite pixels, reported as such (never folded into an error of 0).
    pub non_finite: Option<NonFinite>,
    /// The contract's other Phong reading the image matched, when not the default one.
    pub reading: Option<String>,
    /// Points earned and available (from the rubric).
    pub points: f64,
    pub max_points: f64,
    /// One line for the student: passed, over tolerance by how much, timed out, …
    pub message: Text,
    /// Reference, submission and diff images, when written (failures, and `--report`).
    pub images: Option<SceneImages>,
    /// Wall-clock time of the render and comparison, in seconds.
    pub seconds: f64,
    /// On a failing scene: f32 arithmetic may legitimately miss the tolerance here
    /// (`reference::conditioning`), so the failure may be the GPU's rounding. The scene still fails.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ill_conditioned: Option<IllConditioned>,
    /// On a failing scene: on a WebGL canvas (8-bit, every channel clamped to [0, 1]) the image would
    /// look right — every difference is in colours below 0 or above 1, or NaN. The note says so; the
    /// scene still fails, since the colour equation never produces such values there.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hidden_on_canvas: Option<Text>,
}

/// Why a scene is ill-conditioned for f32: the estimate and its causes, most severe first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IllConditioned {
    /// Estimated largest |f32 GPU − reference| of a colour channel on the scene.
    pub estimated_error: f64,
    /// Estimated largest movement of a vertex on screen by f32 rounding, in pixels.
    pub estimated_position_error_px: f64,
    /// `scene-ill-conditioned`: what it means for the student.
    pub note: Text,
    /// One `cause-*` message per cause.
    pub causes: Vec<Text>,
}

/// What a hint says a wrong image shows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Diagnosis {
    /// A known mistake (`grade::mistakes::KNOWN`) explains the images.
    Mistake { id: String },
    /// Two known mistakes made together explain the images, and no single one does
    /// (`grade::grader::pairs`): their ids, in the catalog's order.
    Mistakes { ids: Vec<String> },
    /// The images are those of the other shading model (Gouraud handed in for Phong or the reverse).
    WrongModel { submitted: String, expected: String },
    /// No known mistake explains them; the term fit says which term is off and by what factor.
    Term { term: String, factor: f64 },
    /// Only the ambient term is there, as in the templates: the lights are not computed yet.
    Unfinished,
    /// Every failing scene is ill-conditioned for f32 and the images are within what rounding explains
    /// there ([`SceneResult::ill_conditioned`]): no mistake is named.
    Rounding,
    /// Nothing explains them well; `region` says where the error lives.
    Unexplained,
}

/// The answer to "which mistake does this image show?"
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hint {
    pub diagnosis: Diagnosis,
    /// RMS distance of the submission's images to the diagnosis' images, over the scenes compared …
    pub distance: f64,
    /// … and to the correct reference, over the same scenes.
    pub reference_distance: f64,
    /// How confident the match is: `sure` (the distance is at the noise floor), `likely`, `weak`.
    pub confidence: String,
    /// The scenes the match was measured on.
    pub scenes: Vec<String>,
    /// Where the error is largest: `lit-side`, `unlit-side`, `highlight`, `silhouette`.
    pub region: Option<String>,
    /// What the mistake is, in the lecture's words.
    pub name: Text,
    /// What to do about it.
    pub advice: Text,
    /// The other candidates, nearest first: (diagnosis id, distance).
    pub runners_up: Vec<(String, f64)>,
    /// Other diagnoses whose images are the same as this one's (within the noise floor): e.g. the
    /// reflection's sign and the eye vector's sign both negate r·e. The name mentions them.
    #[serde(default)]
    pub equivalent: Vec<String>,
}

impl Hint {
    /// A stable identifier of the diagnosis: the mistake's id, two mistakes' ids joined by `+`,
    /// `wrong-model`, `term-<term>`, `unfinished`, `rounding` or `unexplained`.
    pub fn id(&self) -> String {
        match &self.diagnosis {
            Diagnosis::Mistake { id } => id.clone(),
            Diagnosis::Mistakes { ids } => ids.join("+"),
            Diagnosis::WrongModel { .. } => "wrong-model".into(),
            Diagnosis::Term { term, .. } => format!("term-{term}"),
            Diagnosis::Unfinished => "unfinished".into(),
            Diagnosis::Rounding => "rounding".into(),
            Diagnosis::Unexplained => "unexplained".into(),
        }
    }
}

/// A submission graded: everything a report, a gradebook or another process needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Graded {
    pub schema: u32,
    pub tool_version: String,
    /// The student (a file or folder name, sanitised) in a batch; the file stem for one file.
    pub student: String,
    /// The submission file as given.
    pub file: String,
    /// The model asked for with `--expect`, if any …
    pub expected_model: Option<String>,
    /// … and the model the images were judged as (the best match when none was asked for).
    pub judged_model: Option<String>,
    /// The reflection model the assignment names: `lambert`, `phong` or `blinn-phong` (`phong` in a
    /// gradebook written before it was a dimension).
    #[serde(default = "phong_reflection")]
    pub reflection: String,
    /// The name of the assignment graded (`grade --assignment FILE`), if one was.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub assignment: Option<String>,
    pub status: Status,
    /// The last stage reached.
    pub stage: Stage,
    /// The problems that rejected it (read, validate, interface), all of them.
    pub problems: Vec<Problem>,
    pub scenes: Vec<SceneResult>,
    pub score: f64,
    pub max_score: f64,
    pub hint: Option<Hint>,
    /// The overall verdict in one sentence for the student.
    pub summary: Text,
    /// The adapter the scenes rendered on, as `backend/name/driver`.
    pub adapter: Option<String>,
    pub lang: Lang,
    /// Process start (or the batch's dispatch) to verdict, in seconds.
    pub seconds: f64,
    /// What the submission was written in, when not WGSL: the GLSL ES version and the interface it
    /// follows, with how many scenes that interface can draw.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub language: Option<Text>,
    /// Remarks that cost no points (`mediump` in a fragment shader).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<Problem>,
    /// Catalog scenes not graded because the submission's interface cannot draw them, with why.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub skipped: Vec<Skipped>,
    /// A WebGL page run in a browser: how it ran and its own computations judged (their verdicts are
    /// the `page-…` scenes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub page: Option<crate::PageResult>,
}

/// The reflection model of a result that does not say: the contract's.
fn phong_reflection() -> String {
    "phong".to_string()
}

/// A scene left out of the grading, and why (its interface has one directional light, …).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Skipped {
    pub scene: String,
    pub reason: Text,
}

impl Graded {
    /// This result with every image path it records rewritten by `move_to`: for a report folder written
    /// in one place and published in another, so the gradebook names where the images will be.
    pub fn with_image_paths(mut self, move_to: impl Fn(&std::path::Path) -> PathBuf) -> Graded {
        for images in self.scenes.iter_mut().filter_map(|s| s.images.as_mut()) {
            images.reference = move_to(&images.reference);
            images.submission = move_to(&images.submission);
            images.diff = move_to(&images.diff);
        }
        self
    }

    /// Passed scenes out of all scenes judged.
    pub fn passed_scenes(&self) -> usize {
        self.scenes.iter().filter(|s| s.status.passed()).count()
    }
}
