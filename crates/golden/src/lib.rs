//! Golden images: one 16-bit PNG (and its exemption mask) per catalog scene and shading model, rendered
//! by the CPU reference and committed, plus a manifest recording what each was rendered from.
//!
//! A golden is **current** when its manifest entry carries the scene's frame hash and the reference
//! version of today's code, and the reference reproduces its pixels bit for bit. Anything else is a
//! [`Problem`] named with the command that regenerates it; [`check`] reports every one (damaged files
//! included), [`bless`] rewrites only what is not current, each file atomically, repairs damaged files
//! and never writes when [`Policy::CheckOnly`] (CI) is in force. [`load_expected`] gives a comparison
//! the golden of one case, refusing one that cannot be trusted.

mod bless;
mod case;
mod check;
mod error;
mod expected;
mod inspect;
mod manifest;
mod on_disk;
mod policy;
mod status;
mod temporaries;

pub use bless::{bless, BlessReport};
pub use case::{builtin_cases, catalog_cases, Case};
pub use check::check;
pub use error::GoldenError;
pub use expected::{load_expected, require_expected};
pub use manifest::{Entry, Manifest, MANIFEST_FILE};
pub use policy::Policy;
pub use status::{Problem, Status};

/// The command an instructor runs to regenerate the goldens after a deliberate change.
pub const BLESS_COMMAND: &str = "cargo run --release -- bless   (or: UPDATE_GOLDEN=1 cargo test --workspace)";
