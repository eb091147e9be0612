//! Every bad input is an error value that names the file, the line and column, the field, and what to do.

use std::path::Path;

use shadecheck_scene::{ErrorKind, Scene, SceneError};

const BASE: &str = r#"format = 1
name = "tiny"
ambient = [0.1, 0.1, 0.1]

[image]
width = 64
height = 64

[camera]
eye = [0, 0, 5]
near = 1
far = 20

[mesh]
shape = "sphere"
stacks = 8
slices = 12

[[lights]]
kind = "directional"
direction = [0, 0, -1]
diffuse = [0.5, 0.5, 0.5]
specular = [0.2, 0.2, 0.2]

[material]
ambient = [1, 1, 1]
diffuse = [0.5, 0.5, 0.5]
specular = [0.5, 0.5, 0.5]
shininess = 10
"#;

const LIGHT: &str =
    "[[lights]]\nkind = \"positional\"\nposition = [0, 0, 3]\ndiffuse = [0.1, 0.1, 0.1]\nspecular = [0, 0, 0]\n\n";

fn with(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "BASE has no {from:?}");
    BASE.replacen(from, to, 1)
}

fn parse_err(text: &str) -> SceneError {
    match Scene::parse(text, Path::new("scenes/bad.toml")) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e,
    }
}

/// Asserts that `text` fails with an error at the line holding `marker`, blaming `field`, and that the
/// message says so; returns the error for further checks.
fn assert_error(text: &str, marker: &str, field: &str) -> SceneError {
    let e = parse_err(text);
    let line = text.lines().position(|l| l.contains(marker)).unwrap_or_else(|| panic!("no {marker:?}")) + 1;
    let message = e.to_string();
    println!("{message}");
    assert_eq!(e.file, Path::new("scenes/bad.toml"));
    assert_eq!(e.position.map(|p| p.line), Some(line), "{message}");
    assert!(e.position.unwrap().column >= 1);
    assert_eq!(e.field.as_deref(), Some(field), "{message}");
    assert!(message.starts_with(&format!("scenes/bad.toml:{line}:")), "{message}");
    assert!(message.contains(&format!("`{field}`")), "{message}");
    e
}

#[test]
fn the_base_scene_is_valid() {
    let scene = Scene::parse(BASE, "scenes/tiny.toml").unwrap();
    assert_eq!(scene.name, "tiny");
    scene.frame().unwrap();
}

#[test]
fn malformed_toml() {
    // The parser notices the missing `]` on the next line; the error points at the end of this one.
    let e = assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, 5"), "eye =", "camera.eye");
    assert!(matches!(*e.kind, ErrorKind::Syntax { .. }), "{e:?}");
    assert_eq!(e.position.unwrap().column, 15, "{e}");
    let e = assert_error(&with("near = 1", "near = = 1"), "near", "camera.near");
    assert!(matches!(*e.kind, ErrorKind::Syntax { .. }), "{e:?}");
    assert_error(&with("[camera]", "[camera"), "[camera", "camera");
    assert!(e.to_string().contains("malformed TOML"));
}

#[test]
fn unknown_fields() {
    let e = assert_error(&with("near = 1", "nera = 1"), "nera", "camera.nera");
    assert!(matches!(*e.kind, ErrorKind::Schema { .. }) && e.to_string().contains("unknown field"), "{e}");
    assert_error(&with("ambient = [0.1", "colour = 3\nambient = [0.1"), "colour", "colour");
    assert_error(&with("specular = [0.2, 0.2, 0.2]", "specular = [0.2, 0.2, 0.2]\nspot = 1"), "spot", "lights[0].spot");
}

#[test]
fn nan_and_infinity_are_rejected() {
    let e = assert_error(&with("near = 1", "near = nan"), "near = nan", "camera.near");
    assert!(matches!(*e.kind, ErrorKind::NotFinite { .. }), "{e:?}");
    assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, inf]"), "eye =", "camera.eye");
    assert_error(&with("shininess = 10", "shininess = -inf"), "shininess", "material.shininess");
    assert_error(
        &with("diffuse = [0.5, 0.5, 0.5]\nspecular = [0.2", "diffuse = [nan, 0.5, 0.5]\nspecular = [0.2"),
        "[nan",
        "lights[0].diffuse",
    );
}

#[test]
fn wrong_types() {
    let e = assert_error(&with("width = 64", "width = \"64\""), "width", "image.width");
    assert!(matches!(*e.kind, ErrorKind::Schema { .. }), "{e:?}");
    assert_error(&with("eye = [0, 0, 5]", "eye = [0, 5]"), "eye", "camera.eye");
    assert_error(&with("stacks = 8", "stacks = 8.5"), "stacks", "mesh.stacks");
    assert_error(&with("kind = \"directional\"", "kind = \"spot\""), "spot", "lights[0].kind");
}

#[test]
fn missing_fields() {
    let e = parse_err(&with("eye = [0, 0, 5]\n", ""));
    assert_eq!(e.field.as_deref(), Some("camera.eye"), "{e}");
    assert!(e.to_string().contains("missing field"), "{e}");
    let e = parse_err(&with("format = 1\n", ""));
    assert!(matches!(*e.kind, ErrorKind::Format { found: None }), "{e:?}");
    assert!(e.to_string().contains("format = 1"), "{e}");
}

#[test]
fn other_format_versions() {
    let e = assert_error(&with("format = 1", "format = 2"), "format = 2", "format");
    assert!(matches!(*e.kind, ErrorKind::Format { found: Some(_) }), "{e:?}");
}

#[test]
fn singular_model_matrix() {
    let e = assert_error(&with("[[lights]]", "[model]\nscale = [1, 0, 1]\n\n[[lights]]"), "scale", "model.scale");
    assert!(matches!(*e.kind, ErrorKind::SingularModel { .. }), "{e:?}");
    assert!(e.to_string().contains("non-zero"), "{e}");
    // Flattened by more than MIN_SCALE_RATIO: K's entries would dwarf f32 precision or overflow.
    assert_error(&with("[[lights]]", "[model]\nscale = [1, 1e-15, 1]\n\n[[lights]]"), "scale", "model.scale");
    assert_error(&with("[[lights]]", "[model]\nscale = [1e-300, 1, 1]\n\n[[lights]]"), "scale", "model.scale");
    Scene::parse(&with("[[lights]]", "[model]\nscale = [1, 1e-3, 1]\n\n[[lights]]"), "ok.toml").unwrap();
}

#[test]
fn more_than_four_lights() {
    let text = with("[material]", &format!("{}[material]", LIGHT.repeat(4)));
    let e = parse_err(&text);
    // The fifth [[lights]] is the fourth added one; its `kind` line is blamed.
    let line = text.lines().enumerate().filter(|(_, l)| l.starts_with("kind =")).nth(4).unwrap().0 + 1;
    assert_eq!(e.position.unwrap().line, line, "{e}");
    assert_eq!(e.field.as_deref(), Some("lights[4]"));
    assert!(matches!(*e.kind, ErrorKind::TooManyLights { count: 5 }), "{e:?}");
    assert!(e.to_string().contains("remove 1"), "{e}");
    // Four is fine.
    Scene::parse(&with("[material]", &format!("{}[material]", LIGHT.repeat(3))), "ok.toml").unwrap();
}

#[test]
fn zero_image_size() {
    let e = assert_error(&with("height = 64", "height = 0"), "height", "image.height");
    assert!(matches!(*e.kind, ErrorKind::OutOfRange { .. }), "{e:?}");
    assert_error(&with("width = 64", "width = 100000"), "width", "image.width");
}

#[test]
fn bad_depth_range() {
    assert_error(&with("far = 20", "far = 1"), "far = 1", "camera.far");
    assert_error(&with("near = 1", "near = 0"), "near = 0", "camera.near");
    assert_error(&with("near = 1", "near = -2"), "near = -2", "camera.near");
}

#[test]
fn geometry_crossing_the_near_or_far_plane() {
    // The sphere's front is 0.2 from the eye, in front of the near plane at 1.
    let e = assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, 1.2]"), "near = 1", "camera.near");
    match &*e.kind {
        ErrorKind::OutsideDepthRange { scene, .. } => assert_eq!(scene, "tiny"),
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("scene `tiny`"), "{e}");
    // Beyond the far plane: the far plane is blamed, at its own line.
    let e = assert_error(&with("far = 20", "far = 5.5"), "far = 5.5", "camera.far");
    assert!(matches!(*e.kind, ErrorKind::OutsideDepthRange { .. }), "{e:?}");
}

#[test]
fn low_shininess() {
    let e = assert_error(&with("shininess = 10", "shininess = 0.5"), "shininess", "material.shininess");
    assert!(e.to_string().contains("≥ 1"), "{e}");
}

#[test]
fn inconsistent_lights_and_meshes() {
    assert_error(&with("direction = [0, 0, -1]", "position = [0, 0, 3]"), "position", "lights[0].position");
    assert_error(&with("direction = [0, 0, -1]", "direction = [0, 0, 0]"), "[0, 0, 0]", "lights[0].direction");
    assert_error(
        &with("kind = \"directional\"\ndirection = [0, 0, -1]", "kind = \"positional\""),
        "positional",
        "lights[0].position",
    );
    assert_error(&with("shape = \"sphere\"", "shape = \"cube\""), "stacks", "mesh.stacks");
    let e = parse_err(&with("shape = \"sphere\"\n", ""));
    assert_eq!(e.field.as_deref(), Some("mesh.shape"), "{e}");
    println!("{e}");
    assert_error(&with("stacks = 8", "stacks = 1"), "stacks", "mesh.stacks");
    assert_error(&with("stacks = 8", "stacks = 8\nnormals = \"file\""), "normals", "mesh.normals");
    assert_error(
        &with("diffuse = [0.5, 0.5, 0.5]\nspecular = [0.2", "diffuse = [0.5, -0.5, 0.5]\nspecular = [0.2"),
        "-0.5",
        "lights[0].diffuse",
    );
    assert_error(&with("name = \"tiny\"", "name = \"Tiny Scene\""), "name", "name");
}

#[test]
fn bad_cameras() {
    assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, 5]\nup = [0, 0, 2]"), "up", "camera.up");
    assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, 5]\ntarget = [0, 0, 5]"), "target", "camera.target");
    assert_error(&with("near = 1", "near = 1\nfov_y_degrees = 180"), "fov", "camera.fov_y_degrees");
}

#[test]
fn unreadable_scene_file() {
    let e = Scene::load("/nonexistent/scene.toml").unwrap_err();
    assert!(matches!(*e.kind, ErrorKind::Read { .. }), "{e:?}");
    assert!(e.to_string().starts_with("/nonexistent/scene.toml: cannot read"), "{e}");
}

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("shadecheck-scene-errors-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const OBJ_MESH: &str = "[mesh]\nobj = \"meshes/thing.obj\"\n";

fn obj_scene(dir: &Path, obj: Option<&str>) -> (std::path::PathBuf, String) {
    let text = BASE.replacen("[mesh]\nshape = \"sphere\"\nstacks = 8\nslices = 12\n", OBJ_MESH, 1);
    let path = dir.join("bad.toml");
    std::fs::write(&path, &text).unwrap();
    if let Some(obj) = obj {
        std::fs::create_dir_all(dir.join("meshes")).unwrap();
        std::fs::write(dir.join("meshes/thing.obj"), obj).unwrap();
    }
    (path, text)
}

#[test]
fn missing_obj_file_names_it_and_the_scene_line() {
    let dir = temp_dir("missing-obj");
    let (path, text) = obj_scene(&dir, None);
    let e = Scene::load(&path).unwrap_err();
    let line = text.lines().position(|l| l.starts_with("obj =")).unwrap() + 1;
    assert_eq!(e.position.unwrap().line, line, "{e}");
    assert_eq!(e.field.as_deref(), Some("mesh.obj"));
    let message = e.to_string();
    assert!(message.contains("meshes/thing.obj") && message.contains("bad.toml"), "{message}");
    assert!(matches!(*e.kind, ErrorKind::ObjRead { .. }), "{e:?}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn degenerate_mesh_normal() {
    // Two copies of one triangle with opposite windings: the shared vertices' face normals cancel. The
    // vertex is named as the OBJ numbers it (from 1), at its `v` line.
    let dir = temp_dir("degenerate");
    let (path, _) = obj_scene(&dir, Some("# two faces\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"));
    let e = Scene::load(&path).unwrap_err();
    assert!(matches!(*e.kind, ErrorKind::ObjLine { line: 2, .. }), "{e:?}");
    assert_eq!(e.field.as_deref(), Some("mesh.obj"));
    let message = e.to_string();
    assert!(message.contains("meshes/thing.obj:2: vertex 1 has no normal"), "{message}");
    std::fs::remove_dir_all(dir).unwrap();
}
