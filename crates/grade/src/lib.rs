//! Verdicts: a shader's GPU renders held to the CPU reference (and the goldens) within tolerances that
//! were measured, per scene, shading model and adapter. The conformance run of the project's own
//! shaders ([`conform`]) is the same pipeline a student's submission will go through.
//!
//! Everything it returns ([`CaseResult`], [`Verdict`], [`Report`]) is plain serializable data.

mod conformance;
pub mod mistakes;
mod tolerance;
mod verdict;

pub use conformance::{conform, Expected, GradeError, Perceptual, ShaderPair};
pub use tolerance::{golden_tolerance, tolerance_for, F16_TARGET_MAX_ABS, F32_TARGET_MAX_ABS};
pub use verdict::{CaseResult, Report, Verdict};
