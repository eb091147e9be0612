//! What judging produces, as plain serializable data, and every text a student reads: the conformance
//! run's rows ([`CaseResult`], [`Verdict`], [`ConformanceReport`]), a graded submission ([`Graded`] and its
//! [`SceneResult`]s), the process exit codes ([`Exit`]), and [`Message`]s (a Fluent identifier and its
//! arguments) with their translations (`locales/<lang>/*.ftl`, rendered by [`Localizer`]).
//!
//! GPU-free by design: reports, course-platform formats and other processes read these types without
//! linking wgpu, naga or glslang (a test of the workspace's dependency graph checks it).

mod exit;
mod graded;
pub mod message;
pub mod page;
pub mod platform;
mod verdict;

pub use exit::Exit;
pub use graded::{
    Diagnosis, Graded, Hint, IllConditioned, Location, NonFinite, Problem, SceneImages, SceneResult, SceneStatus,
    Skipped, Stage, Status, Text, SCHEMA_VERSION,
};
pub use message::{sci, Arg, Lang, Localizer, Message};
pub use page::{PageError, PageMatrix, PageNormals, PageResult};
pub use platform::{PlatformOptions, TextFormat, Visibility};
pub use verdict::{CaseResult, ConformanceReport, Verdict};
