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

/// The OBJ reader gives exactly the mesh tobj 4 gave (the loader it replaced, with `triangulate` and
/// `single_index`, objects concatenated), so that the frames and goldens of OBJ scenes do not change.
mod same_as_tobj {
    use super::*;
    use proptest::prelude::*;
    use shadecheck_scene::mesh::parse_obj;

    /// The former loader's reading of `text`: (positions, normals, triangles), normals un-normalized.
    fn tobj_mesh(text: &str) -> (Vec<DVec3>, Vec<DVec3>, Vec<[u32; 3]>) {
        let options =
            tobj::LoadOptions { triangulate: true, single_index: true, ignore_points: true, ignore_lines: true };
        let (models, _) =
            tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| Err(tobj::LoadError::OpenFileFailed)).unwrap();
        let (mut positions, mut normals, mut triangles) = (Vec::new(), Vec::new(), Vec::new());
        let d = |c: &[f32]| DVec3::new(c[0].into(), c[1].into(), c[2].into());
        for m in &models {
            let base = positions.len() as u32;
            positions.extend(m.mesh.positions.chunks_exact(3).map(d));
            normals.extend(m.mesh.normals.chunks_exact(3).map(d));
            triangles.extend(m.mesh.indices.chunks_exact(3).map(|t| [t[0] + base, t[1] + base, t[2] + base]));
        }
        (positions, normals, triangles)
    }

    /// A valid OBJ: `n` vertices (some with w), optional normals and texture coordinates, then faces of
    /// 3–6 corners using positive and negative indices, split into objects and groups.
    fn obj() -> impl Strategy<Value = String> {
        let vertex = (-100i32..100, -100i32..100, -100i32..100, prop::option::of(1i32..4));
        let corner = (any::<u16>(), any::<bool>(), any::<bool>());
        let face = (prop::collection::vec(corner, 3..7), 0u8..8);
        (prop::collection::vec(vertex, 3..12), any::<bool>(), any::<bool>(), prop::collection::vec(face, 1..12))
            .prop_map(|(vertices, with_normals, with_texcoords, faces)| {
                let n = vertices.len();
                let mut text = String::from("# generated\n");
                for (x, y, z, w) in &vertices {
                    let (x, y, z) = (*x as f32 / 8.0, *y as f32 / 8.0, *z as f32 / 8.0);
                    match w {
                        Some(w) => text.push_str(&format!("v {x} {y} {z} {w}\n")),
                        None => text.push_str(&format!("v {x} {y} {z}\n")),
                    }
                }
                for k in 0..3 {
                    text.push_str(&format!("vn {} {} 1\n", k, 2 - k));
                    text.push_str(&format!("vt 0.{k} 0.5\n"));
                }
                for (corners, split) in faces {
                    match split {
                        0 => text.push_str("o part\n"),
                        1 => text.push_str("g group\ns 1\nusemtl shiny\n"),
                        _ => {}
                    }
                    text.push('f');
                    for (index, negative, alt) in corners {
                        let v = index as usize % n;
                        let v = if negative { format!("-{}", n - v) } else { format!("{}", v + 1) };
                        let k = (index as usize / 7) % 3 + 1;
                        text.push_str(&match (with_texcoords && alt, with_normals) {
                            (false, false) => format!(" {v}"),
                            (true, false) => format!(" {v}/{k}"),
                            (false, true) => format!(" {v}//{k}"),
                            (true, true) => format!(" {v}/{k}/{k}"),
                        });
                    }
                    text.push('\n');
                }
                text
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

        #[test]
        fn random_valid_objs_read_the_same(text in obj()) {
            let (positions, normals, triangles) = tobj_mesh(&text);
            let (mesh, has_normals) = parse_obj(&text, Path::new("t.obj")).unwrap();
            prop_assert_eq!(&mesh.positions, &positions);
            prop_assert_eq!(&mesh.triangles, &triangles);
            prop_assert_eq!(has_normals, !normals.is_empty());
            if has_normals {
                let normalized: Vec<DVec3> = normals.iter().map(|n| lighting::normalize(*n).unwrap()).collect();
                prop_assert_eq!(&mesh.normals, &normalized);
            }
        }
    }

    #[test]
    fn the_catalog_pyramid_reads_the_same() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/meshes/pyramid.obj");
        let text = std::fs::read_to_string(&path).unwrap();
        let (positions, _, triangles) = tobj_mesh(&text);
        let (mesh, _) = shadecheck_scene::mesh::load_obj(&path).unwrap();
        assert_eq!((mesh.positions, mesh.triangles), (positions, triangles));
    }
}
