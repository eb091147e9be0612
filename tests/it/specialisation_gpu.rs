//! The scene-needs analysis on every GPU adapter: the project's shaders specialised for each catalog
//! scene (fewer lights in the loop, no normals, no specular, no attenuation; no depth buffer for a convex
//! mesh) against the same shaders with every skip turned off. Coverage must be identical — the same
//! pixels written — and the colours within the adapter's tolerance: the skipped terms are exactly zero
//! or one, but the driver's compiler may contract what remains differently. Both renders are also held
//! to the reference by `conform` (`tests/it/conformance.rs`).
//!
//! Without an adapter the test prints that it was skipped and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use scene::{ShadingModel, Skip, Specialisation};

#[test]
fn specialised_pipelines_match_the_unspecialised_ones_on_every_adapter() {
    let Some(adapters) = crate::common::adapters() else { return };
    let catalog = scene::builtin_catalog().unwrap();
    for adapter in &adapters {
        let gpu = gpu::Gpu::open(adapter).unwrap();
        let tolerance = grade::tolerance_for(gpu.format()).max_abs;
        let mut exercised = std::collections::BTreeSet::new();
        let mut worst = (0.0f32, String::new());
        for (_, scene) in &catalog {
            let frame = scene.frame().unwrap();
            let spec = frame.specialisation();
            exercised.extend(spec.skips());
            for model in ShadingModel::ALL {
                let (source, path) = match model {
                    ShadingModel::Gouraud => (shaders::GOURAUD_WGSL, shaders::GOURAUD_PATH),
                    ShadingModel::Phong => (shaders::PHONG_WGSL, shaders::PHONG_PATH),
                };
                let lean = gpu.render(&frame, source, path, Some(spec)).unwrap().image;
                let full = gpu.render(&frame, source, path, Some(Specialisation::FULL)).unwrap().image;
                let what = format!("{adapter} {} {model} {:?}", scene.name, spec.skips());
                for (i, (a, b)) in lean.pixels.iter().zip(&full.pixels).enumerate() {
                    assert_eq!(a[3], b[3], "{what}: pixel {i} covered by one render only");
                    let d = (0..3).map(|c| (a[c] - b[c]).abs()).fold(0.0f32, f32::max);
                    assert!(d <= tolerance, "{what}: pixel {i} differs by {d:e} > {tolerance:e}: {a:?} vs {b:?}");
                    if d > worst.0 {
                        worst = (d, what.clone());
                    }
                }
            }
        }
        println!("{adapter}: largest specialised-vs-full difference {:e} ({})", worst.0, worst.1);
        for skip in Skip::ALL.into_iter().filter(|s| *s != Skip::Inverse) {
            assert!(exercised.contains(&skip), "{adapter}: no catalog scene exercises {skip}");
        }
    }
}
