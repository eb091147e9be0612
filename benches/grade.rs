//! `cargo bench --bench grade`: process start to verdict of `shadecheck grade` on the default adapter —
//! one passing submission, one failing with its hint, a never-ending one stopped by its limit, and a
//! class of 50 — then WebGL pages run whole in Chromium (one passing, one failing, a class of 30 pages),
//! with the peak memory of the grader and its workers. A bench binary (not criterion):
//! each figure is a whole process, timed from the outside as a user sees it.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_shadecheck")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Largest resident set of any waited-for descendant so far, in MiB.
fn peak_children_mib() -> f64 {
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: getrusage writes into the struct we own.
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage) };
    usage.ru_maxrss as f64 / 1024.0
}

fn run(args: &[&str]) -> (Duration, i32) {
    let started = Instant::now();
    let out = Command::new(exe()).args(args).output().expect("the binary runs");
    (started.elapsed(), out.status.code().unwrap_or(-1))
}

/// Median wall time of `n` runs.
fn median(n: usize, args: &[&str]) -> (Duration, i32) {
    let mut times: Vec<(Duration, i32)> = (0..n).map(|_| run(args)).collect();
    times.sort();
    times[n / 2]
}

fn main() {
    let adapters = Command::new(exe()).arg("adapters").output().expect("the binary runs");
    let adapters = String::from_utf8_lossy(&adapters.stdout).into_owned();
    if adapters.trim().is_empty() || adapters.starts_with("no adapter") {
        println!("no GPU adapter: nothing to measure");
        return;
    }
    println!("adapters:\n{adapters}");
    let scratch = std::env::temp_dir().join(format!("shadecheck-bench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch).unwrap();
    let artifacts = scratch.join("artifacts");
    let artifacts = artifacts.to_str().unwrap();

    let pass = repo("examples/submissions/correct-phong/phong.wgsl");
    let (t, code) = median(7, &["grade", pass.to_str().unwrap(), "--expect", "phong", "--artifacts", artifacts]);
    println!("| one passing submission, whole catalog | {:.3} s | exit {code} |", t.as_secs_f64());
    let fail = repo("examples/submissions/normal-by-modelview/phong.wgsl");
    let (t, code) = median(7, &["grade", fail.to_str().unwrap(), "--expect", "phong", "--artifacts", artifacts]);
    println!("| one failing submission with its hint | {:.3} s | exit {code} |", t.as_secs_f64());
    // GLSL ES: a WebGL 2 pair of the lights interface (the whole catalog, as the WGSL one above) and a
    // WebGL 1 pair with a known mistake; the bound is 1.5x the WGSL submission's time.
    let glsl_pass = repo("examples/submissions/glsl-lights-webgl2/phong.vert");
    let (g, code) = median(7, &["grade", glsl_pass.to_str().unwrap(), "--expect", "phong", "--artifacts", artifacts]);
    println!("| one passing GLSL ES pair, whole catalog | {:.3} s | exit {code} |", g.as_secs_f64());
    let glsl_fail = repo("examples/submissions/glsl-lights-normal-by-modelview/phong.vert");
    let (g, code) = median(7, &["grade", glsl_fail.to_str().unwrap(), "--expect", "phong", "--artifacts", artifacts]);
    println!("| one failing GLSL ES pair with its hint | {:.3} s | exit {code} |", g.as_secs_f64());
    println!("| GLSL ES / WGSL, failing with hint | {:.2}x | |", g.as_secs_f64() / t.as_secs_f64());
    let worst = repo("examples/submissions/constant-colour/phong.wgsl");
    let (t, code) = median(3, &["grade", worst.to_str().unwrap(), "--expect", "phong", "--artifacts", artifacts]);
    println!("| failing every scene, no known mistake (hint's worst case) | {:.3} s | exit {code} |", t.as_secs_f64());
    let slow = scratch.join("slow.wgsl");
    std::fs::write(
        &slow,
        shaders::PHONG_WGSL.replace(
            "    return vec4<f32>(shade(in.eye_position, normalize(in.normal)), 1.0);  // lighting per fragment",
            // Slow but within the lint's loop budget: 1,000 iterations of 64 dependent `sin`s a fragment.
            &format!(
                "    var c = in.eye_position.x;\n    for (var i = 0u; i < 1000u; i++) {{ {} }}\n    return vec4<f32>(shade(in.eye_position, normalize(in.normal)) + c * 1e-9, 1.0);",
                "c = sin(c) + 1e-7; ".repeat(64)
            ),
        ),
    )
    .unwrap();
    let (t, code) =
        run(&["grade", slow.to_str().unwrap(), "--expect", "phong", "--timeout", "2", "--artifacts", artifacts]);
    println!("| never-ending shader, --timeout 2 | {:.3} s | exit {code} |", t.as_secs_f64());

    // A class of 50: the example submissions over and over (passing, failing, rejected alike).
    let class = scratch.join("class");
    let examples: Vec<PathBuf> = std::fs::read_dir(repo("examples/submissions"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    let mut examples = examples;
    examples.sort();
    for k in 0..50 {
        let from = &examples[k % examples.len()];
        let student = class.join(format!("student-{k:02}"));
        std::fs::create_dir_all(&student).unwrap();
        for entry in std::fs::read_dir(from).unwrap().flatten() {
            std::fs::copy(entry.path(), student.join(entry.file_name())).unwrap();
        }
    }
    let report = scratch.join("grades");
    let (t, code) = run(&["grade", class.to_str().unwrap(), "--report", report.to_str().unwrap()]);
    println!(
        "| a class of 50 folders (--report, default --jobs: cores + 1) | {:.3} s | exit {code} |",
        t.as_secs_f64()
    );
    println!("peak resident memory of any grader or worker process: {:.0} MiB", peak_children_mib());
    pages(&scratch);
    let _ = std::fs::remove_dir_all(&scratch);
}

/// WebGL pages in Chromium, browser start to verdict: the correct example page and one with a mistake
/// (median of 5), and a class of 30 page folders (the examples that draw, over and over).
fn pages(scratch: &Path) {
    if browser::find_chromium().is_err() {
        println!("no Chromium: the pages are not measured");
        return;
    }
    for (what, page) in [("one passing WebGL page", "correct"), ("one failing WebGL page", "normals-inwards")] {
        let page = repo(&format!("examples/pages/{page}"));
        let (t, code) = median(5, &["grade", page.to_str().unwrap()]);
        println!("| {what}, in Chromium (median of 5) | {:.3} s | exit {code} |", t.as_secs_f64());
    }
    let class = scratch.join("pages");
    let mut examples: Vec<PathBuf> = std::fs::read_dir(repo("examples/pages"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        // The pages that never draw cost their limit, not grading: they are measured by the tests.
        .filter(|p| p.is_dir() && !p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("hostile-")))
        .collect();
    examples.sort();
    for k in 0..30 {
        let from = &examples[k % examples.len()];
        let student = class.join(format!("student-{k:02}"));
        std::fs::create_dir_all(&student).unwrap();
        for entry in std::fs::read_dir(from).unwrap().flatten() {
            std::fs::copy(entry.path(), student.join(entry.file_name())).unwrap();
        }
    }
    let report = scratch.join("page-grades");
    let (t, code) = run(&["grade", class.to_str().unwrap(), "--report", report.to_str().unwrap()]);
    println!("| a class of 30 WebGL pages (--report, default --jobs) | {:.3} s | exit {code} |", t.as_secs_f64());
}
