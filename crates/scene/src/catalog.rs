//! Loading a directory of scenes.

use std::path::{Path, PathBuf};

use crate::error::{ErrorKind, SceneError};
use crate::scene::Scene;

/// Loads every `*.toml` file directly in `dir` (not in subdirectories), sorted by file name, so the
/// order is the same on every machine.
///
/// Errors: the first scene that fails to load; [`ErrorKind::Read`] when `dir` cannot be listed;
/// [`ErrorKind::DuplicateName`] when two files declare the same `name`.
pub fn catalog(dir: impl AsRef<Path>) -> Result<Vec<(PathBuf, Scene)>, SceneError> {
    let dir = dir.as_ref();
    let read_error = |e: std::io::Error| SceneError::new(dir, ErrorKind::Read { reason: e.to_string() });
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(read_error)? {
        let path = entry.map_err(read_error)?.path();
        if path.extension().is_some_and(|e| e == "toml") && path.is_file() {
            paths.push(path);
        }
    }
    paths.sort_by(|a, b| a.file_name().cmp(&b.file_name()));
    let mut scenes: Vec<(PathBuf, Scene)> = Vec::with_capacity(paths.len());
    for path in paths {
        let scene = Scene::load(&path)?;
        if let Some((other, _)) = scenes.iter().find(|(_, s)| s.name == scene.name) {
            let kind = ErrorKind::DuplicateName { name: scene.name.clone(), other: other.clone() };
            return Err(SceneError { field: Some("name".into()), ..SceneError::new(&path, kind) });
        }
        scenes.push((path, scene));
    }
    Ok(scenes)
}
