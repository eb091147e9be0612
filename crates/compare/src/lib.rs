//! Comparisons of two rendered images: numbers against a named tolerance, a perceptual score, a diff heat
//! map, and the files a failure leaves behind.
//!
//! Data flow, one way:
//! ```text
//! (expected, actual, mask, tolerance) ──compare──▶ Comparison ──Display / summary / JSON──▶ reports
//!                      │                                │
//!                      ├──heat_map──▶ Image             └──write_failure_artifacts──▶ .expected/.actual/.diff PNGs
//!                      └──perceptual──▶ Perceptual { score (FLIP mean, p99), heat map }
//! ```
//!
//! Conventions: images are [`framebuffer::Image`]s — linear RGBA f32, row 0 at the top, alpha 0 where no
//! fragment was written. "Expected" is the reference, "actual" the image under test. Differences are taken
//! on the linear float values, per channel, never on encoded bytes. A pixel the [`framebuffer::Mask`] exempts
//! is counted and left out of the statistics; where both images cover it, its colour is still judged (it
//! may match the expected colour or one of the given alternatives), and one that matches neither is
//! reported apart, as exempt and differing ([`Comparison::exempt_differing`]), and fails.
//!
//! Non-goals: this crate knows nobody who made an image (no renderer, scene or GPU types appear here), and it
//! does not choose the tolerances a test applies — the caller names them (see [`Tolerance`]).
//!
//! Everything it reports is plain serializable data, so a `grade` step can put it into JSON or HTML
//! reports and pass it between processes.

mod artifacts;
mod error;
mod heat_map;
mod json_float;
mod metrics;
mod perceptual;
mod report;
mod tolerance;

pub use crate::artifacts::{write_failure_artifacts, Artifacts};
pub use crate::error::CompareError;
pub use crate::heat_map::{heat_map, HEAT_EXEMPT, HEAT_NON_FINITE};
pub use crate::metrics::{
    compare, compare_with, Comparison, ExemptCounts, PixelError, COVERAGE_ALPHA_THRESHOLD, WORST_PIXELS,
};
pub use crate::perceptual::{perceptual, Perceptual, PerceptualScore};
pub use crate::tolerance::Tolerance;
