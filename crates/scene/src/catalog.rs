//! Loading a directory of scenes, naming the entries that look like scenes but cannot be loaded.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::error::{ErrorKind, SceneError};
use crate::scene::Scene;

/// A catalog directory's scenes, and the `*.toml` entries that were not loaded because they are not
/// regular files.
#[derive(Clone, Debug, PartialEq)]
pub struct Catalog {
    /// Each scene with the path it was loaded from, sorted by file name.
    pub scenes: Vec<(PathBuf, Scene)>,
    /// Entries named `*.toml` that are not regular files, sorted by file name.
    pub skipped: Vec<Skipped>,
}

/// A `*.toml` entry of a catalog directory that is not a scene file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Skipped {
    /// The entry's path (the catalog directory joined with its name).
    pub path: PathBuf,
    /// Why it was not loaded.
    pub reason: SkipReason,
}

/// Why a `*.toml` catalog entry was not loaded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SkipReason {
    /// A directory.
    Directory,
    /// A symbolic link whose target does not exist.
    DanglingSymlink,
    /// A FIFO, socket or device. It is never opened: opening a FIFO for reading blocks until a writer
    /// comes.
    NotRegular {
        /// What it is, with an article: "a FIFO (named pipe)".
        what: String,
    },
    /// What it is could not be found out (a symlink loop, a directory that may not be searched).
    Unknown {
        /// The operating system's message.
        reason: String,
    },
}

impl fmt::Display for SkipReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SkipReason::Directory => f.write_str("it is a directory, not a scene file"),
            SkipReason::DanglingSymlink => f.write_str("it is a symbolic link to nothing (its target does not exist)"),
            SkipReason::NotRegular { what } => write!(f, "it is {what}, not a scene file, so it was not opened"),
            SkipReason::Unknown { reason } => write!(f, "what it is cannot be found out ({reason})"),
        }
    }
}

impl fmt::Display for Skipped {
    /// `PATH: skipped: WHY`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: skipped: {}", self.path.display(), self.reason)
    }
}

/// Loads every `*.toml` file directly in `dir` (not in subdirectories), sorted by file name, so the
/// order is the same on every machine. Entries named `*.toml` that are not regular files are left out
/// silently; [`catalog_with_skipped`] names them.
///
/// Errors: the first scene that fails to load; [`ErrorKind::Read`] when `dir` cannot be listed;
/// [`ErrorKind::DuplicateName`] when two files declare the same `name`.
pub fn catalog(dir: impl AsRef<Path>) -> Result<Vec<(PathBuf, Scene)>, SceneError> {
    catalog_with_skipped(dir).map(|c| c.scenes)
}

/// [`catalog`], also returning the `*.toml` entries that are not regular files (directories, dangling
/// symlinks, FIFOs, devices), each with the reason, so that a caller can name them. What an entry is
/// is found without opening it, so a FIFO never blocks the listing. A symlink to a regular file is a
/// scene like any other.
///
/// Errors: as [`catalog`].
pub fn catalog_with_skipped(dir: impl AsRef<Path>) -> Result<Catalog, SceneError> {
    let dir = dir.as_ref();
    let read_error = |e: std::io::Error| SceneError::new(dir, ErrorKind::Read { reason: e.to_string() });
    let mut paths = Vec::new();
    let mut skipped = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(read_error)? {
        let entry = entry.map_err(read_error)?;
        let path = entry.path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        // `metadata` follows symlinks and only stats: nothing is opened.
        let reason = match std::fs::metadata(&path) {
            Ok(m) if m.is_file() => {
                paths.push(path);
                continue;
            }
            Ok(m) if m.is_dir() => SkipReason::Directory,
            Ok(m) => SkipReason::NotRegular { what: crate::mesh::describe(m.file_type()) },
            Err(e) if e.kind() == std::io::ErrorKind::NotFound && entry.file_type().is_ok_and(|t| t.is_symlink()) => {
                SkipReason::DanglingSymlink
            }
            Err(e) => SkipReason::Unknown { reason: e.to_string() },
        };
        skipped.push(Skipped { path, reason });
    }
    paths.sort_by(|a, b| a.file_name().cmp(&b.file_name()));
    skipped.sort_by(|a, b| a.path.file_name().cmp(&b.path.file_name()));
    let mut scenes: Vec<(PathBuf, Scene)> = Vec::with_capacity(paths.len());
    for path in paths {
        let scene = Scene::load(&path)?;
        push_unique(&mut scenes, path, scene)?;
    }
    Ok(Catalog { scenes, skipped })
}

/// Appends a scene, refusing a `name` that an earlier scene already has.
pub(crate) fn push_unique(scenes: &mut Vec<(PathBuf, Scene)>, path: PathBuf, scene: Scene) -> Result<(), SceneError> {
    if let Some((other, _)) = scenes.iter().find(|(_, s)| s.name == scene.name) {
        let kind = ErrorKind::DuplicateName { name: scene.name.clone(), other: other.clone() };
        return Err(SceneError { field: Some("name".into()), ..SceneError::new(&path, kind) });
    }
    scenes.push((path, scene));
    Ok(())
}
