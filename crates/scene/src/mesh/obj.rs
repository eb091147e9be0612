//! Wavefront OBJ meshes, read with tobj.

use std::path::Path;

use glam::DVec3;

use super::{check_size, Mesh};
use crate::error::ErrorKind;

/// Loads the OBJ file at `path`: polygons triangulated (fan), one index per vertex (positions and
/// normals share it), all objects concatenated; materials and texture coordinates are ignored. OBJ
/// faces are counter-clockwise seen from outside by convention, and are taken as they are.
///
/// Returns the mesh and whether the file had normals. With `vn` normals, they are normalized; without,
/// the returned normals are placeholders (zero) that the caller replaces by averaging.
///
/// Errors: [`ErrorKind::ObjRead`] when the file cannot be read; [`ErrorKind::ObjInvalid`] when it does not
/// parse, has no triangles, has non-finite numbers, or gives normals to only some of its faces;
/// [`ErrorKind::DegenerateNormal`] for a zero `vn`; [`ErrorKind::MeshTooLarge`].
pub fn load_obj(path: &Path) -> Result<(Mesh, bool), ErrorKind> {
    let obj = path.to_path_buf();
    let bytes = std::fs::read(path).map_err(|e| ErrorKind::ObjRead { obj: obj.clone(), reason: e.to_string() })?;
    let invalid = |reason: String| ErrorKind::ObjInvalid { obj: obj.clone(), reason };
    let options = tobj::LoadOptions { triangulate: true, single_index: true, ignore_points: true, ignore_lines: true };
    let (models, _materials) = tobj::load_obj_buf(&mut &bytes[..], &options, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| invalid(format!("{e}; check the file's syntax")))?;

    let mut mesh = Mesh::default();
    let mut with_normals = 0;
    for model in &models {
        let m = &model.mesh;
        let base = mesh.positions.len();
        check_size((base + m.positions.len() / 3) as u64)?;
        if m.positions.len() % 3 != 0 || m.indices.len() % 3 != 0 {
            return Err(invalid("positions or indices do not come in threes".into()));
        }
        mesh.positions.extend(m.positions.chunks_exact(3).map(|c| DVec3::new(c[0].into(), c[1].into(), c[2].into())));
        if !m.normals.is_empty() {
            if m.normals.len() != m.positions.len() {
                return Err(invalid(format!("object `{}` gives `vn` normals to only some of its faces", model.name)));
            }
            with_normals += 1;
            mesh.normals.extend(m.normals.chunks_exact(3).map(|c| DVec3::new(c[0].into(), c[1].into(), c[2].into())));
        } else {
            mesh.normals.extend(std::iter::repeat_n(DVec3::ZERO, m.positions.len() / 3));
        }
        for t in m.indices.chunks_exact(3) {
            let tri = [t[0], t[1], t[2]].map(|i| i as usize + base);
            if tri.iter().any(|&i| i >= mesh.positions.len()) {
                return Err(invalid("a face refers to a vertex that does not exist".into()));
            }
            mesh.triangles.push(tri.map(|i| i as u32));
        }
    }
    if mesh.triangles.is_empty() {
        return Err(invalid("it has no faces (`f` lines); a mesh needs at least one triangle".into()));
    }
    if let Some(i) = mesh.positions.iter().position(|p| !p.is_finite()) {
        return Err(invalid(format!("vertex {i} has a NaN or infinite coordinate")));
    }
    if with_normals != 0 && with_normals != models.iter().filter(|m| !m.mesh.positions.is_empty()).count() {
        return Err(invalid("some objects have `vn` normals and some do not; give all or none".into()));
    }
    let has_normals = with_normals != 0;
    if has_normals {
        for (vertex, n) in mesh.normals.iter_mut().enumerate() {
            *n = lighting::normalize(*n).map_err(|e| ErrorKind::DegenerateNormal { vertex, reason: e.to_string() })?;
        }
    }
    Ok((mesh, has_normals))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    fn temp_dir(tag: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("shadecheck-scene-obj-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_quad_with_normals_is_triangulated_and_keeps_them() {
        let dir = temp_dir("normals");
        let path = write(&dir, "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1 4//1\n");
        let (m, has_normals) = load_obj(&path).unwrap();
        assert!(has_normals);
        assert_eq!(m.triangles.len(), 2);
        assert_eq!(m.positions.len(), 4);
        assert!(m.normals.iter().all(|n| *n == DVec3::Z), "normalized from (0, 0, 2): {:?}", m.normals);
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn without_normals_placeholders_come_back() {
        let dir = temp_dir("plain");
        let path = write(&dir, "tri.obj", "# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        let (m, has_normals) = load_obj(&path).unwrap();
        assert!(!has_normals);
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn broken_files_are_errors() {
        let dir = temp_dir("broken");
        let missing = dir.join("nope.obj");
        assert!(matches!(load_obj(&missing), Err(ErrorKind::ObjRead { .. })));
        let empty = write(&dir, "empty.obj", "v 0 0 0\n");
        assert!(matches!(load_obj(&empty), Err(ErrorKind::ObjInvalid { .. })));
        let out_of_range = write(&dir, "oor.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
        assert!(matches!(load_obj(&out_of_range), Err(ErrorKind::ObjInvalid { .. })));
        let zero_normal = write(&dir, "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n");
        assert!(matches!(load_obj(&zero_normal), Err(ErrorKind::DegenerateNormal { vertex: 0, .. })));
        std::fs::remove_dir_all(dir).unwrap();
    }
}
