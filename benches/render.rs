//! Render time: the CPU reference over the catalog at 256² and 512², and for one scene the GPU (draw +
//! readback, pipeline warm) on every adapter next to the CPU reference in the same run; plus what
//! skipping unneeded terms (override specialisation / `Terms`) saves on both sides.
//!
//! `cargo bench --bench render` (add `-- reference/` or `-- gpu/` to pick a group).

use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use reference::Options;
use scene::{Frame, Specialisation};

fn catalog() -> Vec<golden::Case> {
    golden::catalog_cases(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")).expect("the catalog loads")
}

fn resized(frame: &Frame, side: u32) -> Frame {
    // Every catalog image is square, so the projection's aspect stays right.
    Frame { width: side, height: side, ..frame.clone() }
}

fn reference_catalog(c: &mut Criterion) {
    let mut group = c.benchmark_group("reference");
    group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(1));
    for case in catalog() {
        for side in [256, 512] {
            let frame = resized(&case.frame, side);
            let options = Options::new(case.model);
            group.bench_with_input(BenchmarkId::new(case.stem(), side), &frame, |b, f| {
                b.iter(|| reference::render(f, &options).unwrap())
            });
        }
    }
    group.finish();
}

/// The scene the GPU/CPU comparison and the specialisation study use: a 64×48 sphere, one light.
const ONE_SCENE: &str = "tessellation-fine";

fn gpu_vs_cpu(c: &mut Criterion) {
    let cases: Vec<golden::Case> = catalog().into_iter().filter(|c| c.scene == ONE_SCENE).collect();
    let mut group = c.benchmark_group("gpu");
    group.sample_size(20).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    let gpus: Vec<std::sync::Arc<gpu::Gpu>> = gpu::adapters().iter().filter_map(|a| gpu::Gpu::open(a).ok()).collect();
    if gpus.is_empty() {
        eprintln!("gpu benchmarks skipped: no adapter");
    }
    for case in &cases {
        for side in [256, 512] {
            let frame = resized(&case.frame, side);
            let id = |what: &str| BenchmarkId::new(format!("{}/{what}", case.stem()), side);
            for all_terms in [false, true] {
                let options = Options {
                    force: if all_terms { Specialisation::FULL } else { Specialisation::NONE },
                    ..Options::new(case.model)
                };
                let what = if all_terms { "cpu-reference-all-terms" } else { "cpu-reference" };
                group.bench_function(id(what), |b| b.iter(|| reference::render(&frame, &options).unwrap()));
            }
            for g in &gpus {
                let (path, source) = shaders::model_answer(case.model);
                for specialise in [true, false] {
                    let spec = specialise.then(|| frame.specialisation());
                    g.render(&frame, source, path, spec).expect("warm-up render"); // pipeline built outside the timing
                    let what = format!(
                        "{}-{}{}",
                        g.adapter().backend,
                        g.format().name(),
                        if specialise { "" } else { "-unspecialised" }
                    );
                    group.bench_function(id(&what), |b| b.iter(|| g.render(&frame, source, path, spec).unwrap()));
                }
            }
        }
    }
    group.finish();
}

/// Time against error: the reference's shading in f64 (the oracle) and in f32 (what a GPU computes),
/// for the scene where f32 errs most (`tests/it/stability.rs` prints that error).
fn precision(c: &mut Criterion) {
    let mut group = c.benchmark_group("precision");
    group.sample_size(20).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(1));
    for case in catalog().into_iter().filter(|c| c.scene == "high-shininess" || c.scene == ONE_SCENE) {
        let frame = resized(&case.frame, 512);
        for precision in [reference::Precision::F64, reference::Precision::F32] {
            let options = Options { precision, ..Options::new(case.model) };
            group.bench_function(BenchmarkId::new(case.stem(), format!("{precision:?}")), |b| {
                b.iter(|| reference::render(&frame, &options).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, reference_catalog, gpu_vs_cpu, precision);
criterion_main!(benches);
