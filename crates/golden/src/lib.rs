//! Golden images: one 16-bit PNG (and its exemption mask) per catalog scene and shading model, rendered
//! by the CPU reference and committed, plus a manifest recording what each was rendered from.
//!
//! A golden is **current** when its manifest entry carries the scene's frame hash and the reference
//! version of today's code, and the reference reproduces its pixels bit for bit. Anything else is
//! reported by name with the command that regenerates it; [`bless`] rewrites only what is not current,
//! each file atomically, and never writes when [`Policy::CheckOnly`] (CI) is in force.

mod case;
mod check;
mod manifest;

pub use case::{catalog_cases, Case};
pub use check::{bless, check, BlessReport, GoldenError, Policy, Problem, Status};
pub use manifest::{Entry, Manifest, MANIFEST_FILE};

/// The command an instructor runs to regenerate the goldens after a deliberate change.
pub const BLESS_COMMAND: &str = "cargo run --release -- bless   (or: UPDATE_GOLDEN=1 cargo test --workspace)";
