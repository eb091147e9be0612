//! Issue 9's hostile scene inputs (items 5, 11, 14): each case names the file, the line, the field, and
//! what to do, and nothing hangs or fills memory. Large inputs are generated here.

use std::path::{Path, PathBuf};

use shadecheck_scene::mesh::{parse_obj, MAX_OBJ_BYTES, MAX_OBJ_LINE_BYTES, MAX_OBJ_TRIANGLES};
use shadecheck_scene::{ErrorKind, Scene, SceneError, MAX_SCENE_BYTES, MAX_VERTICES};

const BASE: &str = r#"format = 1
name = "tiny"
ambient = [0.1, 0.1, 0.1]

[image]
width = 64
height = 64

[camera]
eye = [0, 0, 5]
fov_y_degrees = 45
near = 1
far = 20

[mesh]
shape = "sphere"
stacks = 8
slices = 12

[model]
rotate_degrees = 10

[[lights]]
kind = "directional"
direction = [0, 0, -1]
diffuse = [0.5, 0.5, 0.5]
specular = [0.2, 0.2, 0.2]
attenuation = [1, 0, 0]

[[lights]]
kind = "positional"
position = [0, 3, 3]
diffuse = [0.25, 0.25, 0.25]
specular = [0.125, 0.125, 0.125]

[material]
ambient = [1, 1, 1]
diffuse = [0.5, 0.5, 0.5]
specular = [0.5, 0.5, 0.5]
shininess = 10
"#;

fn with(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "BASE has no {from:?}");
    BASE.replacen(from, to, 1)
}

/// Asserts that `text` fails at the line holding `marker` (its `nth` occurrence), blaming `field`, with
/// the file named first; returns the error.
fn assert_error_nth(text: &str, marker: &str, nth: usize, field: &str) -> SceneError {
    let e = match Scene::parse(text, "scenes/bad.toml") {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e,
    };
    let line = text.lines().enumerate().filter(|(_, l)| l.contains(marker)).nth(nth).expect("marker").0 + 1;
    let message = e.to_string();
    println!("{message}");
    assert_eq!(e.position.map(|p| p.line), Some(line), "{message}");
    assert_eq!(e.field.as_deref(), Some(field), "{message}");
    assert!(message.starts_with(&format!("scenes/bad.toml:{line}:")), "{message}");
    e
}

fn assert_error(text: &str, marker: &str, field: &str) -> SceneError {
    assert_error_nth(text, marker, 0, field)
}

#[test]
fn the_base_scene_is_valid() {
    Scene::parse(BASE, "scenes/tiny.toml").unwrap().frame().unwrap();
}

// ---- Item 11: values finite in f64 but not in f32 -------------------------------------------------

#[test]
fn colours_beyond_f32_are_refused() {
    let e = assert_error(
        &with("diffuse = [0.5, 0.5, 0.5]\nspecular = [0.5", "diffuse = [0.5, 1e39, 0.5]\nspecular = [0.5"),
        "1e39",
        "material.diffuse",
    );
    assert!(matches!(*e.kind, ErrorKind::OutsideF32 { value, .. } if value == 1e39), "{e:?}");
    let message = e.to_string();
    assert!(message.contains("component 1") && message.contains("f32"), "{message}");
    assert_error(&with("ambient = [0.1, 0.1, 0.1]", "ambient = [0.1, 0.1, -1e39]"), "ambient =", "ambient");
}

#[test]
fn shininess_beyond_f32_is_refused() {
    let e = assert_error(&with("shininess = 10", "shininess = 1e39"), "shininess", "material.shininess");
    assert!(matches!(*e.kind, ErrorKind::OutsideF32 { .. }), "{e:?}");
    // The largest f32 itself is fine.
    Scene::parse(&with("shininess = 10", "shininess = 3.4e38"), "ok.toml").unwrap();
}

#[test]
fn directions_that_vanish_or_overflow_in_f32_are_refused() {
    for (direction, word) in
        [("[1e-300, 0, 0]", "zero"), ("[1e-20, 0, -1e-20]", "zero"), ("[0, 0, -1e30]", "overflows")]
    {
        let text = with("direction = [0, 0, -1]", &format!("direction = {direction}"));
        let e = assert_error(&text, "direction =", "lights[0].direction");
        assert!(matches!(*e.kind, ErrorKind::OutsideF32 { .. }), "{e:?}");
        assert!(e.to_string().contains(word) && e.to_string().contains("unit vector"), "{e}");
    }
    Scene::parse(&with("direction = [0, 0, -1]", "direction = [0, 0, -1e-15]"), "ok.toml").unwrap();
}

#[test]
fn attenuation_that_is_zero_in_f32_is_refused() {
    let text = with("position = [0, 3, 3]", "position = [0, 3, 3]\nattenuation = [1e-300, 0, 1e-40]");
    let e = assert_error(&text, "attenuation = [1e-300", "lights[1].attenuation");
    assert!(matches!(*e.kind, ErrorKind::OutsideF32 { .. }), "{e:?}");
    assert!(e.to_string().contains("divides by zero"), "{e}");
}

#[test]
fn positions_beyond_f32_are_refused() {
    let text = with("position = [0, 3, 3]", "position = [0, 3e39, 3]");
    assert_error(&text, "3e39", "lights[1].position");
    assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, 5e40]"), "5e40", "camera.eye");
}

#[test]
fn colour_products_that_overflow_f32_are_refused() {
    // 1e20 and 1e20 each fit in f32; the shader's product 1e40 does not.
    let text = with("diffuse = [0.25, 0.25, 0.25]", "diffuse = [0.25, 1e20, 0.25]").replacen(
        "diffuse = [0.5, 0.5, 0.5]\nspecular = [0.5",
        "diffuse = [0.5, 2e20, 0.5]\nspecular = [0.5",
        1,
    );
    // The larger factor is blamed.
    let e = assert_error(&text, "2e20", "material.diffuse");
    let message = e.to_string();
    assert!(message.contains("`material.diffuse` × `lights[1].diffuse`") && message.contains("2e40"), "{message}");
}

#[test]
fn a_positional_light_too_far_to_square_is_refused() {
    // 1e30 fits f32, but the shader's dot(L, L) = 1e60 does not.
    let e = assert_error(&with("position = [0, 3, 3]", "position = [0, 3, 1e30]"), "1e30", "lights[1].position");
    assert!(matches!(*e.kind, ErrorKind::OutsideF32 { .. }), "{e:?}");
    assert!(e.to_string().contains("dot(L, L)"), "{e}");
}

#[test]
fn a_view_matrix_that_overflows_f32_blames_the_eye() {
    // Each coordinate fits in f32; the rotated translation −R·eye (length 5.2e38) does not.
    let e = assert_error(&with("eye = [0, 0, 5]", "eye = [3e38, 3e38, 3e38]"), "eye = [3e38", "camera.eye");
    assert!(matches!(*e.kind, ErrorKind::OutsideF32 { .. }), "{e:?}");
    assert!(e.to_string().contains("model-view matrix"), "{e}");
}

#[test]
fn every_resolved_f32_is_finite() {
    // The frames of every accepted scene above hold only finite f32s.
    let frame = Scene::parse(BASE, "ok.toml").unwrap().frame().unwrap();
    let u = &frame.uniforms;
    let all = frame
        .mesh
        .positions
        .as_flattened()
        .iter()
        .chain(frame.mesh.normals.as_flattened())
        .chain(u.transforms.model_view.as_flattened())
        .chain(u.transforms.projection.as_flattened())
        .chain(u.transforms.normal_matrix.as_flattened())
        .chain(u.lighting.lights.iter().flat_map(|l| l.position.iter().chain(&l.diffuse).chain(&l.specular)));
    assert!(all.copied().all(f32::is_finite));
}

// ---- Item 14: messages that named no file or field, or the wrong one ------------------------------

#[test]
fn a_tiny_field_of_view_names_the_file_and_the_camera_field() {
    // A 1e-6° view magnifies the sphere 4e7 times: its vertices land ~1e9 pixels out.
    let e = assert_error(&with("fov_y_degrees = 45", "fov_y_degrees = 1e-6"), "fov_y_degrees", "camera.fov_y_degrees");
    assert!(matches!(*e.kind, ErrorKind::OutsideGuardBand { .. }), "{e:?}");
    let message = e.to_string();
    assert!(message.contains("guard band") && message.contains("widen the field of view"), "{message}");
    // So small that the projection itself overflows f32.
    let e = assert_error(&with("fov_y_degrees = 45", "fov_y_degrees = 1e-40"), "fov_y_degrees", "camera.fov_y_degrees");
    assert!(matches!(*e.kind, ErrorKind::OutsideF32 { .. }), "{e:?}");
}

#[test]
fn an_unknown_table_is_named_once() {
    let e = assert_error(&format!("{BASE}\n[extra]\nx = 1\n"), "[extra]", "extra");
    assert!(e.to_string().contains("field `extra`: unknown field `extra`"), "{e}");
    // A key inside a known table still gets its table's name.
    assert_error(&with("near = 1", "near = 1\nextra = 2"), "extra", "camera.extra");
}

#[test]
fn a_huge_scale_is_blamed_on_the_scale() {
    let e = assert_error(
        &with("rotate_degrees = 10", "rotate_degrees = 10\nscale = [1e30, 1e30, 1e30]"),
        "scale",
        "model.scale",
    );
    assert!(matches!(*e.kind, ErrorKind::Placement { .. }), "{e:?}");
    assert!(e.to_string().contains("with scale [1, 1, 1] it would not"), "{e}");
    // A translation that takes the mesh beyond the far plane is blamed on the translation.
    let e = assert_error(
        &with("rotate_degrees = 10", "rotate_degrees = 10\ntranslate = [0, 0, -100]"),
        "translate",
        "model.translate",
    );
    assert!(e.to_string().contains("far plane"), "{e}");
    // With no model field to blame, the camera's plane is: here the eye sits inside the sphere.
    assert_error(&with("eye = [0, 0, 5]", "eye = [0, 0, 0.5]"), "near = 1", "camera.near");
}

// ---- Item 5: OBJ files ----------------------------------------------------------------------------

struct Dir(PathBuf);

impl Dir {
    fn new(tag: &str) -> Dir {
        let dir = std::env::temp_dir().join(format!("shadecheck-scene-hostile-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Dir(dir)
    }

    /// A scene in this directory whose mesh is `obj` (a path relative to it, or absolute).
    fn scene(&self, obj: &str) -> PathBuf {
        let text = with("[mesh]\nshape = \"sphere\"\nstacks = 8\nslices = 12\n", &format!("[mesh]\nobj = \"{obj}\"\n"));
        let path = self.0.join("scene.toml");
        std::fs::write(&path, text).unwrap();
        path
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn load_err(path: &Path) -> SceneError {
    let e = Scene::load(path).expect_err("the scene must be refused");
    println!("{e}");
    assert_eq!(e.field.as_deref(), Some("mesh.obj"), "{e}");
    let text = std::fs::read_to_string(path).unwrap();
    let line = text.lines().position(|l| l.starts_with("obj =")).unwrap() + 1;
    assert_eq!(e.position.map(|p| p.line), Some(line), "the scene's `obj` line: {e}");
    e
}

#[test]
fn obj_devices_fifos_and_directories_are_refused_unopened() {
    let dir = Dir::new("special");
    let e = load_err(&dir.scene("/dev/zero"));
    assert!(matches!(&*e.kind, ErrorKind::ObjNotRegular { what, .. } if what == "a character device"), "{e:?}");
    assert!(e.to_string().contains("OBJ file /dev/zero is a character device, not a regular file"), "{e}");

    std::fs::create_dir(dir.0.join("folder.obj")).unwrap();
    let e = load_err(&dir.scene("folder.obj"));
    assert!(matches!(&*e.kind, ErrorKind::ObjNotRegular { what, .. } if what == "a directory"), "{e:?}");

    // A FIFO would block a reader until a writer comes: it must be refused without being opened (the
    // test runs on a thread, so a regression fails instead of hanging).
    let fifo = dir.0.join("pipe.obj");
    if std::process::Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success()) {
        let path = dir.scene("pipe.obj");
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || tx.send(Scene::load(&path).map(|_| ())).unwrap());
        let result = rx.recv_timeout(std::time::Duration::from_secs(20)).expect("loading a FIFO OBJ blocked");
        let e = result.unwrap_err();
        assert!(matches!(&*e.kind, ErrorKind::ObjNotRegular { what, .. } if what.contains("FIFO")), "{e:?}");
        assert!(e.to_string().contains("pipe.obj"), "{e}");
    }
}

#[test]
fn an_obj_beyond_the_size_limit_is_refused_before_reading() {
    let dir = Dir::new("big");
    // A sparse file: it takes no disk space, and reading it would take seconds.
    std::fs::File::create(dir.0.join("big.obj")).unwrap().set_len(MAX_OBJ_BYTES + 1).unwrap();
    let start = std::time::Instant::now();
    let e = load_err(&dir.scene("big.obj"));
    assert!(start.elapsed().as_secs_f64() < 1.0, "the size is checked before reading");
    assert!(matches!(&*e.kind, ErrorKind::ObjTooLarge { line: None, .. }), "{e:?}");
    let message = e.to_string();
    assert!(message.contains("big.obj") && message.contains("MAX_OBJ_BYTES"), "{message}");
    assert!(!message.contains("tessellation") && message.contains("fewer faces"), "{message}");
}

#[test]
fn an_obj_line_beyond_the_line_limit_is_refused() {
    let text = format!("v 0 0 0\n#{}\n", "x".repeat(MAX_OBJ_LINE_BYTES));
    let e = parse_obj(&text, Path::new("long.obj")).unwrap_err();
    assert!(matches!(&e, ErrorKind::ObjTooLarge { line: Some(2), .. }), "{e:?}");
    // Exactly at the limit is fine (then the file has no faces).
    let text = format!("v 0 0 0\n#{}\n", "x".repeat(MAX_OBJ_LINE_BYTES - 1));
    assert!(matches!(parse_obj(&text, Path::new("ok.obj")), Err(ErrorKind::ObjInvalid { .. })));
}

#[test]
fn an_obj_with_too_many_faces_is_refused_at_the_face_that_passes_the_limit() {
    // A few vertices reused in MAX_OBJ_TRIANGLES + 1 faces: under the vertex limit, over the face limit.
    let mut text = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    text.reserve(MAX_OBJ_TRIANGLES * 8 + 16);
    for _ in 0..=MAX_OBJ_TRIANGLES {
        text.push_str("f 1 2 3\n");
    }
    let e = parse_obj(&text, Path::new("many.obj")).unwrap_err();
    let line = 3 + MAX_OBJ_TRIANGLES + 1;
    assert!(matches!(&e, ErrorKind::ObjTooLarge { line: Some(l), .. } if *l == line), "{e:?}");
    let message = e.to_string();
    assert!(message.starts_with(&format!("OBJ file many.obj:{line}: more than MAX_OBJ_TRIANGLES")), "{message}");
    assert!(!message.contains("tessellation"), "{message}");
}

#[test]
fn an_obj_with_too_many_vertices_is_told_to_simplify_not_to_lower_its_tessellation() {
    let mut text = String::with_capacity(MAX_VERTICES * 20);
    for i in 0..=MAX_VERTICES {
        text.push_str(&format!("v {i} 0 0\n"));
    }
    let e = parse_obj(&text, Path::new("dense.obj")).unwrap_err();
    assert!(matches!(&e, ErrorKind::ObjTooLarge { line: Some(l), .. } if *l == MAX_VERTICES + 1), "{e:?}");
    let message = e.to_string();
    assert!(message.contains("MAX_VERTICES") && message.contains("simplify the mesh"), "{message}");
    assert!(!message.contains("tessellation"), "{message}");
}

#[test]
fn obj_errors_carry_the_obj_line_and_count_vertices_from_one() {
    let dir = Dir::new("lines");
    let cases: [(&[u8], usize, &str); 6] = [
        (b"v 0 0 0\nv 1 0 0\nf 1 2 3\n", 3, "vertex 3, but only 2 `v` line(s)"),
        (b"v 0 0 0\nv 1 0 x\n", 2, "`x` is not a number"),
        (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "OBJ indices count from 1"),
        (b"v 0 0 0\nv 1e39 0 0\n", 2, "not a finite f32"),
        (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4, "at least 3 corners"),
        // Latin-1: the é of "café" is the single byte 0xE9.
        (b"v 0 0 0\nv 1 0 0\nv 0 1 0\n# caf\xe9\nf 1 2 3\n", 4, "not UTF-8 (byte 0xE9 at column 6"),
    ];
    for (obj, line, words) in cases {
        std::fs::write(dir.0.join("m.obj"), obj).unwrap();
        let e = load_err(&dir.scene("m.obj"));
        assert!(matches!(&*e.kind, ErrorKind::ObjLine { line: l, .. } if *l == line), "{e:?}");
        let message = e.to_string();
        assert!(message.contains(&format!("m.obj:{line}: ")) && message.contains(words), "{message}");
    }
}

/// An OBJ at both limits: a grid of 1023 × 1023 quads with per-vertex `vn`, written `f a//a b//b c//c d//d`,
/// is 2²⁰ vertices (MAX_VERTICES exactly) and 2 · 1023² triangles (4094 under MAX_OBJ_TRIANGLES). Loaded
/// through a scene and resolved into a frame. Seconds long, so not run by default; to measure it:
/// `/usr/bin/time -v cargo test --release -p shadecheck-scene --test hostile -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement (seconds, ~0.3 GB); run with --ignored"]
fn an_obj_at_both_limits_loads_through_a_scene() {
    use std::fmt::Write;
    let (rows, cols) = (1023usize, 1023usize);
    let mut text = String::with_capacity(160 << 20);
    for i in 0..=rows {
        for j in 0..=cols {
            writeln!(text, "v {:.6} {:.6} 0.000000", j as f64 / cols as f64 - 0.5, i as f64 / rows as f64 - 0.5)
                .unwrap();
        }
    }
    text.push_str("vn 0 0 1\n");
    let v = |i: usize, j: usize| i * (cols + 1) + j + 1;
    for i in 0..rows {
        for j in 0..cols {
            let (a, b, c, d) = (v(i, j), v(i, j + 1), v(i + 1, j + 1), v(i + 1, j));
            writeln!(text, "f {a}//1 {b}//1 {c}//1 {d}//1").unwrap();
        }
    }
    let dir = Dir::new("at-limits");
    std::fs::write(dir.0.join("grid.obj"), &text).unwrap();
    let bytes = text.len();
    drop(text);
    let start = std::time::Instant::now();
    let scene = Scene::load(dir.scene("grid.obj")).unwrap();
    let loaded = start.elapsed();
    let frame = scene.frame().unwrap();
    println!(
        "OBJ of {bytes} bytes: {} vertices, {} triangles; Scene::load {:.2} s, + frame {:.2} s",
        frame.mesh.positions.len(),
        frame.mesh.indices.len() / 3,
        loaded.as_secs_f64(),
        start.elapsed().as_secs_f64() - loaded.as_secs_f64()
    );
    assert_eq!(frame.mesh.positions.len(), MAX_VERTICES);
    assert_eq!(frame.mesh.indices.len() / 3, 2 * rows * cols);
    assert!(2 * rows * cols <= MAX_OBJ_TRIANGLES && (bytes as u64) < MAX_OBJ_BYTES);
}

// ---- The scene file itself --------------------------------------------------------------------------

#[test]
fn an_endless_or_oversized_scene_file_is_refused_before_it_is_read_whole() {
    // A device (or FIFO) is not opened at all: reading one could block or never end.
    let e = Scene::load("/dev/zero").unwrap_err();
    assert!(matches!(*e.kind, ErrorKind::Read { .. }), "{e:?}");
    assert!(e.to_string().contains("not a regular file"), "{e}");
    // A regular file is read one byte past the cap, no further.
    let dir = std::env::temp_dir().join(format!("shadecheck-scene-oversized-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.toml");
    std::fs::write(&big, "#".repeat(MAX_SCENE_BYTES as usize + 1)).unwrap();
    let e = Scene::load(&big).unwrap_err();
    assert!(matches!(*e.kind, ErrorKind::NotSceneText { .. }), "{e:?}");
    assert!(e.to_string().contains("the file is longer than MAX_SCENE_BYTES"), "{e}");
    assert_eq!(MAX_SCENE_BYTES, 1 << 20);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_latin1_scene_file_says_where() {
    let dir = Dir::new("latin1");
    let path = dir.0.join("s.toml");
    let mut bytes = BASE.replacen("name = \"tiny\"", "name = \"tiny\"\ndescription = \"caf\u{1}\"", 1).into_bytes();
    let at = bytes.iter().position(|&b| b == 1).unwrap();
    bytes[at] = 0xE9;
    std::fs::write(&path, bytes).unwrap();
    let e = Scene::load(&path).unwrap_err();
    assert_eq!(e.position.map(|p| (p.line, p.column)), Some((3, 19)), "{e}");
    assert!(e.to_string().contains("not UTF-8 (byte 0xE9"), "{e}");
}
