//! Verdicts on shaders: the conformance run of the project's own shaders over the catalog on a GPU
//! ([`conform`]) and the grading of a student's submission ([`grader`]: sandboxed worker, batches,
//! hints), with the known mistakes ([`mistakes`]) and the quick subset ([`quick`]).
//!
//! Both judge every image with the one judge (`judge::judge`) and return plain data from `outcome`
//! (re-exported here): [`CaseResult`] rows for conformance, a [`Graded`] for a submission, every
//! student-facing text a [`Message`]. The front stages (read, validate, lint, contract) are the
//! `intake` crate's.

pub mod assignment;
mod conformance;
pub mod grader;
pub mod mistakes;
pub mod mistakes_glsl;
pub mod plan;
pub mod quick;

pub use conformance::{conform, unopened, Expected, FlipPolicy, GlslAnswers, GradeError, ShaderPair};
pub use grader::{assert_passes, check_shader, grade_file, GradeOptions, Isolation};
pub use judge::{golden_tolerance, tolerance_for, F16_TARGET_MAX_ABS, F32_TARGET_MAX_ABS};
pub use outcome::{message, Arg, Exit, Lang, Localizer, Message};
pub use outcome::{
    CaseResult, ConformanceReport, Diagnosis, Graded, Hint, IllConditioned, Location, NonFinite, Problem, SceneImages,
    SceneResult, SceneStatus, Skipped, Stage, Status, Text, Verdict, SCHEMA_VERSION,
};
