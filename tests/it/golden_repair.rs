//! `shadecheck bless` end to end on damaged goldens: a plain bless repairs what it finds unreadable
//! (PNGs, the manifest) and removes an interrupted bless's temporaries; `--check` and `CI=true` list
//! every damaged file and exit non-zero; the manifest is the same bytes however the catalog is named.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary, with the environment that decides whether bless may write cleared.
fn shadecheck(args: &[&Path], cwd: &Path) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_shadecheck"));
    command.env("SHADECHECK_CACHE_DIR", crate::common::cache_dir());
    command.args(args).current_dir(cwd).env_remove("CI").env_remove("UPDATE_GOLDEN");
    command
}

fn run(command: &mut Command) -> (Option<i32>, String) {
    let Output { status, stdout, stderr } = command.output().expect("the binary runs");
    (status.code(), format!("{}{}", String::from_utf8_lossy(&stdout), String::from_utf8_lossy(&stderr)))
}

/// A scratch folder holding `scenes/` with one small catalog scene (two goldens).
fn scratch(name: &str) -> PathBuf {
    let dir = testkit::scratch(&format!("golden-repair-{name}"));
    std::fs::create_dir_all(dir.join("scenes")).unwrap();
    let catalog = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    std::fs::copy(catalog.join("ambient-only.toml"), dir.join("scenes/ambient-only.toml")).unwrap();
    dir
}

/// `shadecheck bless --scenes <dir>/scenes --golden <dir>/golden [extra]`, run in `dir`.
fn bless(dir: &Path, extra: &[&str]) -> Command {
    let (scenes, golden) = (dir.join("scenes"), dir.join("golden"));
    let mut command =
        shadecheck(&[Path::new("bless"), Path::new("--scenes"), &scenes, Path::new("--golden"), &golden], dir);
    command.args(extra);
    command
}

fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap())
        .map(|e| (e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).unwrap()))
        .collect();
    files.sort();
    files
}

#[test]
fn plain_bless_repairs_a_truncated_png_and_a_corrupt_manifest_which_check_and_ci_both_list() {
    let dir = scratch("repair");
    let golden = dir.join("golden");
    let (code, out) = run(&mut bless(&dir, &[]));
    assert_eq!(code, Some(0), "{out}");
    let pristine = snapshot(&golden);

    let png = golden.join("ambient-only.phong.png");
    let bytes = std::fs::read(&png).unwrap();
    std::fs::write(&png, &bytes[..bytes.len() / 3]).unwrap();
    std::fs::write(golden.join("manifest.toml"), "format = 1\n[golden.\"ambient-only.phong\"]\nscene_file = ").unwrap();

    for (label, mut command) in [("--check", bless(&dir, &["--check"])), ("CI=true", bless(&dir, &[]))] {
        if label == "CI=true" {
            command.env("CI", "true");
        }
        let (code, out) = run(&mut command);
        assert_eq!(code, Some(1), "{label}: {out}");
        assert!(out.contains("manifest.toml is unreadable: line "), "{label} names the manifest: {out}");
        assert!(out.contains("ambient-only.phong.png) is unreadable"), "{label} names the PNG too: {out}");
        assert!(!out.contains("panicked"), "{out}");
    }

    let (code, out) = run(&mut bless(&dir, &[]));
    assert_eq!(code, Some(0), "plain bless repairs: {out}");
    assert!(out.contains("rebuilt") && out.contains("wrote ambient-only.phong"), "{out}");
    assert_eq!(snapshot(&golden), pristine, "repaired byte for byte");
    let (code, out) = run(&mut bless(&dir, &["--check"]));
    assert_eq!((code, out.contains("2 of 2 goldens current")), (Some(0), true), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(target_os = "linux")]
#[test]
fn bless_removes_the_temporaries_of_an_interrupted_bless_and_check_reports_them() {
    let dir = scratch("temporaries");
    let golden = dir.join("golden");
    assert_eq!(run(&mut bless(&dir, &[])).0, Some(0));
    // What `kill -9` mid-bless leaves; a PID above the kernel's maximum was never running.
    let stale = golden.join(".ambient-only.gouraud.mask.png.4999999.tmp");
    std::fs::write(&stale, b"half a png").unwrap();

    let (code, out) = run(&mut bless(&dir, &["--check"]));
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains(".ambient-only.gouraud.mask.png.4999999.tmp is a temporary file"), "{out}");
    assert!(out.contains("2 of 2 goldens current; 1 other file(s)"), "{out}");

    let (code, out) = run(&mut bless(&dir, &[]));
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("removed") && !stale.exists(), "{out}");
    assert_eq!(run(&mut bless(&dir, &["--check"])).0, Some(0));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_manifest_is_the_same_bytes_from_any_working_directory_and_path_form() {
    let dir = scratch("paths");
    let relative = shadecheck(
        &[Path::new("bless"), Path::new("--scenes"), Path::new("scenes"), Path::new("--golden"), Path::new("here")],
        &dir,
    );
    let absolute = shadecheck(
        &[Path::new("bless"), Path::new("--scenes"), &dir.join("scenes"), Path::new("--golden"), &dir.join("there")],
        Path::new("/"),
    );
    for mut command in [relative, absolute] {
        let (code, out) = run(&mut command);
        assert_eq!(code, Some(0), "{out}");
    }
    let here = std::fs::read_to_string(dir.join("here/manifest.toml")).unwrap();
    assert_eq!(here, std::fs::read_to_string(dir.join("there/manifest.toml")).unwrap());
    assert_eq!(here.matches("scene_file = \"scenes/ambient-only.toml\"").count(), 2, "{here}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_calls_a_wrong_size_golden_by_its_name_not_a_changed_scene() {
    let dir = scratch("size");
    assert_eq!(run(&mut bless(&dir, &[])).0, Some(0));
    let png = dir.join("golden/ambient-only.gouraud.png");
    framebuffer::write_rgba16_png(&png, &framebuffer::Image::new(64, 32, [0.0, 0.0, 0.0, 1.0])).unwrap();
    let (code, out) = run(&mut bless(&dir, &["--check"]));
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("ambient-only.gouraud.png) is 64x32, the scene renders 256x256; re-bless"), "{out}");
    assert!(!out.contains("scene changed"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}
