//! `grade --quick` grades on the scenes of `docs/quick-scenes.txt` only: every known mistake, made in
//! each model answer it applies to, must still be caught on one of them with a margin of at least 10×
//! the widest tolerance, on every adapter (the criterion `shadecheck measure` chose them by). Without an
//! adapter the test prints one line and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use std::path::PathBuf;

use grade::{conform, Expected, Perceptual, ShaderPair};
use scene::ShadingModel;

#[test]
fn every_mistake_is_caught_on_the_quick_scenes() {
    let adapters = gpu::adapters();
    if adapters.is_empty() {
        assert!(
            !std::env::var("SHADECHECK_REQUIRE_GPU").is_ok_and(|v| v == "1"),
            "SHADECHECK_REQUIRE_GPU=1 but no adapter"
        );
        println!("GPU test skipped: no wgpu adapter found");
        return;
    }
    let quick = grade::quick::scenes();
    let cases: Vec<golden::Case> =
        golden::builtin_cases().expect("the catalog loads").into_iter().filter(|c| quick.contains(&c.scene)).collect();
    assert_eq!(cases.len(), 2 * quick.len(), "every quick scene is in the catalog, with both models");
    let expected = Expected::prepare(cases, None).expect("the reference renders the quick scenes");
    let widest = grade::F16_TARGET_MAX_ABS.max(grade::F32_TARGET_MAX_ABS);
    let artifacts = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/shadecheck/quick");
    let mut failures = Vec::new();
    for adapter in &adapters {
        let gpu = gpu::Gpu::open(adapter).unwrap_or_else(|e| panic!("{adapter}: cannot open: {e}"));
        for mistake in grade::mistakes::KNOWN {
            for &model in mistake.models {
                let (path, source) = shaders::reference(model);
                let mut pair = ShaderPair::project();
                let wrong = (format!("{path} with {}", mistake.id), mistake.apply(source).expect("it applies"));
                match model {
                    ShadingModel::Gouraud => pair.gouraud = wrong,
                    ShadingModel::Phong => pair.phong = wrong,
                }
                let ours: Vec<Expected> = expected.iter().filter(|e| e.case.model == model).cloned().collect();
                let results = conform(&ours, &gpu, &pair, &artifacts, Perceptual::Never);
                // The best margin over the quick scenes (a NaN image is infinitely wrong).
                let (best, scene) = results
                    .iter()
                    .map(|r| {
                        let c = r.reference.as_ref().expect("compared with the reference");
                        let margin = if c.non_finite > 0 { f32::INFINITY } else { c.max_error() / widest };
                        (if r.verdict.passed() { 0.0 } else { margin }, r.scene.clone())
                    })
                    .max_by(|a, b| a.0.total_cmp(&b.0))
                    .expect("at least one quick scene");
                println!("{} ({model}) on {adapter}: best quick scene {scene}, margin {best:.1}x", mistake.id);
                if best < 10.0 {
                    failures.push(format!(
                        "{adapter}: {} ({model}) is caught on no quick scene ({best:.1}x on {scene})",
                        mistake.id
                    ));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{}\nre-run `cargo run --release -- measure --out docs/` to choose the quick scenes again",
        failures.join("\n")
    );
}

/// `grade --quick` grades the quick scenes and no other; `--quick` with `--scene` is refused.
#[test]
fn grade_quick_grades_the_quick_scenes_only() {
    if gpu::adapters().is_empty() {
        println!("GPU test skipped: no wgpu adapter found");
        return;
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let artifacts = root.join("target/shadecheck/quick-cli");
    let json = std::env::temp_dir().join(format!("shadecheck-quick-{}.json", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_shadecheck"))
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
        .args(["grade", "examples/submissions/correct-phong/phong.wgsl", "--quick", "--scene", "torus"])
        .current_dir(&root)
        .output()
        .expect("the binary runs");
    assert_eq!(refused.status.code(), Some(2), "clap refuses --quick with --scene");
}
