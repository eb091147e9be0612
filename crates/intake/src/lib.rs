//! The grader's front stages, before anything is rendered: read (a regular UTF-8 file within a size
//! limit, [`read_submission`]), then naga's parse and validation, the lint (loops that never end,
//! private memory) and the contract's interface ([`check`]). Each rejection is a [`outcome::Problem`]
//! with its place in the student's file and a message in the student's language.
//!
//! GPU-free and glslang-free: the fuzz target of these stages builds without wgpu, and a tool that only
//! checks a file against the contract links naga alone.

mod check;
mod read;

pub use check::check;
pub use read::{from_bytes, read_submission, SourceFile, DEFAULT_MAX_BYTES};
