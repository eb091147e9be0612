//! `grade --quick` grades on the scenes of `docs/quick-scenes.txt` only: every known mistake must still
//! be caught on one of them with a margin of at least 10× the widest tolerance, on every adapter (the
//! criterion `shadecheck measure` chose them by).

use std::path::PathBuf;

/// Every known mistake lists a quick scene among the scenes that expose it (`exposed_by`), and
/// `tests/it/conformance.rs::a_wrong_shader_is_rejected` renders every mistake, in every model it applies
/// to, on every `exposed_by` scene and adapter and holds each to a margin of 10× the widest tolerance —
/// so each is caught on the quick scenes without rendering anything twice here.
#[test]
fn every_mistake_is_exposed_by_a_quick_scene() {
    let quick = grade::quick::scenes();
    let catalog: Vec<String> =
        golden::builtin_cases().expect("the catalog loads").into_iter().map(|c| c.scene).collect();
    for scene in &quick {
        assert!(catalog.contains(scene), "the quick scene {scene} is not in the catalog");
    }
    for mistake in grade::mistakes::KNOWN {
        for &reflection in mistake.reflections {
            let quick = grade::quick::scenes_in(reflection);
            let exposing = mistake.exposed_by_in(reflection);
            assert!(
                exposing.iter().any(|s| quick.iter().any(|q| q == s)),
                "{} ({reflection}) is exposed by no quick scene ({exposing:?}); re-run `cargo run --release -- \
                 measure --out docs/`",
                mistake.id,
            );
        }
    }
}

/// `grade --quick` grades the quick scenes and no other; `--quick` with `--scene` is refused.
#[test]
fn grade_quick_grades_the_quick_scenes_only() {
    if !crate::common::have_gpu() {
        return;
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let artifacts = root.join("target/shadecheck/quick-cli");
    let json = std::env::temp_dir().join(format!("shadecheck-quick-{}.json", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_shadecheck"))
        .env("SHADECHECK_CACHE_DIR", crate::common::cache_dir())
        .args(["grade", "examples/submissions/correct-phong/phong.wgsl", "--expect", "phong", "--quick", "--json"])
        .arg(&json)
        .arg("--artifacts")
        .arg(&artifacts)
        .current_dir(&root)
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let graded: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).expect("JSON");
    let _ = std::fs::remove_file(&json);
    let scenes: Vec<&str> = graded["scenes"].as_array().unwrap().iter().map(|s| s["scene"].as_str().unwrap()).collect();
    assert_eq!(scenes, grade::quick::scenes());
    let refused = std::process::Command::new(env!("CARGO_BIN_EXE_shadecheck"))
        .env("SHADECHECK_CACHE_DIR", crate::common::cache_dir())
        .args(["grade", "examples/submissions/correct-phong/phong.wgsl", "--quick", "--scene", "torus"])
        .current_dir(&root)
        .output()
        .expect("the binary runs");
    assert_eq!(refused.status.code(), Some(3), "clap refuses --quick with --scene: a usage error is the tool's (3)");
}
