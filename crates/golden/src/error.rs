//! Failures that stop a check or bless outright (a damaged golden is a [`crate::Problem`] instead).

use std::path::PathBuf;

use crate::BLESS_COMMAND;

/// A failure to check or bless goldens.
#[derive(Debug, thiserror::Error)]
pub enum GoldenError {
    /// A catalog scene failed to load or resolve.
    #[error(transparent)]
    Scene(#[from] scene::SceneError),
    /// The reference refused a case.
    #[error("{stem}: the reference could not render it: {source}")]
    Render { stem: String, source: reference::RenderError },
    /// Writing a golden file failed.
    #[error(transparent)]
    Image(#[from] framebuffer::PngError),
    /// Writing the manifest failed.
    #[error(transparent)]
    File(#[from] files::FileError),
    /// Listing the golden folder or removing a file failed.
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    /// [`crate::Manifest::load`] could not parse the manifest (plain `bless` rebuilds it).
    #[error("{path}:{line}: malformed golden manifest: {message}; regenerate it with: {BLESS_COMMAND}")]
    Manifest { path: PathBuf, line: usize, message: String },
    /// Under [`crate::Policy::CheckOnly`], goldens that are not current: every one, listed.
    #[error(
        "{count} golden(s) are not current and this run may not write them (CI is set, or UPDATE_GOLDEN is not):\n{list}"
    )]
    NotCurrent { count: usize, list: String },
}
