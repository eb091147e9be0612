//! The `shadecheck` binary end to end: it renders what the library renders, and bad input becomes a
//! message naming the file and the line, with exit code 2 — never a panic, never a partial file.

use std::path::{Path, PathBuf};

use crate::common::shadecheck;

fn scratch(name: &str) -> PathBuf {
    testkit::scratch(&format!("cli-{name}"))
}

fn scene_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{name}.toml"))
}

#[test]
fn render_writes_the_reference_image() {
    let dir = scratch("render");
    let out = dir.join("x.png");
    let scene = scene_path("directional-one");
    let run = shadecheck(&["render", scene.to_str().unwrap(), "--model", "phong", "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let frame = scene::Scene::load(&scene).unwrap().frame().unwrap();
    let expected = reference::render(&frame, &reference::Options::new(scene::ShadingModel::Phong)).unwrap();
    let (w, h, codes) = framebuffer::read_rgba16_png(&out).unwrap();
    assert_eq!((w, h), (expected.image.width, expected.image.height));
    assert_eq!(codes, expected.image.to_unorm16());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_scene_is_a_message_with_file_and_line_and_nothing_is_written() {
    let dir = scratch("bad-scene");
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(scene_path("directional-one")).unwrap();
    std::fs::write(&bad, text.replacen("[material]", "[material]\nglossiness = 3", 1)).unwrap();
    let out = dir.join("x.png");
    let run = shadecheck(&["render", bad.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("bad.toml:") && stderr.contains("glossiness"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_broken_shader_is_naga_s_diagnostic_with_its_location() {
    if !crate::common::have_gpu() {
        return;
    }
    let dir = scratch("bad-shader");
    let shader = dir.join("broken.wgsl");
    let (_, source) = shaders::model_answer(scene::ShadingModel::Phong);
    std::fs::write(&shader, source.replacen("let e = normalize(-p);", "let e = normalize(-p)", 1)).unwrap();
    let out = dir.join("x.png");
    let scene = scene_path("directional-one");
    let run = shadecheck(&[
        "render",
        scene.to_str().unwrap(),
        "--gpu",
        "--shader",
        shader.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    // The shader is checked as `grade` checks a submission, before any pipeline: rejected, exit 2.
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("broken.wgsl:63:5"), "the diagnostic names the file and line: {stderr}");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
