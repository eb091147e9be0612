//! Wavefront OBJ meshes: where the text comes from (a regular file, size-capped, or memory), handed to
//! the line parser in `obj_parse`.

use std::fs::{File, FileType};
use std::io::BufReader;
use std::path::Path;

use super::obj_parse::{self, ObjMesh, MAX_OBJ_BYTES};
use super::source::MeshSource;
use super::Mesh;
use crate::error::ErrorKind;

/// Loads the OBJ file at `path`: polygons triangulated (fan), one index per vertex (positions and
/// normals share it), all objects concatenated; materials and texture coordinates are ignored. OBJ
/// faces are counter-clockwise seen from outside by convention, and are taken as they are.
///
/// Returns the mesh and whether the file had normals. With `vn` normals, they are normalized; without,
/// the returned normals are placeholders (zero) that the caller replaces by averaging.
///
/// Only a regular file is opened (a directory, FIFO or device is refused first, since reading one could
/// block or never end), and only up to [`MAX_OBJ_BYTES`](super::MAX_OBJ_BYTES).
///
/// Errors: [`ErrorKind::ObjRead`] when the file cannot be read; [`ErrorKind::ObjNotRegular`];
/// [`ErrorKind::ObjLine`] for a malformed line (not UTF-8, a bad number, an index to nothing, a zero
/// `vn`), with its line number; [`ErrorKind::ObjInvalid`] for a file with no faces;
/// [`ErrorKind::ObjTooLarge`] past a limit.
pub fn load_obj(path: &Path) -> Result<(Mesh, bool), ErrorKind> {
    read(path, MeshSource::Files).map(|m| (m.mesh, m.has_normals))
}

/// [`load_obj`] for OBJ text already in memory; `path` names it in errors.
pub fn parse_obj(text: &str, path: &Path) -> Result<(Mesh, bool), ErrorKind> {
    from_text(text, path).map(|m| (m.mesh, m.has_normals))
}

/// The OBJ named `path`, from `source`.
pub(crate) fn read(path: &Path, source: MeshSource<'_>) -> Result<ObjMesh, ErrorKind> {
    match source {
        MeshSource::Files => from_file(path),
        MeshSource::Memory(lookup) => {
            let key = super::source::normalize_path(path);
            match lookup(&key) {
                Some(text) => from_text(text, path),
                None => Err(ErrorKind::ObjRead {
                    obj: path.to_path_buf(),
                    reason: "there is no such file among the in-memory files".into(),
                }),
            }
        }
    }
}

fn from_text(text: &str, path: &Path) -> Result<ObjMesh, ErrorKind> {
    if text.len() as u64 > MAX_OBJ_BYTES {
        return Err(too_large(path, text.len() as u64));
    }
    obj_parse::parse(text.as_bytes(), path)
}

fn from_file(path: &Path) -> Result<ObjMesh, ErrorKind> {
    let obj = path.to_path_buf();
    let read_error = |e: std::io::Error| ErrorKind::ObjRead { obj: obj.clone(), reason: e.to_string() };
    // `metadata` follows symlinks and does not open the file: a FIFO is refused without blocking.
    let meta = std::fs::metadata(path).map_err(read_error)?;
    if !meta.is_file() {
        return Err(ErrorKind::ObjNotRegular { obj, what: describe(meta.file_type()) });
    }
    if meta.len() > MAX_OBJ_BYTES {
        return Err(too_large(path, meta.len()));
    }
    let file = File::open(path).map_err(read_error)?;
    // The path may have been replaced since `metadata`; check what was actually opened. The parser also
    // stops at MAX_OBJ_BYTES, should the file grow while it is read.
    let opened = file.metadata().map_err(read_error)?;
    if !opened.is_file() {
        return Err(ErrorKind::ObjNotRegular { obj, what: describe(opened.file_type()) });
    }
    obj_parse::parse(BufReader::new(file), path)
}

fn too_large(path: &Path, bytes: u64) -> ErrorKind {
    ErrorKind::ObjTooLarge {
        obj: path.to_path_buf(),
        line: None,
        what: format!("the file is {bytes} bytes, more than MAX_OBJ_BYTES = {MAX_OBJ_BYTES}"),
    }
}

/// What a non-regular file is, with an article, for [`ErrorKind::ObjNotRegular`].
pub(crate) fn describe(t: FileType) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)".into();
        }
        if t.is_char_device() {
            return "a character device".into();
        }
        if t.is_block_device() {
            return "a block device".into();
        }
        if t.is_socket() {
            return "a socket".into();
        }
    }
    if t.is_dir() {
        "a directory".into()
    } else {
        "neither a regular file nor a directory".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn parse(text: &str) -> Result<(Mesh, bool), ErrorKind> {
        parse_obj(text, Path::new("t.obj"))
    }

    #[test]
    fn a_quad_with_normals_is_triangulated_and_keeps_them() {
        let (m, has_normals) = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1 4//1\n").unwrap();
        assert!(has_normals);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(m.positions.len(), 4);
        assert!(m.normals.iter().all(|n| *n == DVec3::Z), "normalized from (0, 0, 2): {:?}", m.normals);
    }

    #[test]
    fn without_normals_placeholders_come_back() {
        let (m, has_normals) = parse("# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert!(!has_normals);
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        assert_eq!(m.normals, vec![DVec3::ZERO; 3]);
    }

    #[test]
    fn vertices_are_numbered_by_first_use_and_per_object() {
        // v 3 is used first, then v 1, v 2; negative indices count back from the last `v`; `w` divides.
        let (m, _) = parse("v 0 0 0\nv 2 0 0 2\nv 0 1 0\nf 3 -3 -2\no second\nf 1 2 3\n").unwrap();
        assert_eq!(m.positions[..3], [DVec3::Y, DVec3::ZERO, DVec3::X]);
        // A new object starts its own vertices, even for the same `v`s.
        assert_eq!(m.positions.len(), 6);
        assert_eq!(m.triangles, vec![[0, 1, 2], [3, 4, 5]]);
    }

    #[test]
    fn broken_files_are_errors_with_their_line() {
        let missing = Path::new("/nonexistent/nope.obj");
        assert!(matches!(load_obj(missing), Err(ErrorKind::ObjRead { .. })));
        assert!(matches!(parse("v 0 0 0\n"), Err(ErrorKind::ObjInvalid { .. })));
        let line = |text: &str| match parse(text) {
            Err(ErrorKind::ObjLine { line, reason, .. }) => (line, reason),
            other => panic!("{text:?}: {other:?}"),
        };
        let (l, reason) = line("v 0 0 0\nv 1 0 0\nf 1 2 7\n");
        assert_eq!(l, 3);
        assert!(reason.contains("vertex 7, but only 2 `v` line(s)"), "{reason}");
        assert!(line("v 0 0 0\nv 1 0 0\nf 0 1 2\n").1.contains("OBJ indices count from 1"));
        assert_eq!(line("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n").0, 4, "the zero `vn`'s line");
        assert_eq!(line("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n").0, 4);
        assert_eq!(line("v 0 0 0\nv 1 0 zero\n").0, 2);
        assert_eq!(line("v 0 0 0 0\n").0, 1);
        assert_eq!(line("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 3\n").0, 6);
        assert_eq!(line("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n").0, 4);
    }
}
