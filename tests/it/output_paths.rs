//! Where `shadecheck render` writes: only regular files (a symbolic link or a FIFO at `--out` is
//! refused, left as it was), one message with advice when a folder is not writable, and `render --all`
//! all or nothing.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Runs the binary, killing it after `limit` (a FIFO opened for writing would block forever).
fn shadecheck(args: &[&Path], limit: Duration) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_shadecheck"))
        .env("SHADECHECK_CACHE_DIR", crate::common::cache_dir())
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let started = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("shadecheck {args:?} ran past {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    (out.status.code(), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
}

fn scratch(name: &str) -> PathBuf {
    testkit::scratch(&format!("output-{name}"))
}

fn scene() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/ambient-only.toml")
}

fn render_to(out: &Path) -> (Option<i32>, String) {
    shadecheck(&[Path::new("render"), &scene(), Path::new("--out"), out], Duration::from_secs(60))
}

#[cfg(unix)]
#[test]
fn out_refuses_to_replace_a_symlink() {
    let dir = scratch("symlink");
    let target = dir.join("mine.png");
    std::fs::write(&target, b"not yours").unwrap();
    let link = dir.join("link.png");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let (code, out) = render_to(&link);
    assert_eq!(code, Some(3), "{out}");
    assert!(out.contains("link.png is a symbolic link, not a regular file"), "{out}");
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink(), "the link is still a link");
    assert_eq!(std::fs::read(&target).unwrap(), b"not yours");
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn out_refuses_a_fifo_without_blocking_on_it() {
    use std::os::unix::fs::FileTypeExt;
    let dir = scratch("fifo");
    let fifo = dir.join("pipe.png");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let (code, out) = render_to(&fifo);
    assert_eq!(code, Some(3), "{out}");
    assert!(out.contains("pipe.png is a named pipe (FIFO)"), "{out}");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn an_unwritable_folder_is_one_message_with_the_path_and_what_to_do() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("read-only");
    let locked = dir.join("locked");
    std::fs::create_dir(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root is not stopped by permissions; sysfs refuses new files to everyone.
    let folder = if std::fs::File::create(locked.join("probe")).is_err() { locked.clone() } else { "/sys".into() };
    let out_path = folder.join("x.png");
    let (code, out) = render_to(&out_path);
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    assert_eq!(code, Some(3), "{out}");
    assert!(out.contains(&format!("error: cannot write {}: ", out_path.display())), "{out}");
    assert!(out.contains("make the folder writable, or choose a path"), "{out}");
    assert!(!out.contains("caused by"), "said once: {out}");
    assert!(!out.contains("rendered"), "refused before rendering: {out}");
    assert!(!out_path.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn render_all_writes_nothing_when_a_later_scene_cannot_be_rendered() {
    let dir = scratch("all");
    let (scenes, renders) = (dir.join("scenes"), dir.join("renders"));
    std::fs::create_dir_all(&scenes).unwrap();
    let good = std::fs::read_to_string(scene()).unwrap();
    std::fs::write(scenes.join("a-good.toml"), good.replacen("ambient-only", "a-good", 1)).unwrap();
    // Valid as a scene, but its projection puts vertices beyond the rasterizer's guard band; it sorts
    // last, so a renderer writing as it goes would have written the first scene's images already.
    let bad = good.replacen("ambient-only", "z-bad", 1).replacen("fov_y_degrees = 45", "fov_y_degrees = 0.0001", 1);
    std::fs::write(scenes.join("z-bad.toml"), bad).unwrap();
    let args =
        [Path::new("render"), Path::new("--all"), Path::new("--scenes"), &scenes, Path::new("--out-dir"), &renders];
    let (code, out) = shadecheck(&args, Duration::from_secs(60));
    assert_eq!(code, Some(3), "{out}");
    assert!(out.contains("z-bad.toml"), "the message names the scene: {out}");
    let written: Vec<_> =
        std::fs::read_dir(&renders).map(|d| d.map(|e| e.unwrap().file_name()).collect()).unwrap_or_default();
    assert!(written.is_empty(), "nothing written, found {written:?}: {out}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `render --all --out-dir` writes only into a folder of its own: one holding someone else's files is
/// refused before any render (exit 3), and left as it was.
#[test]
fn render_all_refuses_a_folder_it_does_not_own() {
    let dir = scratch("foreign");
    let theirs = dir.join("thesis.tex");
    std::fs::write(&theirs, b"mine").unwrap();
    let args = [Path::new("render"), Path::new("--all"), Path::new("--out-dir"), &dir];
    let (code, out) = shadecheck(&args, Duration::from_secs(60));
    assert_eq!(code, Some(3), "{out}");
    assert!(out.contains("new or empty folder"), "{out}");
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["thesis.tex"], "{out}");
    assert_eq!(std::fs::read(&theirs).unwrap(), b"mine");
    let _ = std::fs::remove_dir_all(&dir);
}
