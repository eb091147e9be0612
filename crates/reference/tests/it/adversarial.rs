//! Whole scenes built to be numerically hostile, through the real path: scene text → validation →
//! `Frame` → reference render, in f64 and in the f32 shading of the precision study. Generated: vectors
//! and world translations up to 1e30, eye-space distances up to 10⁴ times the object (narrow fields of
//! view), non-uniform scales 10⁻⁴ … 10⁴ per axis, needle and near-zero-area OBJ triangles, positional
//! lights 10⁻⁶ … 10¹² object sizes from the surface, all kinds of attenuation, shininess 1 … 10⁴.
//!
//! Required of every case:
//! - a scene that validation rejects is rejected with one of the documented kinds (the scene crate's
//!   placement and range checks), never a panic;
//! - a scene it accepts renders without error, every pixel finite (no NaN, no ∞) in both precisions;
//! - unless `reference::conditioning` flags it as ill-conditioned for f32 (against the f32-target
//!   tolerance), the f32 shading stays within that tolerance of the f64 reference outside the mask:
//!   the conditioning estimate is checked against an actual f32 evaluation on every case.
//!
//! Invalid inputs each have a test below with their documented result. `cargo test -p
//! shadecheck-reference --test adversarial -- --ignored` runs the heavy configuration (10 000 scenes from
//! fresh random seeds; the plain run uses a fixed seed, see [`run`]).

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use glam::DVec3;
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, RngSeed, TestCaseError, TestRunner};
use scene::{ErrorKind, Frame, MeshSource, ModelTransform, Scene, ShadingModel};
use shadecheck_reference::{conditioning, render, Cause, Options, Precision, RenderError};

/// `grade::F32_TARGET_MAX_ABS` (this crate cannot depend on grade; `tests/it/adversarial_gpu.rs` at the
/// workspace root checks that the two agree).
const F32_TARGET_MAX_ABS: f32 = 1e-4;

const CASES: u32 = 48;
const HEAVY_CASES: u32 = 10_000;

/// The generated mesh: a built-in shape, or an OBJ (in memory) of one hostile triangle pair.
#[derive(Clone, Debug)]
enum MeshKind {
    Sphere,
    Cube,
    Plane,
    /// A needle: a triangle 10^−k as wide as it is long, and its back to close a fan.
    Needle(i32),
    /// A quad whose far corner is within 10^−k of the diagonal: two nearly flat triangles.
    Sliver(i32),
}

#[derive(Clone, Debug)]
struct LightSpec {
    /// Directional (travelling along `dir`) or positional at the surface point along `dir`, `height`
    /// object units above it (10^−6 … 10¹², or 0: on the surface).
    positional: bool,
    dir: DVec3,
    height: f64,
    attenuation: [f64; 3],
    diffuse: [f64; 3],
    specular: [f64; 3],
}

#[derive(Clone, Debug)]
struct Spec {
    mesh: MeshKind,
    scale: [f64; 3],
    rotate_axis: DVec3,
    rotate_degrees: f64,
    translate: DVec3,
    /// From the object's centre, in units of its extent: 2.5 … 2.5·10⁴ (a narrow field of view keeps it
    /// filling the image, so eye-space translation grows against the object's size).
    view_distance: f64,
    view_dir: DVec3,
    lights: Vec<LightSpec>,
    material: [[f64; 3]; 3],
    shininess: f64,
    ambient: [f64; 3],
}

fn t(v: impl IntoIterator<Item = f64>) -> String {
    let items: Vec<String> = v.into_iter().map(|x| format!("{x:e}")).collect();
    format!("[{}]", items.join(", "))
}

impl MeshKind {
    fn obj(&self) -> Option<String> {
        let (v, f) = match *self {
            MeshKind::Needle(k) => {
                let w = 10f64.powi(-k);
                (vec![[-1.0, 0.0, 0.0], [1.0, -w, 0.0], [1.0, w, 0.0], [0.0, 0.0, -w]], "f 1 2 3\nf 1 3 4\nf 1 4 2\n")
            }
            MeshKind::Sliver(k) => {
                let h = 10f64.powi(-k);
                (vec![[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-h, h, 0.0]], "f 1 2 3\nf 1 3 4\n")
            }
            _ => return None,
        };
        let vs: Vec<String> = v.iter().map(|p| format!("v {:e} {:e} {:e}", p[0], p[1], p[2])).collect();
        Some(format!("{}\n{f}", vs.join("\n")))
    }

    fn toml(&self) -> &'static str {
        match self {
            MeshKind::Sphere => "shape = \"sphere\"\nstacks = 8\nslices = 12",
            MeshKind::Cube => "shape = \"cube\"",
            MeshKind::Plane => "shape = \"plane\"\nsubdivisions = 2",
            MeshKind::Needle(_) | MeshKind::Sliver(_) => "obj = \"mesh.obj\"\nnormals = \"unweighted\"",
        }
    }

    /// A point on the surface, roughly along `dir`, and the outward normal there (object space).
    fn surface(&self, dir: DVec3) -> (DVec3, DVec3) {
        match self {
            MeshKind::Sphere => (dir, dir),
            MeshKind::Cube => {
                let m = dir.abs().max_element();
                let axis = if dir.x.abs() == m {
                    DVec3::X
                } else if dir.y.abs() == m {
                    DVec3::Y
                } else {
                    DVec3::Z
                };
                (dir / m, axis * dir.dot(axis).signum())
            }
            MeshKind::Plane => (DVec3::new(dir.x, 0.0, dir.z), DVec3::Y),
            MeshKind::Needle(_) | MeshKind::Sliver(_) => (DVec3::new(dir.x, dir.y * 0.5, 0.0), DVec3::Z),
        }
    }

    /// The largest distance of a vertex from the object-space origin.
    fn radius(&self) -> f64 {
        match self {
            MeshKind::Cube => 3f64.sqrt(),
            MeshKind::Plane | MeshKind::Sliver(_) => 2f64.sqrt(),
            _ => 1.0,
        }
    }
}

impl Spec {
    fn model(&self) -> ModelTransform {
        ModelTransform {
            translate: self.translate,
            rotate_axis: self.rotate_axis,
            rotate_degrees: self.rotate_degrees,
            scale: DVec3::from_array(self.scale),
        }
    }

    fn text(&self) -> String {
        let model = self.model().matrix();
        let extent = self.mesh.radius() * self.scale.iter().fold(0.0f64, |a, s| a.max(s.abs()));
        let distance = extent * self.view_distance;
        let eye = self.translate + self.view_dir * distance;
        let up = if self.view_dir.y.abs() > 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
        let fov = 2.0 * (1.1 * extent / distance).atan().to_degrees();
        let (near, far) = (distance - 1.2 * extent, distance + 1.2 * extent);
        let mut s = format!(
            "format = 1\nname = \"adversarial\"\nambient = {}\n\n[image]\nwidth = 32\nheight = 32\n\n[camera]\n\
             eye = {}\ntarget = {}\nup = {}\nfov_y_degrees = {fov:e}\nnear = {near:e}\nfar = {far:e}\n\n[mesh]\n{}\n\n\
             [model]\ntranslate = {}\nrotate_axis = {}\nrotate_degrees = {:e}\nscale = {}\n\n",
            t(self.ambient),
            t(eye.to_array()),
            t(self.translate.to_array()),
            t(up),
            self.mesh.toml(),
            t(self.translate.to_array()),
            t(self.rotate_axis.to_array()),
            self.rotate_degrees,
            t(self.scale),
        );
        for l in &self.lights {
            s += "[[lights]]\n";
            if l.positional {
                let (at, normal) = self.mesh.surface(l.dir);
                let position = model.transform_point3(at + normal * l.height);
                s += &format!("kind = \"positional\"\nposition = {}\n", t(position.to_array()));
            } else {
                s += &format!("kind = \"directional\"\ndirection = {}\n", t(l.dir.to_array()));
            }
            s += &format!(
                "diffuse = {}\nspecular = {}\nattenuation = {}\n\n",
                t(l.diffuse),
                t(l.specular),
                t(l.attenuation)
            );
        }
        let [a, d, sp] = self.material;
        s += &format!(
            "[material]\nambient = {}\ndiffuse = {}\nspecular = {}\nshininess = {:e}\n",
            t(a),
            t(d),
            t(sp),
            self.shininess
        );
        s
    }

    fn parse(&self) -> Result<Scene, scene::SceneError> {
        let obj = self.mesh.obj();
        let lookup = |path: &Path| -> Option<&str> {
            (path.file_name().is_some_and(|n| n == "mesh.obj")).then_some(obj.as_deref()).flatten()
        };
        Scene::parse_with_meshes(&self.text(), "adversarial.toml", MeshSource::Memory(&lookup))
    }
}

fn pow10(range: std::ops::RangeInclusive<f64>) -> impl Strategy<Value = f64> {
    range.prop_map(|e| 10f64.powf(e))
}

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not tiny", |(x, y, z)| x * x + y * y + z * z > 1e-2)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

fn colour() -> impl Strategy<Value = [f64; 3]> {
    [0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64]
}

fn light() -> impl Strategy<Value = LightSpec> {
    let attenuation = prop_oneof![
        Just([1.0, 0.0, 0.0]),
        Just([0.0, 1.0, 0.0]),
        Just([0.0, 0.0, 1.0]),
        [0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64].prop_map(|[a, b, c]| [a + 1e-3, b, c]),
    ];
    let height = prop_oneof![Just(0.0), pow10(-6.0..=0.0), pow10(0.0..=12.0)];
    (any::<bool>(), unit(), height, attenuation, colour(), colour()).prop_map(
        |(positional, dir, height, attenuation, diffuse, specular)| LightSpec {
            positional,
            dir,
            height,
            attenuation,
            diffuse,
            specular,
        },
    )
}

fn spec() -> impl Strategy<Value = Spec> {
    let mesh = prop_oneof![
        Just(MeshKind::Sphere),
        Just(MeshKind::Cube),
        Just(MeshKind::Plane),
        (2i32..=9).prop_map(MeshKind::Needle),
        (2i32..=9).prop_map(MeshKind::Sliver),
    ];
    let scale = prop_oneof![
        pow10(-4.0..=4.0).prop_map(|s| [s; 3]),
        [pow10(-4.0..=4.0), pow10(-4.0..=4.0), pow10(-4.0..=4.0)],
        [pow10(-1.0..=1.0), pow10(-1.0..=1.0), pow10(-1.0..=1.0)],
    ];
    let translate = prop_oneof![Just(0.0), pow10(0.0..=7.0), pow10(7.0..=30.0)];
    (
        (mesh, scale, unit(), -180.0..180.0f64, translate, unit()),
        (pow10(0.4..=4.4), unit(), prop::collection::vec(light(), 1..=3)),
        ([colour(), colour(), colour()], prop_oneof![pow10(0.0..=4.0), 1.0..50.0f64], colour()),
    )
        .prop_map(
            |(
                (mesh, scale, rotate_axis, rotate_degrees, t, dir),
                (view_distance, view_dir, lights),
                (material, shininess, ambient),
            )| Spec {
                mesh,
                scale,
                rotate_axis,
                rotate_degrees,
                translate: dir * t,
                view_distance,
                view_dir,
                lights,
                material,
                shininess,
                ambient,
            },
        )
}

/// The kinds of error validation may answer a generated scene with: placement and range problems that
/// the generator provokes on purpose (a view too narrow for f32, a scale flatter than
/// `scene::MIN_SCALE_RATIO`, a light too far for f32 squares, a needle whose normals cancel, a camera
/// whose eye and target coincide once a translation of 1e30 swallows their distance).
fn expected_rejection(kind: &ErrorKind) -> bool {
    matches!(
        kind,
        ErrorKind::Placement { .. }
            | ErrorKind::OutsideDepthRange { .. }
            | ErrorKind::OutsideGuardBand { .. }
            | ErrorKind::OutsideF32 { .. }
            | ErrorKind::SingularModel { .. }
            | ErrorKind::DegenerateNormal { .. }
            | ErrorKind::OutOfRange { .. }
            | ErrorKind::Camera { .. }
    )
}

/// Largest |a − b| over the pixels `mask` does not exempt.
fn max_unmasked_difference(a: &shadecheck_reference::Render, b: &shadecheck_reference::Render) -> f32 {
    let mut worst = 0.0f32;
    for (i, (p, q)) in a.image.pixels.iter().zip(&b.image.pixels).enumerate() {
        if a.mask.flags[i] == 0 {
            for c in 0..4 {
                worst = worst.max((p[c] - q[c]).abs());
            }
        }
    }
    worst
}

#[derive(Default)]
struct Tally {
    rejected: AtomicUsize,
    accepted: AtomicUsize,
    flagged: AtomicUsize,
}

fn check_case(spec: &Spec, tally: &Tally) -> Result<(), TestCaseError> {
    let scene = match spec.parse() {
        Err(e) => {
            prop_assert!(expected_rejection(&e.kind), "unexpected rejection: {e}\n{}", spec.text());
            tally.rejected.fetch_add(1, Ordering::Relaxed);
            return Ok(());
        }
        Ok(scene) => scene,
    };
    tally.accepted.fetch_add(1, Ordering::Relaxed);
    let frame = scene.frame().expect("a parsed scene resolves");
    let conditioned = conditioning(&frame, F32_TARGET_MAX_ABS);
    if conditioned.ill_conditioned {
        tally.flagged.fetch_add(1, Ordering::Relaxed);
    }
    for model in ShadingModel::ALL {
        let r64 = render(&frame, &Options::new(model));
        let r64 = r64.map_err(|e| TestCaseError::fail(format!("{model}: {e}\n{}", spec.text())))?;
        let r32 = render(&frame, &Options { precision: Precision::F32, ..Options::new(model) })
            .map_err(|e| TestCaseError::fail(format!("{model} f32: {e}")))?;
        for (name, r) in [("f64", &r64), ("f32", &r32)] {
            let bad = r.image.pixels.iter().position(|p| !p.iter().all(|c| c.is_finite()));
            prop_assert!(bad.is_none(), "{model} {name}: pixel {:?} is not finite\n{}", bad, spec.text());
        }
        let d = max_unmasked_difference(&r64, &r32);
        prop_assert!(
            conditioned.ill_conditioned || d <= F32_TARGET_MAX_ABS,
            "{model}: f32 shading differs by {d:e} outside the mask, but the frame is not flagged ill-conditioned \
             ({conditioned:?})\n{}",
            spec.text()
        );
    }
    Ok(())
}

/// `seed`: the `cargo test` run is fixed (the conditioning estimate is a heuristic that a random new
/// scene could still outwit, and CI must not fail at random); the heavy run explores fresh seeds, and
/// whatever it finds is kept in `adversarial.proptest-regressions`, which every run replays first.
fn run(cases: u32, seed: RngSeed) {
    let tally = Tally::default();
    let config = Config {
        cases,
        source_file: Some(file!()),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        rng_seed: seed,
        ..Config::default()
    };
    if let Err(e) = TestRunner::new(config).run(&spec(), |s| check_case(&s, &tally)) {
        panic!("{e}");
    }
    let (rejected, accepted, flagged) =
        (tally.rejected.into_inner(), tally.accepted.into_inner(), tally.flagged.into_inner());
    println!("{accepted} scenes accepted ({flagged} flagged ill-conditioned), {rejected} rejected by validation");
    assert!(accepted * 4 >= cases as usize, "only {accepted} of {cases} generated scenes were valid");
}

#[test]
fn adversarial_scenes_render_finite_and_f32_error_is_predicted() {
    run(CASES, RngSeed::Fixed(7));
}

#[test]
#[ignore = "the heavy configuration: 10 000 scenes (about 30 s)"]
fn heavy_adversarial_scenes() {
    run(HEAVY_CASES, RngSeed::Random);
}

// ---------------------------------------------------------------------------------------------------
// Invalid inputs and their documented results.

fn base() -> Spec {
    Spec {
        mesh: MeshKind::Sphere,
        scale: [1.0; 3],
        rotate_axis: DVec3::Y,
        rotate_degrees: 0.0,
        translate: DVec3::ZERO,
        view_distance: 4.0,
        view_dir: DVec3::Z,
        lights: vec![LightSpec {
            positional: true,
            dir: DVec3::new(0.0, 0.6, 0.8),
            height: 1.0,
            attenuation: [0.0, 1.0, 0.0],
            diffuse: [0.8; 3],
            specular: [0.5; 3],
        }],
        material: [[0.1; 3], [0.7, 0.6, 0.5], [0.5; 3]],
        shininess: 20.0,
        ambient: [0.2; 3],
    }
}

fn kind_of(text: &str) -> ErrorKind {
    *Scene::parse(text, "invalid.toml").expect_err("invalid").kind
}

#[test]
fn invalid_scene_numbers_are_refused_with_their_documented_error() {
    let text = base().text();
    assert!(Scene::parse(&text, "valid.toml").is_ok(), "{text}");
    // NaN and ∞ in a scene file: NotFinite (TOML's nan / inf literals).
    for (from, to) in [("shininess = 2e1", "shininess = nan"), ("ambient = [2e-1", "ambient = [inf")] {
        let bad = text.replacen(from, to, 1);
        assert!(matches!(kind_of(&bad), ErrorKind::NotFinite { .. }), "{to}");
    }
    // Beyond f32: OutsideF32.
    assert!(matches!(kind_of(&text.replacen("shininess = 2e1", "shininess = 1e39", 1)), ErrorKind::OutsideF32 { .. }));
    // A singular model matrix (a zero scale) and one flatter than MIN_SCALE_RATIO: SingularModel.
    for scale in [[1.0, 0.0, 1.0], [1.0, 1e-7, 1.0]] {
        let bad = Spec { scale, ..base() }.text();
        assert!(matches!(kind_of(&bad), ErrorKind::SingularModel { .. }), "scale {scale:?}");
    }
    // A positional light with no attenuation at all divides by zero: Conflict.
    let mut zero_attenuation = base();
    zero_attenuation.lights[0].attenuation = [0.0; 3];
    assert!(matches!(kind_of(&zero_attenuation.text()), ErrorKind::Conflict { .. }));
    // Shininess below 1: OutOfRange.
    assert!(matches!(kind_of(&text.replacen("shininess = 2e1", "shininess = 5e-1", 1)), ErrorKind::OutOfRange { .. }));
}

#[test]
fn a_zero_length_normal_in_an_obj_is_refused() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n";
    let text =
        base().text().replace("shape = \"sphere\"\nstacks = 8\nslices = 12", "obj = \"mesh.obj\"\nnormals = \"file\"");
    let lookup = |_: &Path| -> Option<&str> { Some(obj) };
    let e = Scene::parse_with_meshes(&text, "zero-normal.toml", MeshSource::Memory(&lookup)).unwrap_err();
    assert!(matches!(*e.kind, ErrorKind::ObjLine { .. }), "{e}");
    assert!(e.to_string().contains("the vector is zero"), "{e}");
}

#[test]
fn a_light_on_the_surface_is_a_defined_finite_render_and_flagged_ill_conditioned() {
    // 1/d attenuation, the light exactly on the sphere's surface (at a vertex: the north pole).
    let mut on = base();
    on.lights[0].dir = DVec3::Y;
    on.lights[0].height = 0.0;
    let frame = on.parse().unwrap().frame().unwrap();
    for model in ShadingModel::ALL {
        let r = render(&frame, &Options::new(model)).unwrap();
        assert!(r.image.pixels.iter().flatten().all(|c| c.is_finite()), "{model}");
    }
    let c = conditioning(&frame, F32_TARGET_MAX_ABS);
    assert!(c.ill_conditioned, "{c:?}");
    assert!(
        matches!(c.causes[0], Cause::PositionRounding { nearest_light: Some((0, distance)), colour_error, .. }
            if distance < 1e-6 && colour_error == f64::INFINITY),
        "{c:?}"
    );
}

fn frame() -> Frame {
    base().parse().unwrap().frame().unwrap()
}

#[test]
fn invalid_frames_built_by_hand_are_refused_or_shade_to_a_defined_value() {
    let opts = Options::new(ShadingModel::Phong);
    let mut f = frame();
    f.uniforms.material.shininess = f32::NAN;
    match render(&f, &opts) {
        Err(RenderError::NonFiniteUniform { field, .. }) => assert_eq!(field, "material.shininess"),
        other => panic!("{:?}", other.map(|r| r.stats)),
    }
    let mut f = frame();
    f.uniforms.lighting.lights[0].position[1] = f32::INFINITY;
    assert!(
        matches!(render(&f, &opts), Err(RenderError::NonFiniteUniform { ref field, .. }) if field == "lighting.lights[0].position")
    );
    let mut f = frame();
    f.uniforms.transforms.normal_matrix[2][0] = f32::NAN;
    assert!(matches!(render(&f, &opts), Err(RenderError::NonFiniteUniform { .. })));
    // The decoy slots past `count` are never read, so they may hold anything.
    let mut f = frame();
    f.uniforms.lighting.lights[3].diffuse = [f32::NAN; 3];
    assert!(render(&f, &opts).is_ok());
    let mut f = frame();
    f.uniforms.transforms.model_view[3][0] = f32::NAN;
    assert!(
        matches!(render(&f, &opts), Err(RenderError::NonFiniteUniform { ref field, .. }) if field == "transforms.model_view")
    );
    // Zero and NaN normals shade to the ambient term alone (they normalize to zero).
    let ambient_only = {
        let mut f = frame();
        f.uniforms.lighting.count = 0;
        render(&f, &Options::new(ShadingModel::Gouraud)).unwrap()
    };
    for normal in [[0.0; 3], [f32::NAN; 3]] {
        let mut f = frame();
        f.mesh.normals.iter_mut().for_each(|n| *n = normal);
        for model in ShadingModel::ALL {
            let r = render(&f, &Options::new(model)).unwrap();
            assert_eq!(r.image, ambient_only.image, "{model} with normals {normal:?}");
        }
    }
}

// ---------------------------------------------------------------------------------------------------
// The conditioning estimate.

#[test]
fn no_catalog_scene_is_ill_conditioned() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let scenes = scene::catalog(&dir).unwrap();
    assert!(scenes.len() >= 20);
    let mut worst = (0.0f64, 0.0f64, String::new());
    for (path, s) in &scenes {
        let c = conditioning(&s.frame().unwrap(), F32_TARGET_MAX_ABS);
        assert!(!c.ill_conditioned, "{}: {c:?}", path.display());
        if c.estimated_colour_error > worst.0 {
            worst = (c.estimated_colour_error, c.estimated_position_error_px, s.name.clone());
        }
    }
    println!("largest catalog estimate: colour {:.2e}, position {:.2e} px ({})", worst.0, worst.1, worst.2);
}

#[test]
fn far_translation_high_shininess_and_shear_are_flagged_with_their_cause() {
    // The object 10⁴ of its sizes from the eye (a narrow field of view fills the image), a positional
    // light next to it: f32 rounding of p (≈ 6e-4 of the object) turns l.
    let far = Spec { view_distance: 1e4, ..base() };
    let c = conditioning(&far.parse().unwrap().frame().unwrap(), F32_TARGET_MAX_ABS);
    assert!(c.ill_conditioned, "{c:?}");
    assert!(c.causes.iter().any(|c| matches!(c, Cause::PositionRounding { nearest_light: Some((0, _)), .. })), "{c:?}");
    assert!(c.causes.iter().any(|c| matches!(c, Cause::Coverage { .. })), "{c:?}");
    // The same at 4 sizes is fine.
    let near = conditioning(&frame(), F32_TARGET_MAX_ABS);
    assert!(!near.ill_conditioned, "{near:?}");

    let shiny = Spec { shininess: 1e4, ..base() };
    let c = conditioning(&shiny.parse().unwrap().frame().unwrap(), F32_TARGET_MAX_ABS);
    assert!(matches!(c.causes.first(), Some(Cause::Shininess { shininess, .. }) if *shininess == 1e4), "{c:?}");

    // A sheared model-view (frames built by hand can have one; scenes' T·R·S cannot): columns x and
    // x + 1e-4 y nearly parallel, so K·n cancels for normals with n_x ≈ n_y (the sphere's vertex at
    // θ = 45°, φ = 90° has n = (0.71, 0.71, 0), K·n = (0.71, 0, 0)), lit obliquely from +x.
    let mut sheared = frame();
    let t = &mut sheared.uniforms.transforms;
    t.model_view[1] = [1.0, 1e-4, 0.0, 0.0];
    t.normal_matrix = [[1.0, -1e4, 0.0], [0.0, 1e4, 0.0], [0.0, 0.0, 1.0]];
    sheared.uniforms.lighting.lights[0].position = [-0.5, 0.0, -0.866, 0.0];
    let c = conditioning(&sheared, F32_TARGET_MAX_ABS);
    assert!(
        c.causes.iter().any(|c| matches!(c, Cause::NormalMatrix { amplification, .. } if *amplification > 1e3)),
        "{c:?}"
    );
}
