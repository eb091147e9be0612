//! The scene-needs analysis on the CPU: every skip `scene::Specialisation` allows leaves the reference's
//! output bit-identical — image, mask and alternatives — to computing everything, on the whole catalog
//! in both precisions and on generated scenes (random shapes, placements, cameras and light counts).
//! A convex mesh rendered without the depth test covers no sample twice; K = M₃ for a rigid model-view
//! is the f32 matrix the inverse gives.

use glam::DVec3;
use proptest::prelude::*;
use std::cell::{Cell, RefCell};

use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use scene::{Frame, Scene, ShadingModel, Skip, Specialisation};
use shadecheck_reference::{render, Options, Precision, Render};

fn same(a: &Render, b: &Render) -> Result<(), String> {
    let bits = |r: &Render| r.image.pixels.iter().flat_map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
    if bits(a) != bits(b) {
        let i = (0..a.image.pixels.len()).find(|&i| a.image.pixels[i] != b.image.pixels[i]).unwrap_or(0);
        return Err(format!("pixel {i}: {:?} vs {:?}", a.image.pixels[i], b.image.pixels[i]));
    }
    if a.mask.flags != b.mask.flags {
        return Err("masks differ".into());
    }
    let alt = |r: &Render| r.alternatives.iter().map(|(i, c)| (*i, c.map(f32::to_bits))).collect::<Vec<_>>();
    if alt(a) != alt(b) {
        return Err("alternatives differ".into());
    }
    Ok(())
}

/// Renders `frame` with every skip it allows, with all work forced, and with each allowed skip undone
/// alone; all must agree bit for bit. Returns the skips that applied.
fn check(frame: &Frame, model: ShadingModel, precision: Precision, each: bool) -> Result<Vec<Skip>, String> {
    let opts = |force| Options { precision, force, ..Options::new(model) };
    let lean = render(frame, &opts(Specialisation::NONE)).map_err(|e| e.to_string())?;
    let full = render(frame, &opts(Specialisation::FULL)).map_err(|e| e.to_string())?;
    same(&lean, &full).map_err(|e| format!("all skips vs none: {e}"))?;
    let spec = frame.specialisation();
    if !spec.depth_test && lean.stats.fragments != lean.stats.pixels as u64 {
        return Err(format!(
            "no depth test, but {} fragments covered {} pixels",
            lean.stats.fragments, lean.stats.pixels
        ));
    }
    let skips = spec.skips();
    if each {
        for skip in skips.iter().filter(|s| **s != Skip::Inverse) {
            let one = render(frame, &opts(skip.undo(Specialisation::NONE))).map_err(|e| e.to_string())?;
            same(&lean, &one).map_err(|e| format!("{skip} undone alone: {e}"))?;
        }
    }
    Ok(skips)
}

#[test]
fn every_skip_is_bit_identical_on_the_catalog() {
    let catalog = scene::builtin_catalog().unwrap();
    let mut applied = std::collections::BTreeMap::<Skip, Vec<String>>::new();
    for (_, scene) in &catalog {
        let frame = scene.frame().unwrap();
        for model in ShadingModel::ALL {
            for precision in [Precision::F64, Precision::F32] {
                let skips = check(&frame, model, precision, precision == Precision::F64)
                    .unwrap_or_else(|e| panic!("{} {model} {precision:?}: {e}", scene.name));
                if model == ShadingModel::Gouraud && precision == Precision::F64 {
                    for s in skips {
                        applied.entry(s).or_default().push(scene.name.clone());
                    }
                }
            }
        }
        if scene.rigid() {
            // K = M₃ is the exact K; the inverse computes it with rounding. They round to f32s within an
            // ulp (zeros may differ in sign), and on the catalog the renders do not differ at all.
            let inverted = scene.frame_inverting().unwrap();
            let ulps = k_ulps(&frame, &inverted);
            assert!(ulps <= 1, "{}: K = M₃ is {ulps} ulps from the inverse's K", scene.name);
            for model in ShadingModel::ALL {
                let opts = Options::new(model);
                same(&render(&frame, &opts).unwrap(), &render(&inverted, &opts).unwrap())
                    .unwrap_or_else(|e| panic!("{} {model}: K = M₃ vs the inverse: {e}", scene.name));
            }
        }
    }
    for (skip, scenes) in &applied {
        println!("{skip}: {} scenes: {}", scenes.len(), scenes.join(", "));
    }
    // Every skip is exercised by the catalog (the `no-normals` one by ambient-only).
    for skip in Skip::ALL {
        assert!(applied.contains_key(&skip), "no catalog scene exercises {skip}");
    }
}

/// A generated scene: a convex shape or the torus, anywhere in view, 0–2 lights of either kind.
#[derive(Clone, Debug)]
struct Case {
    shape: u8,
    stacks: u32,
    slices: u32,
    axis: [f64; 3],
    degrees: f64,
    scale: [f64; 3],
    eye: [f64; 3],
    lights: Vec<(bool, [f64; 3], [f64; 3])>,
    specular: f64,
}

fn case() -> impl Strategy<Value = Case> {
    let v = || prop::array::uniform3(-1.0f64..1.0);
    let light = (any::<bool>(), v(), prop::array::uniform3(0.0f64..1.0));
    (
        0u8..4,
        2u32..20,
        3u32..24,
        v(),
        -360.0f64..360.0,
        prop_oneof![Just([1.0, 1.0, 1.0]), prop::array::uniform3(0.3f64..1.5)],
        v(),
        prop::collection::vec(light, 0..3),
        prop_oneof![Just(0.0), 0.0f64..1.0],
    )
        .prop_map(|(shape, stacks, slices, axis, degrees, scale, eye, lights, specular)| Case {
            shape,
            stacks,
            slices,
            axis,
            degrees,
            scale,
            eye,
            lights,
            specular,
        })
}

fn t(v: [f64; 3]) -> String {
    format!("[{:e}, {:e}, {:e}]", v[0], v[1], v[2])
}

impl Case {
    fn text(&self) -> String {
        let mesh = match self.shape {
            0 => format!("shape = \"sphere\"\nstacks = {}\nslices = {}", self.stacks, self.slices),
            1 => "shape = \"cube\"\nsize = 1.2".into(),
            2 => format!("shape = \"plane\"\nsize = 1.5\nsubdivisions = {}", self.stacks),
            _ => format!(
                "shape = \"torus\"\nmajor_radius = 0.8\nminor_radius = 0.3\nrings = {}\nsides = {}",
                self.slices,
                self.stacks + 1
            ),
        };
        let mut eye = DVec3::from_array(self.eye);
        if eye.length() < 0.1 {
            eye = DVec3::Z;
        }
        let eye = eye.normalize() * 5.0;
        let axis = if DVec3::from_array(self.axis).length() < 0.1 { [0.0, 1.0, 0.0] } else { self.axis };
        let up = if eye.normalize().y.abs() > 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
        let mut s = format!(
            "format = 1\nname = \"generated\"\nambient = [0.1, 0.1, 0.1]\n\n[image]\nwidth = 40\nheight = 40\n\n\
             [camera]\neye = {}\ntarget = [0, 0, 0]\nup = {}\nfov_y_degrees = 40\nnear = 2\nfar = 8\n\n[mesh]\n{mesh}\n\n\
             [model]\nrotate_axis = {}\nrotate_degrees = {:e}\nscale = {}\n\n",
            t(eye.to_array()),
            t(up),
            t(axis),
            self.degrees,
            t(self.scale),
        );
        for (positional, at, colour) in &self.lights {
            let at = DVec3::from_array(*at);
            if *positional {
                s += &format!(
                    "[[lights]]\nkind = \"positional\"\nposition = {}\n",
                    t((at * 3.0 + DVec3::Z * 0.5).to_array())
                );
                s += "attenuation = [1, 0.1, 0.02]\n";
            } else {
                let d = if at.length() < 0.1 { DVec3::NEG_Z } else { at };
                s += &format!("[[lights]]\nkind = \"directional\"\ndirection = {}\n", t(d.to_array()));
            }
            s += &format!("diffuse = {}\nspecular = {}\n\n", t(*colour), t(*colour));
        }
        let sp = self.specular;
        s += &format!(
            "[material]\nambient = [1, 1, 1]\ndiffuse = [0.3, 0.6, 0.9]\nspecular = [{sp:e}, {sp:e}, {sp:e}]\nshininess = 20\n"
        );
        s
    }
}

fn runner(cases: u32) -> TestRunner {
    TestRunner::new_with_rng(
        Config { cases, failure_persistence: None, ..Config::default() },
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    )
}

#[test]
fn every_skip_is_bit_identical_on_generated_scenes() {
    let counts = RefCell::new(std::collections::BTreeMap::<Skip, usize>::new());
    runner(96)
        .run(&case(), |c| {
            let scene = Scene::parse(&c.text(), "generated.toml").map_err(|e| TestCaseError::fail(e.to_string()))?;
            let frame = scene.frame().map_err(|e| TestCaseError::fail(e.to_string()))?;
            for model in ShadingModel::ALL {
                let skips = check(&frame, model, Precision::F64, false)
                    .map_err(|e| TestCaseError::fail(format!("{model}: {e}\n{}", c.text())))?;
                if model == ShadingModel::Phong {
                    for s in skips {
                        *counts.borrow_mut().entry(s).or_default() += 1;
                    }
                }
            }
            Ok(())
        })
        .unwrap();
    let counts = counts.into_inner();
    println!("skips applied over 96 generated scenes: {counts:?}");
    for skip in [Skip::Normals, Skip::Specular, Skip::Attenuation, Skip::DepthTest, Skip::Inverse] {
        assert!(counts.get(&skip).copied().unwrap_or(0) > 0, "the generator never exercises {skip}");
    }
}

/// The largest distance, in f32 ulps, between the entries of two frames' K (+0 and −0 are 0 apart).
fn k_ulps(a: &Frame, b: &Frame) -> u32 {
    let key = |x: f32| if x.to_bits() >> 31 == 1 { -(x.abs().to_bits() as i64) } else { x.to_bits() as i64 };
    let (ka, kb) = (a.uniforms.transforms.normal_matrix, b.uniforms.transforms.normal_matrix);
    ka.as_flattened()
        .iter()
        .zip(kb.as_flattened())
        .map(|(x, y)| (key(*x) - key(*y)).unsigned_abs() as u32)
        .max()
        .unwrap()
}

/// K = M₃ for a rigid model-view against the inverse transpose, over random rotations and cameras. The
/// f64 inverse of an orthonormal matrix differs from it by a few 1e-16, so the two round to different
/// f32s only where an entry lies within that of an f32 rounding boundary (about 1e-8 per entry), and
/// then by one ulp. Measured (fixed seed): 1 of 2000 frames has such an entry; the rest are identical up
/// to the sign of zero entries.
#[test]
fn rigid_k_is_the_inverse_transpose_in_f32() {
    let mismatches = Cell::new(0);
    runner(2000)
        .run(
            &(prop::array::uniform3(-1.0f64..1.0), -360.0f64..360.0, prop::array::uniform3(-1.0f64..1.0)),
            |(axis, degrees, eye)| {
                let c = Case {
                    shape: 1,
                    stacks: 2,
                    slices: 3,
                    axis,
                    degrees,
                    scale: [1.0; 3],
                    eye,
                    lights: Vec::new(),
                    specular: 0.0,
                };
                let scene = Scene::parse(&c.text(), "rigid.toml").map_err(|e| TestCaseError::fail(e.to_string()))?;
                assert!(scene.rigid());
                let (a, b) = (scene.frame().unwrap(), scene.frame_inverting().unwrap());
                if a.uniforms.transforms.normal_matrix != b.uniforms.transforms.normal_matrix {
                    mismatches.set(mismatches.get() + 1);
                }
                prop_assert!(!a.specialisation().inverse);
                Ok(())
            },
        )
        .unwrap();
    let mismatches = mismatches.get();
    println!("K = M₃ one ulp from the inverse's K on {mismatches} of 2000 rigid frames, equal on the rest");
    assert!(mismatches <= 4, "{mismatches} of 2000: far more often than rounding-boundary coincidences explain");
}
