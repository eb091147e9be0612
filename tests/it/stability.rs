//! Numerical stability of the reference, stress-tested on catalog scenes:
//! - scaling the whole eye space by a power of two (2⁻⁷⁰ … 2⁷⁰, where a naive f32 length overflows or goes subnormal) changes no bit of the image, in f64 and
//!   in f32 shading, because every normalization divides by the largest component first;
//! - an f32 instantiation of the same formulas stays well inside the f32-target tolerance of the real
//!   GPUs, so the tolerance admits every honest f32 implementation.

use std::path::Path;

use reference::{Options, Precision};
use scene::{Frame, Scene, ShadingModel};

fn frame(scene: &str) -> Frame {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{scene}.toml"));
    Scene::load(&path).unwrap().frame().unwrap()
}

/// The same picture with eye space scaled by `s`: M' = S·M, P' = P·S⁻¹, K' = K/s (S = diag(s, s, s, 1)).
/// Only valid for scenes lit by directional lights (positional attenuation depends on distance).
fn scaled(frame: &Frame, s: f32) -> Frame {
    let mut f = frame.clone();
    let t = &mut f.uniforms.transforms;
    for column in t.model_view.iter_mut() {
        for v in column.iter_mut().take(3) {
            *v *= s;
        }
    }
    for column in t.projection.iter_mut().take(3) {
        for v in column.iter_mut() {
            *v /= s;
        }
    }
    for column in t.normal_matrix.iter_mut() {
        for v in column.iter_mut() {
            *v /= s;
        }
    }
    f
}

#[test]
fn power_of_two_rescaling_of_eye_space_changes_no_bit() {
    for scene in ["directional-one", "non-uniform-scale", "low-shininess"] {
        let base = frame(scene);
        assert!(base.uniforms.lighting.lights[..base.uniforms.lighting.count as usize]
            .iter()
            .all(|l| l.position[3] == 0.0));
        for model in ShadingModel::ALL {
            for precision in [Precision::F64, Precision::F32] {
                let options = Options { precision, ..Options::new(model) };
                let expected = reference::render(&base, &options).unwrap();
                for exponent in [-70, -40, -12, 12, 40, 70] {
                    let s = 2f32.powi(exponent);
                    let got = reference::render(&scaled(&base, s), &options).unwrap();
                    assert!(
                        got.image == expected.image && got.mask == expected.mask,
                        "{scene} {model} {precision:?}: eye space scaled by 2^{exponent} changed the image"
                    );
                }
            }
        }
    }
}

#[test]
fn f32_shading_stays_inside_the_f32_target_tolerance() {
    let cases = golden::catalog_cases(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")).unwrap();
    let mut worst = (0.0f32, String::new());
    for case in &cases {
        let r64 = reference::render(&case.frame, &Options::new(case.model)).unwrap();
        let r32 =
            reference::render(&case.frame, &Options { precision: Precision::F32, ..Options::new(case.model) }).unwrap();
        let d = r64
            .image
            .pixels
            .iter()
            .zip(&r32.image.pixels)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
            .fold(0.0, f32::max);
        if d > worst.0 {
            worst = (d, case.stem());
        }
    }
    println!("max |f32 − f64| shading over the catalog: {:.3e} ({})", worst.0, worst.1);
    assert!(
        worst.0 < grade::F32_TARGET_MAX_ABS / 2.0,
        "f32 shading differs from f64 by {:.3e} on {}: the f32-target tolerance would be too tight for an honest f32 shader",
        worst.0,
        worst.1
    );
}
