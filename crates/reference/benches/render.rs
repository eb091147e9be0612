//! Reference render times for the benchmark scene: a 64×48 UV sphere (6016 triangles, radius 1 at
//! z = −3, 45° field of view, one directional light, shininess 40), Gouraud and Phong at 256² and
//! 512² on 1 and 2 threads; and the saving of term specialisation (`all_terms` off vs on) on the same
//! sphere with a diffuse-only material, where the specular term can be skipped.
//!
//! Run: `cargo bench -p shadecheck-reference --bench render` (add `-- --quick` for a short run).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use scene::{ShadingModel, Specialisation};
use shadecheck_reference::{render, Options};

#[path = "../tests/it/common.rs"]
mod common;

fn sphere(c: &mut Criterion) {
    let mut group = c.benchmark_group("sphere64x48");
    for size in [256, 512] {
        let frame = common::sphere_frame(size, size, 64, 48);
        for model in ShadingModel::ALL {
            for threads in [1, 2] {
                let options = Options { threads: Some(threads), ..Options::new(model) };
                group.bench_function(format!("{model}/{size}/{threads}t"), |b| {
                    b.iter(|| render(black_box(&frame), &options).unwrap())
                });
            }
        }
    }
    group.finish();
}

fn terms(c: &mut Criterion) {
    let mut group = c.benchmark_group("terms");
    let mut frame = common::sphere_frame(512, 512, 64, 48);
    frame.uniforms.material.specular = [0.0; 3];
    assert!(!frame.specialisation().specular);
    for model in ShadingModel::ALL {
        for all_terms in [false, true] {
            let options = Options {
                force: if all_terms { Specialisation::FULL } else { Specialisation::NONE },
                threads: Some(2),
                ..Options::new(model)
            };
            let name = format!("{model}/512/2t/{}", if all_terms { "all_terms" } else { "specialised" });
            group.bench_function(name, |b| b.iter(|| render(black_box(&frame), &options).unwrap()));
        }
    }
    group.finish();
}

criterion_group!(benches, sphere, terms);
criterion_main!(benches);
