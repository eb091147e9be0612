//! Scenes whose mesh is an OBJ file, with and without `vn` normals.

use std::path::{Path, PathBuf};

use glam::DVec3;
use shadecheck_scene::{NormalSource, Scene};

const SCENE: &str = r#"format = 1
name = "obj"

[camera]
eye = [0, 0, 5]
near = 1
far = 20

[mesh]
obj = "meshes/tetra.obj"
NORMALS

[material]
ambient = [1, 1, 1]
diffuse = [0.5, 0.5, 0.5]
specular = [0, 0, 0]
shininess = 1
"#;

/// A regular-ish tetrahedron, faces counter-clockwise from outside, sharing its 4 vertices.
const TETRA: &str = "v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 4\nf 1 3 2\nf 1 4 3\nf 2 3 4\n";

fn setup(tag: &str, obj: &str, normals_line: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("shadecheck-scene-objtest-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    std::fs::write(dir.join("meshes/tetra.obj"), obj).unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(&path, SCENE.replace("NORMALS", normals_line)).unwrap();
    (dir, path)
}

fn cleanup(dir: &Path) {
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn without_normals_the_lectures_average_is_used() {
    let (dir, path) = setup("plain", TETRA, "");
    let scene = Scene::load(&path).unwrap();
    assert_eq!(scene.mesh.positions.len(), 4);
    assert_eq!(scene.mesh.triangles.len(), 4);
    // At each vertex of a regular tetrahedron the three face normals sum along the vertex direction.
    for (p, n) in scene.mesh.positions.iter().zip(&scene.mesh.normals) {
        assert!((*n - p.normalize()).length() < 1e-12, "{p}: {n}");
    }
    for t in &scene.mesh.triangles {
        let [a, b, c] = t.map(|i| scene.mesh.positions[i as usize]);
        let face = lighting::face_normal(a, b, c).unwrap();
        assert!(face.dot(a + b + c) > 0.0, "{t:?} winds inwards");
    }
    let frame = scene.frame().unwrap();
    assert_eq!(frame.mesh.indices.len(), 12);
    cleanup(&dir);
}

#[test]
fn file_normals_are_kept_and_normalized() {
    // Every vertex gets the (unnormalized) normal (0, 0, 3): obviously not the averaged one.
    let with_vn = "v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nvn 0 0 3\nf 1//1 2//1 4//1\nf 1//1 3//1 2//1\nf 1//1 4//1 3//1\nf 2//1 3//1 4//1\n";
    let (dir, path) = setup("vn", with_vn, "");
    let scene = Scene::load(&path).unwrap();
    assert_eq!(scene.mesh_spec.normals, None);
    assert!(scene.mesh.normals.iter().all(|n| *n == DVec3::Z), "{:?}", scene.mesh.normals);
    cleanup(&dir);

    // Asking for averaged normals overrides the file's.
    let (dir, path) = setup("vn-area", with_vn, "normals = \"area\"");
    let scene = Scene::load(&path).unwrap();
    assert_eq!(scene.mesh_spec.normals, Some(NormalSource::Averaged(lighting::NormalWeighting::Area)));
    for (p, n) in scene.mesh.positions.iter().zip(&scene.mesh.normals) {
        assert!((*n - p.normalize()).length() < 1e-12, "{p}: {n}");
    }
    cleanup(&dir);
}

#[test]
fn file_normals_requested_but_absent_is_an_error() {
    let (dir, path) = setup("no-vn", TETRA, "normals = \"file\"");
    let e = Scene::load(&path).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("mesh.normals"));
    assert_eq!(e.position.unwrap().line, 11, "{e}");
    assert!(e.to_string().contains("no `vn` normals"), "{e}");
    cleanup(&dir);
}

#[test]
fn a_malformed_obj_is_an_error_naming_it() {
    let (dir, path) = setup("bad", "v 0 0 zero\nf 1 2 3\n", "");
    let e = Scene::load(&path).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("mesh.obj"));
    assert!(e.to_string().contains("tetra.obj"), "{e}");
    cleanup(&dir);
}
