//! Where OBJ text comes from: the file system, or memory (a binary that carries its catalog).

use std::fmt;
use std::path::{Component, Path, PathBuf};

/// Where `mesh.obj` files are read from.
#[derive(Clone, Copy, Default)]
pub enum MeshSource<'a> {
    /// The file system: `mesh.obj` is resolved against the scene file's directory and read from disk.
    #[default]
    Files,
    /// Memory: the function gets the OBJ path as resolved against the scene path's directory, with `.`
    /// and `name/..` removed lexically by [`normalize_path`] (`scenes/x/../meshes/a.obj` →
    /// `scenes/meshes/a.obj`), and returns the file's text, or `None` when there is no such file.
    Memory(&'a dyn Fn(&Path) -> Option<&'a str>),
}

impl fmt::Debug for MeshSource<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MeshSource::Files => "Files",
            MeshSource::Memory(_) => "Memory(..)",
        })
    }
}

/// `path` with `.` components dropped and each `name/..` pair removed, without touching the file system
/// (in-memory files have no symlinks for `..` to follow). A `..` with nothing before it to remove is
/// kept, so the result never escapes what was written.
pub fn normalize_path(path: &Path) -> PathBuf {
    let mut out: Vec<Component> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.last(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out.iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_removes_dots_lexically() {
        let n = |s: &str| normalize_path(Path::new(s));
        assert_eq!(n("scenes/./meshes/a.obj"), Path::new("scenes/meshes/a.obj"));
        assert_eq!(n("scenes/x/../meshes/a.obj"), Path::new("scenes/meshes/a.obj"));
        assert_eq!(n("../a.obj"), Path::new("../a.obj"));
        assert_eq!(n("scenes/../../a.obj"), Path::new("../a.obj"));
        assert_eq!(n("/scenes/a.obj"), Path::new("/scenes/a.obj"));
    }
}
