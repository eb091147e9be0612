//! The grader's cache: what it keeps never changes a verdict, a figure or a hint; a damaged entry is
//! computed again, never trusted; `cache warm` leaves a failing submission no known mistake to render;
//! and a failing submission writes images only when asked.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use grade::grader::{self, GradeOptions, Isolation};

use crate::common::{have_gpu, repo, shadecheck, text};

fn scratch(name: &str) -> PathBuf {
    testkit::scratch(&format!("cache-{name}"))
}

/// `graded` as JSON without its timings, which are all that may differ between two gradings.
fn untimed(graded: &grade::Graded) -> serde_json::Value {
    crate::common::json_without(graded, &["seconds"])
}

fn entries(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .map(|r| r.flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect())
        .unwrap_or_default()
}

fn grade_in_process(example: &str, cache: Option<PathBuf>) -> grade::Graded {
    let options = GradeOptions {
        expect: Some(scene::ShadingModel::Phong),
        isolation: Isolation::InProcess,
        cache,
        ..GradeOptions::new(PathBuf::new())
    };
    grader::grade_file(Path::new(&repo(&format!("examples/submissions/{example}/phong.wgsl"))), example, &options)
}

#[test]
fn a_kept_or_damaged_cache_changes_no_verdict_figure_or_hint() {
    if !have_gpu() {
        return;
    }
    // One mistake (every scene's reference, readings and conditioning estimate, the candidates'
    // renders), and two at once (the pairs' renders too).
    for example in ["blinn-half-vector", "ambient-missing-and-specular-unguarded"] {
        let dir = scratch(example);
        let uncached = untimed(&grade_in_process(example, None));
        assert!(uncached["hint"]["diagnosis"].is_object(), "{example} is diagnosed: {uncached}");
        let first = untimed(&grade_in_process(example, Some(dir.clone())));
        let kept = entries(&dir);
        assert!(kept.iter().any(|e| e.starts_with("conditioning.")), "{example}: {kept:?}");
        assert!(kept.iter().any(|e| e.starts_with("reference.")), "{example}: {kept:?}");
        assert!(kept.iter().any(|e| e.starts_with("blinn-half-vector.") || e.starts_with("ambient-missing.")));
        let second = untimed(&grade_in_process(example, Some(dir.clone())));
        assert_eq!(entries(&dir), kept, "{example}: a warm run computes nothing new");
        // Every entry damaged: torn, one bit flipped, or emptied.
        for (k, name) in kept.iter().enumerate() {
            let path = dir.join(name);
            let mut bytes = std::fs::read(&path).unwrap();
            match k % 3 {
                0 => bytes.truncate(bytes.len() / 2),
                1 => {
                    let at = bytes.len() * 2 / 3;
                    bytes[at] ^= 0x04;
                }
                _ => bytes.clear(),
            }
            std::fs::write(&path, bytes).unwrap();
        }
        let damaged = untimed(&grade_in_process(example, Some(dir.clone())));
        for (what, run) in [("an empty cache", &first), ("a warm one", &second), ("a damaged one", &damaged)] {
            assert_eq!(run, &uncached, "{example}: graded with {what} differs from grading without one");
        }
        let repaired: Vec<u64> = kept.iter().map(|n| std::fs::metadata(dir.join(n)).map_or(0, |m| m.len())).collect();
        assert!(repaired.iter().all(|&len| len > 24), "{example}: every damaged entry is written again whole");
        let again = untimed(&grade_in_process(example, Some(dir.clone())));
        assert_eq!(again, uncached, "{example}: the rewritten entries read back");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn warming_leaves_a_failing_submission_no_known_mistake_to_render() {
    if !have_gpu() {
        return;
    }
    let dir = scratch("warm");
    let (cache, scenes) = (dir.join("cache"), dir.join("scenes"));
    std::fs::create_dir_all(&scenes).unwrap();
    for scene in ["directional-one", "high-shininess"] {
        std::fs::copy(repo(&format!("scenes/{scene}.toml")), scenes.join(format!("{scene}.toml"))).unwrap();
    }
    let run = |args: &[&str]| {
        let out = crate::common::command().args(args).env("SHADECHECK_CACHE_DIR", &cache).output().unwrap();
        (out.status.code(), text(&out))
    };
    let (code, out) = run(&["cache", "warm", "--scenes", scenes.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("known mistakes' renders made, 0 already kept"), "{out}");
    let (_, info) = run(&["cache", "dir"]);
    let build = PathBuf::from(info.lines().nth(1).unwrap().trim_end_matches(" (this build)"));
    let is_mistake = |e: &String| !e.starts_with("reference.") && !e.starts_with("conditioning.");
    let warmed: BTreeSet<String> = entries(&build).into_iter().filter(is_mistake).collect();
    assert!(warmed.len() >= 40, "every mistake on both scenes, both models: {}", warmed.len());
    let submission = repo("examples/submissions/blinn-half-vector/phong.wgsl");
    let (code, out) = run(&["grade", &submission, "--expect", "phong", "--scenes", scenes.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("Blinn's half vector"), "the hint names the mistake: {out}");
    let after: BTreeSet<String> = entries(&build).into_iter().filter(is_mistake).collect();
    assert_eq!(after, warmed, "grading rendered no known mistake the warm-up had not");
    let (code, again) = run(&["cache", "warm", "--scenes", scenes.to_str().unwrap()]);
    assert!(code == Some(0) && again.contains(" 0 known mistakes' renders made"), "{again}");
    let (code, cleared) = run(&["cache", "clear"]);
    assert!(code == Some(0) && cleared.contains("removed"), "{cleared}");
    assert!(entries(&build).is_empty(), "{cleared}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_failing_submission_writes_images_only_when_asked() {
    if !have_gpu() {
        return;
    }
    let dir = scratch("images");
    std::fs::create_dir_all(&dir).unwrap();
    let submission = repo("examples/submissions/normal-by-modelview/phong.wgsl");
    let out = crate::common::command()
        .args(["grade", &submission, "--expect", "phong", "--scene", "non-uniform-scale"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", text(&out));
    assert!(text(&out).contains("add --artifacts DIR (the images) or --report DIR"), "{}", text(&out));
    assert!(entries(&dir).is_empty(), "nothing written into the working folder: {:?}", entries(&dir));
    let images = dir.join("images");
    let asked = shadecheck(&[
        "grade",
        &submission,
        "--expect",
        "phong",
        "--scene",
        "non-uniform-scale",
        "--artifacts",
        images.to_str().unwrap(),
    ]);
    assert_eq!(asked.status.code(), Some(1), "{}", text(&asked));
    assert!(entries(&images).iter().any(|e| e.ends_with(".png")), "{:?}", entries(&images));
    let _ = std::fs::remove_dir_all(&dir);
}
