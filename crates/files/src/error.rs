//! What can go wrong writing a file or claiming a folder: each message names the path and what to do.

use std::path::{Path, PathBuf};

/// A failure to write a file or claim an output folder; names the path and what to do.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// Reading a folder (its entries, its lock) failed.
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    /// Writing failed. The OS error is part of this one message (not a separate cause), so a report
    /// prints it once, followed by what to do.
    #[error("cannot write {path}: {error}; {}", write_advice(.error.kind()))]
    Write { path: PathBuf, error: std::io::Error },
    /// The path names something other than a regular file. An atomic write renames a temporary file over
    /// the path, which would replace a symbolic link, pipe or device with a plain file, so it is refused.
    #[error(
        "{path} is {kind}, not a regular file: shadecheck writes only regular files, atomically (a temporary \
             beside it renamed over it), which would replace it{hint}; name a regular file instead"
    )]
    NotRegularFile { path: PathBuf, kind: &'static str, hint: String },
    /// An output folder that exists, is not empty and was not created by the project.
    #[error(
        "{dir} is not empty and holds no {marker}, so shadecheck did not create it: it writes only into \
             a folder of its own, so as never to overwrite or mix with other files; name a new or empty folder \
             (or delete this one if it is an old shadecheck folder)"
    )]
    ForeignDir { dir: PathBuf, marker: String },
    /// An output path that names one of the run's inputs.
    #[error("{option} {path} would replace the input {path}: name another file")]
    OutputIsInput { option: String, path: PathBuf },
    /// Two outputs of one run that name the same file.
    #[error("{first} and {second} both name {path}: one would replace the other; name two files")]
    OutputTwice { first: String, second: String, path: PathBuf },
    /// An output folder another run holds ([`crate::claim_dir_locked`]).
    #[error("{dir} is being written by another shadecheck run: wait for it to finish, or choose another folder")]
    Busy { dir: PathBuf },
    /// An output folder that is a file or something else.
    #[error("{path} is not a folder; name a new or empty folder instead")]
    NotAFolder { path: PathBuf },
}

impl FileError {
    /// A [`FileError::Write`] for `path`.
    pub(crate) fn write(path: &Path, error: std::io::Error) -> Self {
        FileError::Write { path: path.to_path_buf(), error }
    }
}

/// What to do about a failed write, by what the OS said.
fn write_advice(kind: std::io::ErrorKind) -> &'static str {
    use std::io::ErrorKind as K;
    match kind {
        K::PermissionDenied => {
            "this user may not write there: make the folder writable, or choose a path in a folder you own"
        }
        K::ReadOnlyFilesystem => "the file system is read-only: choose a path on a writable one",
        K::StorageFull | K::QuotaExceeded => "the disk is full: free some space, or choose a path on another disk",
        K::NotADirectory => "part of the path is a file, not a folder: correct the path",
        _ => "check that the folder can be created and written, or choose another path",
    }
}
