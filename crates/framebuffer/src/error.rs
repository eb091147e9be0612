//! What can go wrong reading or writing an image file: each message names the file and what to do.

use std::path::PathBuf;

/// A failure to read or write a PNG the project keeps; names the file and what to do.
#[derive(Debug, thiserror::Error)]
pub enum PngError {
    /// Reading the file failed.
    #[error("{path}: {source}")]
    Read { path: PathBuf, source: std::io::Error },
    /// The file is not a PNG the decoder can read (truncated, or not a PNG at all).
    #[error("{path}: not a readable PNG ({source}); regenerate it (e.g. `shadecheck bless`)")]
    Decode { path: PathBuf, source: image::ImageError },
    /// The PNG decodes but holds another pixel format than the project writes.
    #[error("{path}: expected a {expected} PNG, found {found:?}; regenerate it (e.g. `shadecheck bless`)")]
    Format { path: PathBuf, expected: &'static str, found: image::ColorType },
    /// The image could not be encoded (zero-sized, or too large for PNG).
    #[error("{path}: could not encode PNG: {source}")]
    Encode { path: PathBuf, source: image::ImageError },
    /// Writing the file failed ([`files::write_atomic`]'s refusal or the OS's reason).
    #[error(transparent)]
    File(#[from] files::FileError),
}
