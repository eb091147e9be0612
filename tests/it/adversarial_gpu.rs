//! The adversarial scenes on every adapter: a sweep of eye-space distances (4 … 3000 object sizes,
//! narrow fields of view), lights from far to 10⁻² above the surface, shininess up to 2000, plus a huge
//! world translation that the camera follows, an extreme non-uniform scale and a needle mesh. The
//! project's shaders render each; every case either conforms (within the adapter's tolerance of the
//! reference, under its mask) or is flagged ill-conditioned by `reference::conditioning` against that
//! tolerance — f32 on a GPU may legitimately lose accuracy there, and a report should say so rather
//! than fail at random. Scenes the estimate calls well-conditioned must conform.
//!
//! Without an adapter the test prints that it was skipped and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use std::path::{Path, PathBuf};

use grade::{conform, Expected, FlipPolicy, ShaderPair};
use scene::{MeshSource, Scene, ShadingModel};

use crate::common::{adapters, root};

/// What one generated scene varies.
struct Params {
    name: String,
    /// Eye distance of the object's centre, in object radii (the field of view keeps it filling the image).
    view_distance: f64,
    /// None: directional; Some((height above the surface, attenuation)).
    light: Option<(f64, [f64; 3])>,
    shininess: f64,
    scale: [f64; 3],
    /// World translation of the model; the camera follows it.
    translate: [f64; 3],
    mesh: &'static str,
}

fn v(x: [f64; 3]) -> String {
    format!("[{:e}, {:e}, {:e}]", x[0], x[1], x[2])
}

impl Params {
    fn text(&self) -> String {
        let extent = self.scale.iter().fold(0.0f64, |a, s| a.max(s.abs()));
        let d = self.view_distance * extent;
        let [tx, ty, tz] = self.translate;
        let fov = 2.0 * (1.1 * extent / d).atan().to_degrees();
        let light = match self.light {
            None => "kind = \"directional\"\ndirection = [-0.4, -0.5, -1]".to_string(),
            // Above the point of the unit sphere (or plane) facing (0, 0.6, 0.8), scaled like the model.
            Some((h, k)) => {
                let at = [0.0, 0.6 * (1.0 + h) * self.scale[1] + ty, 0.8 * (1.0 + h) * self.scale[2] + tz];
                format!("kind = \"positional\"\nposition = {}\nattenuation = {}", v([tx, at[1], at[2]]), v(k))
            }
        };
        format!(
            "format = 1\nname = \"{}\"\nambient = [0.05, 0.05, 0.05]\n[image]\nwidth = 32\nheight = 32\n[camera]\n\
             eye = {}\ntarget = {}\nfov_y_degrees = {fov:e}\nnear = {:e}\nfar = {:e}\n[mesh]\n{}\n[model]\n\
             translate = {}\nrotate_axis = [1, 1, 0]\nrotate_degrees = 30\nscale = {}\n[[lights]]\n{light}\n\
             diffuse = [0.7, 0.6, 0.5]\nspecular = [0.5, 0.5, 0.5]\n[material]\nambient = [1, 1, 1]\n\
             diffuse = [0.8, 0.7, 0.6]\nspecular = [0.6, 0.6, 0.6]\nshininess = {:e}\n",
            self.name,
            v([tx, ty, tz + d]),
            v(self.translate),
            d - 1.5 * extent,
            d + 1.5 * extent,
            self.mesh,
            v(self.translate),
            v(self.scale),
            self.shininess,
        )
    }
}

const SPHERE: &str = "shape = \"sphere\"\nstacks = 12\nslices = 16";
/// A needle 20 times as long as it is wide, its tip at x = −1.
const NEEDLE_OBJ: &str = "v -1 0 0\nv 1 -0.1 0\nv 1 0.1 0\nv 0.5 0 0.1\nf 1 2 3\nf 1 3 4\nf 1 4 2\n";

fn scenes() -> Vec<Params> {
    let base = |name: String| Params {
        name,
        view_distance: 4.0,
        light: None,
        shininess: 20.0,
        scale: [1.0; 3],
        translate: [0.0; 3],
        mesh: SPHERE,
    };
    let mut list = Vec::new();
    for (i, distance) in [4.0, 30.0, 300.0, 3000.0].into_iter().enumerate() {
        for (j, light) in [None, Some((1.0, [0.0, 1.0, 0.0])), Some((1e-2, [0.2, 1.0, 0.0]))].into_iter().enumerate() {
            for (k, shininess) in [20.0, 2000.0].into_iter().enumerate() {
                list.push(Params { view_distance: distance, light, shininess, ..base(format!("sweep-{i}{j}{k}")) });
            }
        }
    }
    list.push(Params {
        translate: [3e6, -1e6, 2e6],
        light: Some((1.0, [1.0, 0.1, 0.0])),
        ..base("world-translation-followed".into())
    });
    list.push(Params { scale: [1e-2, 1e2, 1e2], view_distance: 3.0, ..base("scale-1e-2-to-1e2".into()) });
    list.push(Params { mesh: "obj = \"needle.obj\"\nnormals = \"unweighted\"", ..base("needle".into()) });
    list
}

#[test]
fn the_reference_tests_use_the_f32_target_tolerance() {
    // crates/reference/tests/it/adversarial.rs checks its conditioning predictions against this value
    // under its own name (the reference cannot depend on grade).
    assert_eq!(grade::F32_TARGET_MAX_ABS, 1e-4);
}

#[test]
fn adversarial_scenes_conform_or_are_flagged_ill_conditioned_on_every_adapter() {
    let Some(adapters) = adapters() else { return };
    let lookup = |path: &Path| -> Option<&str> { path.ends_with("needle.obj").then_some(NEEDLE_OBJ) };
    let mut cases = Vec::new();
    for p in scenes() {
        let scene = Scene::parse_with_meshes(&p.text(), format!("{}.toml", p.name), MeshSource::Memory(&lookup))
            .unwrap_or_else(|e| panic!("{}: {e}\n{}", p.name, p.text()));
        let frame = scene.frame().unwrap();
        for model in ShadingModel::ALL {
            cases.push(golden::Case {
                scene: p.name.clone(),
                scene_path: PathBuf::from(format!("{}.toml", p.name)),
                model,
                frame: frame.clone(),
            });
        }
    }
    let expected = Expected::prepare(cases, None, scene::ReflectionModel::Phong)
        .expect("the reference renders every adversarial scene");
    let artifacts = root().join("target").join("shadecheck").join("adversarial");
    let (mut flagged, mut failures, mut well) = (0, Vec::new(), 0);
    for adapter in &adapters {
        let gpu = gpu::Gpu::open(adapter).unwrap_or_else(|e| panic!("{adapter}: cannot open: {e}"));
        let tolerance = grade::tolerance_for(gpu.format());
        let results = conform(&expected, &gpu, &ShaderPair::project(), Some(&artifacts), FlipPolicy::Never);
        for (e, r) in expected.iter().zip(&results) {
            let c = reference::conditioning(&e.case.frame, tolerance.max_abs);
            let error = r.reference.as_ref().map_or(f32::NAN, |c| c.max_error());
            let cause = c.causes.first().map_or(String::new(), |c| format!(": {c}"));
            assert!(e.expected.reference.stats.pixels > 0, "{} {} draws nothing", r.scene, r.model);
            println!(
                "{} {} ({} px) on {adapter}: {} max error {error:.2e} (tolerance {:.0e}); estimate {:.2e}, {:.1e} px, {}{cause}",
                r.scene,
                r.model,
                e.expected.reference.stats.pixels,
                r.verdict.label(),
                tolerance.max_abs,
                c.estimated_colour_error,
                c.estimated_position_error_px,
                if c.ill_conditioned { "ILL-CONDITIONED" } else { "well-conditioned" },
            );
            // conform says so on a failing row itself (and only on a failing one).
            assert_eq!(
                r.ill_conditioned.is_some(),
                c.ill_conditioned && !r.verdict.passed(),
                "{} {} on {adapter}: the row's ill-conditioned note",
                r.scene,
                r.model
            );
            if c.ill_conditioned {
                flagged += 1;
            } else {
                well += 1;
                if !r.verdict.passed() {
                    failures.push(format!("{} {} on {adapter}: {:?}", r.scene, r.model, r.verdict));
                }
            }
        }
    }
    println!("{well} well-conditioned cases, {flagged} flagged ill-conditioned");
    assert!(failures.is_empty(), "well-conditioned scenes failed:\n{}", failures.join("\n"));
    assert!(flagged > 0 && well > 0, "the sweep should cover both sides");
}
