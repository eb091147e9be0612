//! Verdicts: a shader's GPU renders held to the CPU reference (and the goldens) within tolerances that
//! were measured, per scene, shading model and adapter. The conformance run of the project's own
//! shaders ([`conform`]) and the grading of a student's submission ([`grader`]) share one pipeline.
//!
//! Everything it returns ([`CaseResult`], [`Verdict`], [`Report`], [`Graded`]) is plain serializable
//! data; every student-facing text is a [`Message`] (a Fluent identifier and its arguments).

mod conformance;
pub mod grader;
pub mod message;
pub mod mistakes;
pub mod mistakes_glsl;
pub mod outcome;
pub mod quick;
mod tolerance;
mod verdict;

pub use conformance::{conform, unopened, Expected, GradeError, Perceptual, ShaderPair};
pub use grader::{assert_passes, check_shader, grade_file, GradeOptions, Isolation};
pub use message::{Arg, Lang, Localizer, Message};
pub use outcome::{
    Diagnosis, Graded, Hint, IllConditioned, Location, NonFinite, Problem, SceneImages, SceneResult, SceneStatus,
    Skipped, Stage, Status, Text, SCHEMA_VERSION,
};
pub use tolerance::{golden_tolerance, tolerance_for, F16_TARGET_MAX_ABS, F32_TARGET_MAX_ABS};
pub use verdict::{CaseResult, Report, Verdict};
