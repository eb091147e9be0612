//! The one judge of a rendered image. The conformance run of the project's shaders, the grader of a
//! student's submission and the time-against-error study all hold an image to what a scene must look
//! like through this crate, so a rule — a new reading of the contract, a new tolerance, a new check —
//! changes in one place.
//!
//! Data flow: [`Expected`] (the CPU reference of one scene and model in the project's reading, the
//! contract's other readings rendered on first need, the golden where there is one) + an [`Image`]
//! rendered into a [`TargetFormat`] → [`judge`] → [`Judgement`] (plain data: the comparisons, which
//! reading matched, non-finite pixels, and for a failure whether f32 arithmetic legitimately loses
//! more than the tolerance there). The conformance table and the grader's localized messages are
//! views of a `Judgement`; neither re-decides anything.
//!
//! GPU-free: it judges images, whoever made them.
//!
//! [`Image`]: framebuffer::Image
//! [`TargetFormat`]: framebuffer::TargetFormat

mod conditioning;
mod expected;
mod judgement;
mod non_finite;
mod tolerance;

pub use conditioning::conditioning;
pub use expected::Expected;
pub use judgement::{canvas_comparison, judge, nearest_reading, Judgement, Nearest};
pub use non_finite::non_finite;
pub use tolerance::{
    canvas_tolerance, golden_tolerance, tolerance_for, CANVAS_SWIFTSHADER_MAX_ABS, F16_TARGET_MAX_ABS,
    F32_TARGET_MAX_ABS,
};
