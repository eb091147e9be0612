//! The committed goldens are current and the reference reproduces every one bit for bit; staleness is
//! detected and named; blessing rewrites only what changed and never writes under CI.
//!
//! `UPDATE_GOLDEN=1 cargo test --test it goldens::` re-blesses (unless `CI` is set).

use std::path::{Path, PathBuf};

use golden::{bless, catalog_cases, check, Policy, Status};

use crate::common::root;

#[test]
fn every_golden_is_current_and_reproduced_bit_for_bit() {
    let cases = catalog_cases(&root().join("scenes")).expect("the catalog loads");
    assert!(cases.len() >= 20, "the catalog has {} cases; expected every scene × 2 models", cases.len());
    let dir = root().join("golden");
    match Policy::from_env() {
        Policy::Write => {
            let report = bless(&dir, &cases, Policy::Write, true).unwrap();
            for (stem, why) in &report.written {
                println!("blessed {stem} ({why:?})");
            }
            println!("{} goldens unchanged, {} removed", report.unchanged.len(), report.removed.len());
        }
        Policy::CheckOnly => {
            let problems = check(&dir, &cases).unwrap();
            let list: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
            assert!(problems.is_empty(), "{} golden(s) not current:\n{}", problems.len(), list.join("\n"));
            println!("{} goldens current, each reproduced bit for bit", cases.len());
        }
    }
}

/// A scratch copy of two catalog scenes, so staleness can be provoked without touching the repository.
fn scratch(name: &str) -> (PathBuf, PathBuf) {
    let dir = testkit::scratch(&format!("goldens-{name}"));
    let scenes = dir.join("scenes");
    std::fs::create_dir_all(&scenes).unwrap();
    for file in ["ambient-only.toml", "directional-one.toml"] {
        std::fs::copy(root().join("scenes").join(file), scenes.join(file)).unwrap();
    }
    (scenes, dir.join("golden"))
}

fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|it| it.map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect())
        .unwrap_or_default();
    names.sort();
    names
}

#[test]
fn bless_rewrites_only_what_changed_and_a_changed_scene_is_named() {
    let (scenes, goldens) = scratch("bless");
    let cases = catalog_cases(&scenes).unwrap();
    let first = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert_eq!(first.written.len(), 4);
    assert!(first.written.iter().all(|(_, why)| *why == Status::Missing));
    assert_eq!(files(&goldens).len(), 4 * 2 + 1, "{:?}", files(&goldens));
    assert!(check(&goldens, &cases).unwrap().is_empty());

    let again = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert!(again.written.is_empty(), "{:?}", again.written);
    assert_eq!(again.unchanged.len(), 4);

    // Change what one scene draws: only its two goldens are stale, and the message says what to run.
    let path = scenes.join("directional-one.toml");
    let mut doc: toml::Table = std::fs::read_to_string(&path).unwrap().parse().unwrap();
    let material = doc["material"].as_table_mut().unwrap();
    let shininess = material["shininess"].as_float().or(material["shininess"].as_integer().map(|i| i as f64)).unwrap();
    material.insert("shininess".into(), toml::Value::Float(shininess + 1.0));
    let changed = toml::to_string(&doc).unwrap();
    std::fs::write(&path, changed).unwrap();
    let cases = catalog_cases(&scenes).unwrap();
    let problems = check(&goldens, &cases).unwrap();
    assert_eq!(problems.len(), 2, "{problems:?}");
    assert!(problems.iter().all(|p| p.status == Status::SceneChanged && p.stem.starts_with("directional-one.")));
    let message = problems[0].to_string();
    assert!(
        message.contains("directional-one.") && message.contains("scene changed") && message.contains("bless"),
        "{message}"
    );

    let third = bless(&goldens, &cases, Policy::Write, true).unwrap();
    let written: Vec<&str> = third.written.iter().map(|(s, _)| s.as_str()).collect();
    assert_eq!(written, ["directional-one.gouraud", "directional-one.phong"]);
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[test]
fn check_only_never_writes_and_fails_on_a_missing_golden() {
    let (scenes, goldens) = scratch("ci");
    let cases = catalog_cases(&scenes).unwrap();
    let err = bless(&goldens, &cases, Policy::CheckOnly, true).unwrap_err().to_string();
    assert!(err.contains("is missing") && err.contains("bless"), "{err}");
    assert!(files(&goldens).is_empty(), "CheckOnly wrote {:?}", files(&goldens));
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[test]
fn an_edited_golden_png_is_caught_bit_for_bit() {
    let (scenes, goldens) = scratch("edit");
    let cases = catalog_cases(&scenes).unwrap();
    bless(&goldens, &cases, Policy::Write, true).unwrap();
    let case = &cases[2];
    let (w, h, mut codes) = framebuffer::read_rgba16_png(&case.image_path(&goldens)).unwrap();
    let centre = (h / 2 * w + w / 2) as usize;
    codes[centre][0] ^= 1;
    let edited = framebuffer::Image::from_unorm16(w, h, &codes);
    framebuffer::write_rgba16_png(&case.image_path(&goldens), &edited).unwrap();
    let problems = check(&goldens, &cases).unwrap();
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert_eq!(problems[0].status, Status::PixelsChanged { pixels: 1, max_code_diff: 1, mask_differs: false });
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}
