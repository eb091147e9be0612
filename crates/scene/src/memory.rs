//! A catalog from memory: scene and OBJ files given as (path, text) pairs, as a self-contained binary
//! carries them, parsed exactly as [`crate::catalog`] parses them from disk.

use std::path::{Path, PathBuf};

use crate::catalog::push_unique;
use crate::error::SceneError;
use crate::mesh::{normalize_path, MeshSource};
use crate::scene::Scene;

/// Parses every `*.toml` entry of `files` as a scene, sorted by file name, its `mesh.obj` looked up
/// among the other entries: `files` holds (relative path, contents) pairs such as
/// `("scenes/cube.toml", …)` and `("scenes/meshes/pyramid.obj", …)`, and an OBJ path is resolved against
/// its scene's directory as on disk (see [`MeshSource::Memory`]). Nothing is read from the file system;
/// the scenes, and so their frames, are those [`crate::catalog`] loads from the same files on disk.
///
/// Errors: the first scene that fails to parse (an OBJ missing from `files` is
/// [`crate::ErrorKind::ObjRead`]); [`crate::ErrorKind::DuplicateName`] when two scenes share a `name`.
pub fn catalog_from_memory(files: &[(&str, &str)]) -> Result<Vec<(PathBuf, Scene)>, SceneError> {
    let table: Vec<(PathBuf, &str)> =
        files.iter().map(|(path, text)| (normalize_path(Path::new(path)), *text)).collect();
    let lookup = |path: &Path| table.iter().find(|(p, _)| p == path).map(|(_, text)| *text);
    let mut sources: Vec<(&str, &str)> =
        files.iter().copied().filter(|(path, _)| Path::new(path).extension().is_some_and(|e| e == "toml")).collect();
    sources.sort_by(|(a, _), (b, _)| Path::new(a).file_name().cmp(&Path::new(b).file_name()).then(a.cmp(b)));
    let mut scenes = Vec::with_capacity(sources.len());
    for (path, text) in sources {
        let scene = Scene::parse_with_meshes(text, path, MeshSource::Memory(&lookup))?;
        push_unique(&mut scenes, PathBuf::from(path), scene)?;
    }
    Ok(scenes)
}
