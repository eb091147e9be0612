//! Safe file writing, the one way every output of the workspace reaches the disk.
//!
//! - [`write_atomic`]: a temporary beside the target, flushed, renamed over it. A reader sees the old
//!   file or the new one, never a torn one; only regular files are replaced (a link, pipe or device
//!   at the path is refused, not written through).
//! - [`check_writable`] and [`check_outputs`]: run before any work, so a run that cannot write its
//!   outputs, or whose outputs would replace its inputs or each other, fails before it renders.
//! - [`claim_dir`], [`check_claimable`] and [`claim_dir_locked`]: many-file outputs go only into a
//!   folder the project created (a marker file says so), locked for the run so two runs never mix.
//! - [`stage_dir`]: a many-file output (a report, a gradebook) written in full beside its folder and
//!   switched into place in one step ([`Staged::publish`]), so a reader never sees a mixture of runs.
//! - [`stale_temporaries`]: what a killed writer left behind.
//!
//! Invariant: nothing here deletes or replaces a file it did not write, and every error names the
//! path and what to do.

mod atomic;
mod error;
mod owned_dir;
mod staged;
mod temporary;

pub use crate::atomic::{check_outputs, check_writable, write_atomic, write_atomic_unsynced};
pub use crate::error::FileError;
pub use crate::owned_dir::{check_claimable, claim_dir, claim_dir_locked, Claim, DirLock};
pub use crate::staged::{stage_dir, Staged};
pub use crate::temporary::{stale_temporaries, Temporary};
