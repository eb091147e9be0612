//! Raw TOML values → a validated [`Scene`]: every number finite and in range, every combination
//! meaningful, the mesh built. Each error points at the offending field's line.

use std::ops::Range;
use std::path::Path;

use glam::DVec3;
use lighting::NormalWeighting;
use toml::Spanned;

use crate::camera::{Camera, ModelTransform};
use crate::error::{ErrorKind, Position, SceneError};
use crate::format::{
    RawCamera, RawLight, RawLightKind, RawMaterial, RawMesh, RawModel, RawNormals, RawScene, RawShape, RawUnusedSlots,
};
use crate::gpu_range::{self, Factor, Product};
use crate::mesh::{MeshSource, MeshSpec, NormalSource, Shape};
use crate::scene::{FieldPositions, LightKind, Scene, SceneLight, SceneMaterial, UnusedSlots};
use crate::source::Source;

/// The largest image side: wgpu's default `max_texture_dimension_2d`, so every adapter can render it.
pub const MAX_IMAGE_SIZE: u32 = 8192;

/// Defaults for fields a scene may leave out (documented in docs/SCENE_FORMAT.md).
const DEFAULT_IMAGE_SIZE: u32 = 256;
pub(crate) const DEFAULT_FOV_Y_DEGREES: f64 = 45.0;
const DEFAULT_NEAR: f64 = 0.1;
const DEFAULT_FAR: f64 = 100.0;

/// `up` must make at least this sine with the view direction (≈ 0.06°), or the look-at basis is
/// numerically meaningless.
const MIN_UP_SINE: f64 = 1e-3;

type Result<T> = std::result::Result<T, SceneError>;

struct Check<'a, 'b> {
    src: &'a Source<'b>,
}

impl Check<'_, '_> {
    fn err(&self, span: Range<usize>, field: &str, kind: ErrorKind) -> SceneError {
        self.src.error(span, field, kind)
    }

    /// A finite number that f32 holds too: every scene number reaches the GPU, in f32, one way or another.
    fn finite(&self, v: &Spanned<f64>, field: &str) -> Result<f64> {
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self.err(v.span(), field, ErrorKind::NotFinite { value: x }));
        }
        if gpu_range::overflows(x) {
            let reason = gpu_range::overflow_reason(None);
            return Err(self.err(v.span(), field, ErrorKind::OutsideF32 { value: x, reason }));
        }
        Ok(x)
    }

    /// Three numbers, each as [`Check::finite`].
    fn vec3(&self, v: &Spanned<[f64; 3]>, field: &str) -> Result<DVec3> {
        if let Some(&x) = v.get_ref().iter().find(|x| !x.is_finite()) {
            return Err(self.err(v.span(), field, ErrorKind::NotFinite { value: x }));
        }
        if let Some((i, &x)) = v.get_ref().iter().enumerate().find(|(_, x)| gpu_range::overflows(**x)) {
            let reason = gpu_range::overflow_reason(Some(i));
            return Err(self.err(v.span(), field, ErrorKind::OutsideF32 { value: x, reason }));
        }
        Ok(DVec3::from_array(*v.get_ref()))
    }

    fn vec3_or(&self, v: &Option<Spanned<[f64; 3]>>, field: &str, default: DVec3) -> Result<DVec3> {
        v.as_ref().map_or(Ok(default), |v| self.vec3(v, field))
    }

    /// A non-negative vector (colours, attenuation coefficients).
    fn non_negative(&self, v: &Spanned<[f64; 3]>, field: &str) -> Result<DVec3> {
        let c = self.vec3(v, field)?;
        if let Some(&x) = c.to_array().iter().find(|x| **x < 0.0) {
            let expected = "every component must be ≥ 0 (linear RGB or attenuation coefficients)".to_string();
            return Err(self.err(v.span(), field, ErrorKind::OutOfRange { value: x, expected }));
        }
        Ok(c)
    }

    fn range(&self, value: f64, ok: bool, span: Range<usize>, field: &str, expected: &str) -> Result<()> {
        if ok {
            Ok(())
        } else {
            Err(self.err(span, field, ErrorKind::OutOfRange { value, expected: expected.into() }))
        }
    }

    fn position(&self, span: Range<usize>) -> Position {
        Position::of_offset(self.src.text, span.start)
    }
}

/// Validates a parsed file into a [`Scene`] (everything except the checks of [`Scene::frame`]), reading
/// an OBJ mesh from `meshes`.
pub(crate) fn scene(raw: RawScene, src: &Source, meshes: MeshSource<'_>) -> Result<Scene> {
    let c = Check { src };
    let name = raw.name.get_ref().clone();
    let name_ok = !name.is_empty()
        && name.len() <= 64
        && name.chars().all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '-' || ch == '_');
    if !name_ok {
        let reason =
            format!("name {name:?} must be 1–64 characters of a–z, 0–9, '-' and '_' (it is used in file names)");
        return Err(c.err(raw.name.span(), "name", ErrorKind::Conflict { reason }));
    }
    let (width, height) = match &raw.image {
        None => (DEFAULT_IMAGE_SIZE, DEFAULT_IMAGE_SIZE),
        Some(image) => {
            for (v, field) in [(&image.width, "image.width"), (&image.height, "image.height")] {
                let x = *v.get_ref();
                let expected = format!("image sides must be between 1 and {MAX_IMAGE_SIZE} pixels");
                c.range(x.into(), (1..=MAX_IMAGE_SIZE).contains(&x), v.span(), field, &expected)?;
            }
            (*image.width.get_ref(), *image.height.get_ref())
        }
    };
    let (camera, mut positions) = camera(&c, &raw.camera)?;
    let model = model(&c, raw.model.as_ref(), &mut positions)?;
    let ambient = raw.ambient.as_ref().map_or(Ok(DVec3::ZERO), |a| c.non_negative(a, "ambient"))?;
    if raw.lights.len() > 4 {
        let kind = ErrorKind::TooManyLights { count: raw.lights.len() };
        return Err(c.err(raw.lights[4].kind.span(), "lights[4]", kind));
    }
    let lights = raw.lights.iter().enumerate().map(|(i, l)| light(&c, l, i)).collect::<Result<Vec<_>>>()?;
    let material = material(&c, &raw.material)?;
    colour_products(&c, &raw, &lights, &material, ambient)?;
    positions.lights = raw
        .lights
        .iter()
        .map(|l| l.direction.as_ref().or(l.position.as_ref()))
        .map(|v| v.map(|v| c.position(v.span())))
        .collect();
    let unused_slots = match raw.unused_slots.as_ref().map(|u| *u.get_ref()) {
        None | Some(RawUnusedSlots::Decoy) => UnusedSlots::Decoy,
        Some(RawUnusedSlots::Zero) => UnusedSlots::Zero,
    };
    let (mesh_spec, mesh_span) = mesh(&c, &raw.mesh)?;
    let raw_mesh = raw.mesh.get_ref();
    positions.mesh = Some(c.position(mesh_span.clone()));
    let mesh = mesh_spec.build_from(meshes).map_err(|kind| {
        let field = match &kind {
            ErrorKind::Conflict { .. } => "mesh.normals",
            _ if matches!(mesh_spec.shape, Shape::Obj { .. }) => "mesh.obj",
            _ => "mesh",
        };
        let span = match (&kind, &raw_mesh.normals) {
            (ErrorKind::Conflict { .. }, Some(n)) => n.span(),
            _ => mesh_span.clone(),
        };
        c.err(span, field, kind)
    })?;

    Ok(Scene {
        name,
        description: raw.description.map(|d| d.into_inner()).unwrap_or_default(),
        file: src.path.to_path_buf(),
        width,
        height,
        camera,
        model,
        mesh_spec,
        mesh,
        ambient,
        lights,
        material,
        unused_slots,
        positions,
    })
}

/// The colour products the shader forms, I_a × C_a and for each light C_l × C_m (diffuse, specular),
/// must not overflow f32, nor their sum.
fn colour_products(
    c: &Check,
    raw: &RawScene,
    lights: &[SceneLight],
    material: &SceneMaterial,
    ambient: DVec3,
) -> Result<()> {
    let factor = |field: String, span: Range<usize>, value: DVec3| Factor { field, span, value };
    let m = &raw.material;
    let mut products = Vec::new();
    if let Some(a) = &raw.ambient {
        products.push(Product {
            material: factor("material.ambient".into(), m.ambient.span(), material.ambient),
            light: factor("ambient".into(), a.span(), ambient),
        });
    }
    for (i, (raw_light, light)) in raw.lights.iter().zip(lights).enumerate() {
        products.push(Product {
            material: factor("material.diffuse".into(), m.diffuse.span(), material.diffuse),
            light: factor(format!("lights[{i}].diffuse"), raw_light.diffuse.span(), light.diffuse),
        });
        products.push(Product {
            material: factor("material.specular".into(), m.specular.span(), material.specular),
            light: factor(format!("lights[{i}].specular"), raw_light.specular.span(), light.specular),
        });
    }
    match gpu_range::product_overflow(&products) {
        None => Ok(()),
        Some((f, channel, reason)) => {
            Err(c.err(f.span, &f.field, ErrorKind::OutsideF32 { value: f.value[channel], reason }))
        }
    }
}

fn camera(c: &Check, raw: &RawCamera) -> Result<(Camera, FieldPositions)> {
    let eye = c.vec3(&raw.eye, "camera.eye")?;
    let target = c.vec3_or(&raw.target, "camera.target", DVec3::ZERO)?;
    let up = c.vec3_or(&raw.up, "camera.up", DVec3::Y)?;
    let opt =
        |v: &Option<Spanned<f64>>, field: &str, default: f64| v.as_ref().map_or(Ok(default), |v| c.finite(v, field));
    let fov_y_degrees = opt(&raw.fov_y_degrees, "camera.fov_y_degrees", DEFAULT_FOV_Y_DEGREES)?;
    let near = opt(&raw.near, "camera.near", DEFAULT_NEAR)?;
    let far = opt(&raw.far, "camera.far", DEFAULT_FAR)?;
    let span_of = |v: &Option<Spanned<f64>>| v.as_ref().map_or(raw.eye.span(), |v| v.span());

    let ok_fov = fov_y_degrees > 0.0 && fov_y_degrees < 180.0;
    c.range(fov_y_degrees, ok_fov, span_of(&raw.fov_y_degrees), "camera.fov_y_degrees", "0 < fov_y_degrees < 180")?;
    c.range(
        near,
        near > 0.0,
        span_of(&raw.near),
        "camera.near",
        "need 0 < near < far (a perspective camera's near plane is in front of the eye)",
    )?;
    let expected = format!("need far > near = {near}");
    c.range(far, far > near, span_of(&raw.far), "camera.far", &expected)?;

    let Ok(forward) = lighting::normalize(target - eye) else {
        let span = raw.target.as_ref().map_or(raw.eye.span(), |t| t.span());
        let reason =
            "the camera looks at its own eye (target = eye), so it has no view direction; move the target".into();
        return Err(c.err(span, "camera.target", ErrorKind::Camera { reason }));
    };
    let up_sine = lighting::normalize(up).map(|u| u.cross(forward).length()).unwrap_or(0.0);
    if up_sine < MIN_UP_SINE {
        let span = raw.up.as_ref().map_or(raw.eye.span(), |u| u.span());
        let reason = "`up` is zero or parallel to the view direction (target − eye), so the view has no \
                      up; choose an up vector across the view direction"
            .into();
        return Err(c.err(span, "camera.up", ErrorKind::Camera { reason }));
    }
    let at = |v: &Option<Spanned<f64>>| v.as_ref().map(|v| c.position(v.span()));
    let positions = FieldPositions {
        near: Some(c.position(span_of(&raw.near))),
        far: at(&raw.far),
        fov: at(&raw.fov_y_degrees),
        eye: Some(c.position(raw.eye.span())),
        ..FieldPositions::default()
    };
    Ok((Camera { eye, target, up, fov_y_degrees, near, far }, positions))
}

fn model(c: &Check, raw: Option<&RawModel>, positions: &mut FieldPositions) -> Result<ModelTransform> {
    let Some(raw) = raw else { return Ok(ModelTransform::default()) };
    let translate = c.vec3_or(&raw.translate, "model.translate", DVec3::ZERO)?;
    let axis = c.vec3_or(&raw.rotate_axis, "model.rotate_axis", DVec3::Y)?;
    let rotate_degrees = raw.rotate_degrees.as_ref().map_or(Ok(0.0), |d| c.finite(d, "model.rotate_degrees"))?;
    let scale = c.vec3_or(&raw.scale, "model.scale", DVec3::ONE)?;
    let rotate_axis = lighting::normalize(axis).map_err(|_| {
        let span = raw.rotate_axis.as_ref().map_or(0..0, |a| a.span());
        let reason = "the rotation axis is zero, so it has no direction; give a non-zero axis".into();
        c.err(span, "model.rotate_axis", ErrorKind::Conflict { reason })
    })?;
    positions.scale = raw.scale.as_ref().map(|s| c.position(s.span()));
    positions.translate = raw.translate.as_ref().map(|s| c.position(s.span()));
    Ok(ModelTransform { translate, rotate_axis, rotate_degrees, scale })
}

fn light(c: &Check, raw: &RawLight, i: usize) -> Result<SceneLight> {
    let field = |name: &str| format!("lights[{i}].{name}");
    let kind = match raw.kind.get_ref() {
        RawLightKind::Directional => {
            if let Some(p) = &raw.position {
                let reason = "a directional light has no `position`; give its `direction` (the way its light \
                              travels) or make it `kind = \"positional\"`"
                    .into();
                return Err(c.err(p.span(), &field("position"), ErrorKind::Conflict { reason }));
            }
            let Some(d) = &raw.direction else {
                let reason =
                    "a directional light needs `direction = [x, y, z]`, the way its light travels (world space)".into();
                return Err(c.err(raw.kind.span(), &field("direction"), ErrorKind::Missing { reason }));
            };
            let direction = c.vec3(d, &field("direction"))?;
            if direction == DVec3::ZERO {
                let reason = "the direction is zero, so the light goes nowhere; give a non-zero direction".into();
                return Err(c.err(d.span(), &field("direction"), ErrorKind::Conflict { reason }));
            }
            let length = gpu_range::length(direction);
            if let Some(reason) = gpu_range::direction_problem(length) {
                return Err(c.err(d.span(), &field("direction"), ErrorKind::OutsideF32 { value: length, reason }));
            }
            LightKind::Directional { direction }
        }
        RawLightKind::Positional => {
            if let Some(d) = &raw.direction {
                let reason = "a positional light has no `direction`; give its `position` or make it \
                              `kind = \"directional\"`"
                    .into();
                return Err(c.err(d.span(), &field("direction"), ErrorKind::Conflict { reason }));
            }
            let Some(p) = &raw.position else {
                let reason = "a positional light needs `position = [x, y, z]` (world space)".into();
                return Err(c.err(raw.kind.span(), &field("position"), ErrorKind::Missing { reason }));
            };
            LightKind::Positional { position: c.vec3(p, &field("position"))? }
        }
    };
    let diffuse = c.non_negative(&raw.diffuse, &field("diffuse"))?;
    let specular = c.non_negative(&raw.specular, &field("specular"))?;
    let attenuation = match &raw.attenuation {
        None => DVec3::X,
        Some(a) => {
            let att = c.non_negative(a, &field("attenuation"))?;
            let positional = matches!(kind, LightKind::Positional { .. });
            if att == DVec3::ZERO && positional {
                let reason = "attenuation [0, 0, 0] divides by zero; use [1, 0, 0] for none, [0, 1, 0] for 1/d".into();
                return Err(c.err(a.span(), &field("attenuation"), ErrorKind::Conflict { reason }));
            }
            if positional && att.to_array().iter().all(|&k| gpu_range::zero_on_gpu(k)) {
                let reason = "is the largest coefficient, and every coefficient is below f32's smallest normal \
                              value 1.2e-38, so on the GPU the attenuation is [0, 0, 0] and 1 / (kc + kl d + kq d²) \
                              divides by zero; use [1, 0, 0] for none, [0, 1, 0] for 1/d"
                    .into();
                let value = att.max_element();
                return Err(c.err(a.span(), &field("attenuation"), ErrorKind::OutsideF32 { value, reason }));
            }
            att
        }
    };
    Ok(SceneLight { kind, diffuse, specular, attenuation })
}

fn material(c: &Check, raw: &RawMaterial) -> Result<SceneMaterial> {
    let shininess = c.finite(&raw.shininess, "material.shininess")?;
    c.range(
        shininess,
        shininess >= 1.0,
        raw.shininess.span(),
        "material.shininess",
        "the Phong exponent n must be ≥ 1",
    )?;
    Ok(SceneMaterial {
        ambient: c.non_negative(&raw.ambient, "material.ambient")?,
        diffuse: c.non_negative(&raw.diffuse, "material.diffuse")?,
        specular: c.non_negative(&raw.specular, "material.specular")?,
        shininess,
    })
}

/// The mesh request and the span to blame for mesh-building errors.
fn mesh(c: &Check, spanned: &Spanned<RawMesh>) -> Result<(MeshSpec, Range<usize>)> {
    let raw = spanned.get_ref();
    let (shape_span, allowed): (Range<usize>, &[&str]) = match (&raw.shape, &raw.obj) {
        (Some(s), None) => (
            s.span(),
            match s.get_ref() {
                RawShape::Sphere => &["radius", "stacks", "slices"],
                RawShape::Cube => &["size"],
                RawShape::Plane => &["size", "subdivisions"],
                RawShape::Torus => &["major_radius", "minor_radius", "rings", "sides"],
            },
        ),
        (None, Some(o)) => (o.span(), &[]),
        (Some(_), Some(o)) => {
            let reason = "give either `shape` (a generated mesh) or `obj` (a file), not both".into();
            return Err(c.err(o.span(), "mesh.obj", ErrorKind::Conflict { reason }));
        }
        (None, None) => {
            let reason =
                "[mesh] needs `shape = \"sphere\" | \"cube\" | \"plane\" | \"torus\"` or `obj = \"path.obj\"`".into();
            return Err(c.err(spanned.span(), "mesh.shape", ErrorKind::Missing { reason }));
        }
    };
    let f64s = [
        ("radius", &raw.radius),
        ("size", &raw.size),
        ("major_radius", &raw.major_radius),
        ("minor_radius", &raw.minor_radius),
    ];
    let u32s = [
        ("stacks", &raw.stacks),
        ("slices", &raw.slices),
        ("subdivisions", &raw.subdivisions),
        ("rings", &raw.rings),
        ("sides", &raw.sides),
    ];
    let spans = f64s.iter().filter_map(|(n, v)| v.as_ref().map(|v| (*n, v.span())));
    let spans = spans.chain(u32s.iter().filter_map(|(n, v)| v.as_ref().map(|v| (*n, v.span()))));
    for (name, span) in spans {
        if !allowed.contains(&name) {
            let what =
                raw.shape.as_ref().map_or("an OBJ mesh".to_string(), |s| format!("a {}", shape_name(*s.get_ref())));
            let reason = format!(
                "`{name}` does not apply to {what}; remove it (docs/SCENE_FORMAT.md lists each shape's fields)"
            );
            return Err(c.err(span, &format!("mesh.{name}"), ErrorKind::Conflict { reason }));
        }
    }
    let positive = |v: &Option<Spanned<f64>>, name: &str, default: f64| -> Result<f64> {
        let Some(v) = v else { return Ok(default) };
        let field = format!("mesh.{name}");
        let x = c.finite(v, &field)?;
        c.range(x, x > 0.0, v.span(), &field, "lengths must be > 0")?;
        Ok(x)
    };
    let count = |v: &Option<Spanned<u32>>, name: &str, default: u32, min: u32| -> Result<u32> {
        let Some(v) = v else { return Ok(default) };
        let x = *v.get_ref();
        c.range(x.into(), x >= min, v.span(), &format!("mesh.{name}"), &format!("{name} must be ≥ {min}"))?;
        Ok(x)
    };
    let shape = match (&raw.shape, &raw.obj) {
        (Some(s), _) => match s.get_ref() {
            RawShape::Sphere => Shape::Sphere {
                radius: positive(&raw.radius, "radius", 1.0)?,
                stacks: count(&raw.stacks, "stacks", 24, 2)?,
                slices: count(&raw.slices, "slices", 48, 3)?,
            },
            RawShape::Cube => Shape::Cube { size: positive(&raw.size, "size", 2.0)? },
            RawShape::Plane => Shape::Plane {
                size: positive(&raw.size, "size", 2.0)?,
                subdivisions: count(&raw.subdivisions, "subdivisions", 1, 1)?,
            },
            RawShape::Torus => {
                let major_radius = positive(&raw.major_radius, "major_radius", 1.0)?;
                let minor_radius = positive(&raw.minor_radius, "minor_radius", 0.35)?;
                if minor_radius >= major_radius {
                    let span = raw.minor_radius.as_ref().or(raw.major_radius.as_ref()).map_or(s.span(), |v| v.span());
                    let expected =
                        format!("minor_radius must be < major_radius = {major_radius} (the tube would cross the axis)");
                    return Err(c.err(
                        span,
                        "mesh.minor_radius",
                        ErrorKind::OutOfRange { value: minor_radius, expected },
                    ));
                }
                Shape::Torus {
                    major_radius,
                    minor_radius,
                    rings: count(&raw.rings, "rings", 48, 3)?,
                    sides: count(&raw.sides, "sides", 24, 3)?,
                }
            }
        },
        (None, Some(o)) => {
            let dir = c.src.path.parent().unwrap_or(Path::new(""));
            Shape::Obj { path: dir.join(o.get_ref()) }
        }
        (None, None) => unreachable!("handled above"),
    };
    let normals = raw.normals.as_ref().map(|n| match n.get_ref() {
        RawNormals::Analytic => NormalSource::Analytic,
        RawNormals::File => NormalSource::File,
        RawNormals::Unweighted => NormalSource::Averaged(NormalWeighting::Unweighted),
        RawNormals::Area => NormalSource::Averaged(NormalWeighting::Area),
        RawNormals::Angle => NormalSource::Averaged(NormalWeighting::Angle),
    });
    Ok((MeshSpec { shape, normals }, shape_span))
}

fn shape_name(s: RawShape) -> &'static str {
    match s {
        RawShape::Sphere => "sphere",
        RawShape::Cube => "cube",
        RawShape::Plane => "plane",
        RawShape::Torus => "torus",
    }
}
