//! The hostile corpus (`tests/hostile/`, plus inputs too large to keep, generated here): every case
//! through `shadecheck grade` is rejected before rendering with exit code 2, the message names the file
//! (and the line, where there is one), and nothing is written.

use std::path::{Path, PathBuf};
use std::process::Command;

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/hostile").join(name)
}

/// Runs `grade FILE` in an empty folder; returns the exit code and the text, and asserts the folder
/// is still empty afterwards.
fn grade(file: &Path) -> (Option<i32>, String) {
    let cwd = testkit::scratch(&format!("hostile-{}", file.file_name().unwrap_or_default().to_string_lossy()));
    let out = Command::new(env!("CARGO_BIN_EXE_shadecheck"))
        .env("SHADECHECK_CACHE_DIR", crate::common::cache_dir())
        .args(["grade", file.to_str().unwrap(), "--expect", "phong"])
        .env("LC_ALL", "C")
        .current_dir(&cwd)
        .output()
        .expect("the binary runs");
    let written: Vec<_> = std::fs::read_dir(&cwd).unwrap().flatten().map(|e| e.path()).collect();
    assert!(written.is_empty(), "{}: grading it wrote {written:?}", file.display());
    let _ = std::fs::remove_dir_all(&cwd);
    (out.status.code(), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
}

#[test]
fn every_kept_hostile_shader_is_rejected_with_its_place() {
    // (file, what the first line must start with after the path, a phrase the message must hold)
    let cases = [
        ("bom-syntax-error.wgsl", ":4:5:", "expected `;`"),
        ("colour-at-location-1.wgsl", ":", "@location(1)"),
        ("diffuse-specular-swapped.wgsl", ":", "lights[0].diffuse` (C_l of the diffuse term)"),
        ("empty.wgsl", ":", "is empty; start from templates/phong.wgsl"),
        ("huge-array.wgsl", ":101:5:", "at most 8192"),
        ("latin1.wgsl", ":2:11:", "not UTF-8"),
        ("loop-forever.wgsl", ":101:5:", "this loop never ends"),
        // Loops that end only at run time: llvmpipe cuts them short and would pass them; a GPU hangs.
        ("loop-too-long.wgsl", ":105:5:", "this loop can run up to 2000000004 times"),
        ("loop-bound-unknown.wgsl", ":105:5:", "cannot tell how many times this loop runs"),
        ("material-const.wgsl", ":", "declared as a `const`"),
        // Valid WGSL that the contract allows, but no pipeline could be built from it: the student's.
        ("override-without-value.wgsl", ":40:1:", "`override MAX_LIGHTS` has no value"),
        ("shininess-u32.wgsl", ":", "must be `f32`, not `u32`"),
    ];
    for (name, at, phrase) in cases {
        let file = corpus(name);
        let (code, text) = grade(&file);
        assert_eq!(code, Some(2), "{name}:\n{text}");
        let first = text.lines().next().unwrap_or_default();
        assert!(first.starts_with(&format!("{}{at}", file.display())), "{name}: first line {first:?}");
        assert!(text.contains(phrase), "{name}: no {phrase:?} in\n{text}");
        assert!(!text.contains("Caused by") && !text.contains("Validation Error"), "{name}: wgpu's text:\n{text}");
    }
}

#[test]
fn generated_hostile_inputs_are_rejected_in_time() {
    let dir = testkit::scratch("hostile-gen");
    // 10 MB: over the read limit, refused without parsing.
    let huge = dir.join("huge.wgsl");
    std::fs::write(&huge, "// ".repeat((10 << 20) / 3)).unwrap();
    let (code, text) = grade(&huge);
    assert_eq!(code, Some(2), "{text}");
    assert!(text.contains("over the limit of 1048576 bytes"), "{text}");
    // 200 KB of valid WGSL: under the read limit, over what naga is given to parse.
    let long = dir.join("long.wgsl");
    let body: String = (0..8000).map(|i| format!("const c{i}: f32 = {i}.0;\n")).collect();
    std::fs::write(&long, &body).unwrap();
    let (code, text) = grade(&long);
    assert_eq!(code, Some(2), "{text}");
    assert!(text.contains("more than this grader parses"), "{text}");
    // 2000-deep nesting: naga's recursion limit, with the place.
    let deep = dir.join("deep.wgsl");
    std::fs::write(&deep, format!("fn f() -> f32 {{\n    return {}1.0{};\n}}\n", "(".repeat(2000), ")".repeat(2000)))
        .unwrap();
    let (code, text) = grade(&deep);
    assert_eq!(code, Some(2), "{text}");
    assert!(text.starts_with(&format!("{}:2:", deep.display())), "{text}");
    // A pipe and a device: refused before any read (a FIFO would block a reader forever).
    let fifo = dir.join("fifo.wgsl");
    let made = Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success());
    if made {
        let (code, text) = grade(&fifo);
        assert_eq!(code, Some(2), "{text}");
        assert!(text.contains("not a regular file"), "{text}");
    }
    let (code, text) = grade(Path::new("/dev/zero"));
    assert_eq!(code, Some(2), "{text}");
    assert!(text.contains("not a regular file"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The whole corpus as one class, beside a correct submission: one row per submission, every hostile
/// one rejected, the correct one passed, and the class graded (exit 0: the students' mistakes are not
/// the tool's failure), with no row lost to another's crash or hang.
#[test]
fn a_class_of_every_hostile_submission_is_graded_row_by_row() {
    if !crate::common::have_gpu() {
        return;
    }
    let dir = testkit::scratch("hostile-class");
    let class = dir.join("class");
    std::fs::create_dir_all(&class).unwrap();
    let mut hostile: Vec<String> = std::fs::read_dir(corpus(""))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".wgsl"))
        .collect();
    hostile.sort();
    for name in &hostile {
        std::fs::copy(corpus(name), class.join(name)).unwrap();
    }
    std::fs::write(class.join("zz-correct.wgsl"), shaders::PHONG_WGSL).unwrap();
    let out = dir.join("grades");
    let run = Command::new(env!("CARGO_BIN_EXE_shadecheck"))
        .env("SHADECHECK_CACHE_DIR", crate::common::cache_dir())
        .args(["grade", class.to_str().unwrap(), "--expect", "phong", "--scene", "directional-one", "--report"])
        .arg(&out)
        .output()
        .expect("the binary runs");
    let said = format!("{}{}", String::from_utf8_lossy(&run.stdout), String::from_utf8_lossy(&run.stderr));
    assert_eq!(run.status.code(), Some(0), "{said}");
    let graded = report::read_gradebook(&out).unwrap();
    assert_eq!(graded.len(), hostile.len() + 1, "one row per submission: {said}");
    for g in &graded {
        let wanted = if g.student == "zz-correct" { outcome::Status::Passed } else { outcome::Status::Rejected };
        assert_eq!(g.status, wanted, "{}: {}", g.student, g.summary.text);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
