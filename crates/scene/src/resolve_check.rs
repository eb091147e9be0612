//! The resolved [`Frame`] must be drawable by both renderers: every f32 it holds finite, every vertex
//! inside the depth range and the guard band, and the squared distances the shader forms within f32.
//!
//! A failure names the field to change. Several fields can put a vertex out of reach (the camera, the
//! model's scale or translation, the field of view), so the one blamed is found by asking which written
//! field, reset to its default, would make the problem go away; only if none would is the camera blamed.

use glam::{DMat4, DVec3, DVec4};

use crate::camera::{Camera, ModelTransform};
use crate::error::{ErrorKind, Position, SceneError};
use crate::frame::{Frame, MeshData};
use crate::mesh::Shape;
use crate::resolve::DEPTH_MARGIN;
use crate::scene::{LightKind, Scene};
use crate::validate::DEFAULT_FOV_Y_DEGREES;

/// The reference rasterizer's guard band, in pixels from the image origin: it refuses snapped window
/// positions beyond ±2²⁹ subpixels of 1/256 pixel (`reference::GUARD_BAND_PIXELS`, which this crate
/// cannot name: the reference depends on it). Vertices are checked against it less one pixel, so that
/// f32 rounding on the GPU cannot move an accepted vertex across it.
pub const GUARD_BAND_PIXELS: f64 = (1u64 << 21) as f64;

/// The farthest a vertex may be from the eye, or from a positional light, in eye-space units. The shader
/// squares these distances in f32 (dot(E, E), dot(L, L)), which overflows beyond √(3.4e38) ≈ 1.8e19;
/// 1e19 leaves a margin for rounding.
pub const MAX_SHADED_DISTANCE: f64 = 1e19;

/// The f32 matrices the GPU gets, widened to f64, for one camera and model.
struct View {
    model_view: DMat4,
    projection: DMat4,
}

impl View {
    fn of(scene: &Scene, camera: &Camera, model: &ModelTransform) -> View {
        let round = |m: DMat4| DMat4::from_cols_array(&m.to_cols_array().map(|x| f64::from(x as f32)));
        View { model_view: round(camera.view() * model.matrix()), projection: round(camera.projection(scene.aspect())) }
    }
}

/// The first vertex of each kind of fault, from one pass over the vertices.
#[derive(Default)]
struct Faults {
    /// (vertex, eye-space depth −z, whether it is on the near side).
    depth: Option<(usize, f64, bool)>,
    /// (vertex, window x, window y).
    guard_band: Option<(usize, f64, f64)>,
    /// (vertex, distance from the eye).
    distance: Option<(usize, f64)>,
    /// Per light slot: (vertex, distance from the light), for the first vertex too far from it.
    light: [Option<(usize, f64)>; 4],
}

fn scan(view: &View, mesh: &MeshData, width: u32, height: u32, lights: &[Option<DVec3>]) -> Faults {
    let mut faults = Faults::default();
    let limit = GUARD_BAND_PIXELS - 1.0;
    for (vertex, q) in mesh.positions.iter().enumerate() {
        let eye = view.model_view * DVec4::from((DVec3::from_array(q.map(f64::from)), 1.0));
        let clip = view.projection * eye;
        let inside = clip.w > 0.0 && clip.z >= DEPTH_MARGIN * clip.w && clip.z <= (1.0 - DEPTH_MARGIN) * clip.w;
        if !inside && faults.depth.is_none() {
            faults.depth = Some((vertex, -eye.z, clip.w <= 0.0 || clip.z < 0.5 * clip.w));
        }
        if inside && faults.guard_band.is_none() {
            let x = (clip.x / clip.w * 0.5 + 0.5) * f64::from(width);
            let y = (0.5 - clip.y / clip.w * 0.5) * f64::from(height);
            if !(x.abs() <= limit && y.abs() <= limit) {
                faults.guard_band = Some((vertex, x, y));
            }
        }
        let eye = eye.truncate();
        if faults.distance.is_none() && eye.length() > MAX_SHADED_DISTANCE {
            faults.distance = Some((vertex, eye.length()));
        }
        for (slot, light) in lights.iter().enumerate() {
            if let Some(l) = light {
                let d = (*l - eye).length();
                if faults.light[slot].is_none() && d > MAX_SHADED_DISTANCE {
                    faults.light[slot] = Some((vertex, d));
                }
            }
        }
    }
    faults
}

/// A written field that, reset to its default, would resolve the problem.
#[derive(Clone, Copy, PartialEq)]
enum Culprit {
    Fov,
    Scale,
    Translate,
}

impl Scene {
    /// The checks of [`Scene::frame`] on the finished frame; see the module documentation.
    pub(crate) fn check_frame(&self, frame: &Frame) -> Result<(), SceneError> {
        self.check_finite(frame)?;
        let view = View::of(self, &self.camera, &self.model);
        let lights: Vec<Option<DVec3>> = frame.uniforms.lighting.lights[..self.lights.len()]
            .iter()
            .map(|l| (l.position[3] != 0.0).then(|| DVec3::from_array([0, 1, 2].map(|i| f64::from(l.position[i])))))
            .collect();
        let faults = scan(&view, &frame.mesh, self.width, self.height, &lights);
        if let Some((vertex, depth, near_side)) = faults.depth {
            let culprit = self.culprit(frame, &[Culprit::Scale, Culprit::Translate], |f| f.depth.is_some());
            return Err(self.depth_error(culprit, vertex, depth, near_side));
        }
        if let Some((vertex, x, y)) = faults.guard_band {
            let all = [Culprit::Fov, Culprit::Scale, Culprit::Translate];
            let culprit = self.culprit(frame, &all, |f| f.guard_band.is_some());
            let (field, advice) = match culprit {
                Some(Culprit::Fov) => (
                    "camera.fov_y_degrees",
                    format!(
                        "`camera.fov_y_degrees` = {} is so narrow that it magnifies the mesh far past the image \
                         (with the default {DEFAULT_FOV_Y_DEGREES}° it would fit); widen the field of view",
                        self.camera.fov_y_degrees
                    ),
                ),
                Some(Culprit::Scale) => (
                    "model.scale",
                    "`model.scale` makes the mesh reach far past the image (with scale [1, 1, 1] it would fit); \
                     lower the scale"
                        .to_string(),
                ),
                Some(Culprit::Translate) => (
                    "model.translate",
                    "`model.translate` moves the mesh far past the image (without it the mesh would fit); \
                     move the mesh towards the view"
                        .to_string(),
                ),
                None => (
                    "camera.eye",
                    "move `camera.eye` or `camera.target` so that the mesh lies nearer the view, or make the \
                     mesh smaller"
                        .to_string(),
                ),
            };
            let kind = ErrorKind::OutsideGuardBand {
                scene: self.name.clone(),
                vertex,
                x,
                y,
                limit: GUARD_BAND_PIXELS,
                advice,
            };
            return Err(self.error_at(field, self.culprit_position(culprit, self.positions.eye), kind));
        }
        if let Some((vertex, distance)) = faults.distance {
            let culprit = self.culprit(frame, &[Culprit::Scale, Culprit::Translate], |f| f.distance.is_some());
            let field = culprit_field(culprit).unwrap_or("camera.eye");
            let reason = format!(
                "vertex {vertex} is {distance:e} from the eye; the shader squares eye-space distances in f32 \
                 (dot(E, E)), which overflows beyond 1.8e19, so keep the mesh within {MAX_SHADED_DISTANCE:e} of \
                 the eye: change `{field}`, or make the mesh smaller"
            );
            let kind = ErrorKind::Placement { scene: self.name.clone(), reason };
            return Err(self.error_at(field, self.culprit_position(culprit, self.positions.eye), kind));
        }
        if let Some((slot, (vertex, distance))) =
            faults.light.iter().enumerate().find_map(|(slot, f)| f.map(|f| (slot, f)))
        {
            let reason = format!(
                "is the eye-space distance from this light to vertex {vertex}; the shader squares it in f32 \
                 (dot(L, L)), which overflows beyond 1.8e19; place the light within {MAX_SHADED_DISTANCE:e} of the \
                 mesh, or make it directional"
            );
            let position = self.positions.lights.get(slot).copied().flatten();
            let kind = ErrorKind::OutsideF32 { value: distance, reason };
            return Err(self.error_at(&format!("lights[{slot}].position"), position, kind));
        }
        Ok(())
    }

    /// Every f32 of the frame must be finite. Validation keeps each written number within f32, but a
    /// combination (a huge eye position rotated, a tiny field of view) can still overflow.
    fn check_finite(&self, frame: &Frame) -> Result<(), SceneError> {
        let bad = |xs: &[f32]| xs.iter().copied().find(|x| !x.is_finite());
        let u = &frame.uniforms;
        let t = &u.transforms;
        let mesh_field = match &self.mesh_spec.shape {
            Shape::Sphere { .. } => "mesh.radius",
            Shape::Cube { .. } | Shape::Plane { .. } => "mesh.size",
            Shape::Torus { .. } => "mesh.major_radius",
            Shape::Obj { .. } => "mesh.obj",
        };
        // (field, its position, what holds the value, what to do, the first non-finite value).
        type Check<'a> = (String, Option<Position>, &'a str, &'a str, Option<f32>);
        let mut checks: Vec<Check> = vec![
            (
                mesh_field.into(),
                self.positions.mesh,
                "an object-space vertex position",
                "make the mesh smaller",
                bad(frame.mesh.positions.as_flattened()),
            ),
            (
                "mesh.normals".into(),
                self.positions.mesh,
                "a vertex normal",
                "choose another `mesh.normals`",
                bad(frame.mesh.normals.as_flattened()),
            ),
        ];
        if let Some(x) = bad(t.model_view.as_flattened()) {
            let culprit = self.culprit(frame, &[Culprit::Scale, Culprit::Translate], |_| false);
            let field = culprit_field(culprit).unwrap_or("camera.eye");
            let position = self.culprit_position(culprit, self.positions.eye);
            let advice = "bring the camera and the model closer to the origin, and the scale closer to 1";
            checks.push((field.into(), position, "the model-view matrix", advice, Some(x)));
        }
        let (fov_field, fov_position, fov_advice) = match self.positions.fov {
            Some(p) => ("camera.fov_y_degrees", Some(p), "widen the field of view"),
            None => ("camera.near", self.positions.near, "bring `camera.near` and `camera.far` closer to 1"),
        };
        let projection = bad(t.projection.as_flattened());
        checks.push((fov_field.into(), fov_position, "the projection matrix", fov_advice, projection));
        let k = bad(t.normal_matrix.as_flattened());
        checks.push(("model.scale".into(), self.positions.scale, "the normal matrix", "bring it closer to 1", k));
        for (slot, (light, scene_light)) in u.lighting.lights.iter().zip(&self.lights).enumerate() {
            let field = match scene_light.kind {
                LightKind::Directional { .. } => format!("lights[{slot}].direction"),
                LightKind::Positional { .. } => format!("lights[{slot}].position"),
            };
            let position = self.positions.lights.get(slot).copied().flatten();
            let advice = "bring the light and the camera closer to the origin";
            checks.push((field, position, "the eye-space light position", advice, bad(&light.position)));
        }
        for (field, position, what, advice, value) in checks {
            if let Some(x) = value {
                let reason = format!(
                    "appears in {what} that the GPU receives: this field makes it a non-finite f32, so the scene \
                     cannot be drawn; {advice}"
                );
                return Err(self.error_at(&field, position, ErrorKind::OutsideF32 { value: f64::from(x), reason }));
            }
        }
        Ok(())
    }

    /// The first of `candidates` (among the fields the file writes) that, reset to its default, makes
    /// `fails` false. `fails` is given the faults of the changed scene.
    fn culprit(&self, frame: &Frame, candidates: &[Culprit], fails: impl Fn(&Faults) -> bool) -> Option<Culprit> {
        candidates.iter().copied().find(|&c| {
            let (mut camera, mut model) = (self.camera, self.model);
            match c {
                Culprit::Fov if self.positions.fov.is_some() => camera.fov_y_degrees = DEFAULT_FOV_Y_DEGREES,
                Culprit::Scale if self.positions.scale.is_some() => model.scale = DVec3::ONE,
                Culprit::Translate if self.positions.translate.is_some() => model.translate = DVec3::ZERO,
                _ => return false,
            }
            let view = View::of(self, &camera, &model);
            let finite = view.model_view.is_finite() && view.projection.is_finite();
            finite && !fails(&scan(&view, &frame.mesh, self.width, self.height, &[]))
        })
    }

    fn culprit_position(&self, culprit: Option<Culprit>, otherwise: Option<Position>) -> Option<Position> {
        match culprit {
            Some(Culprit::Fov) => self.positions.fov,
            Some(Culprit::Scale) => self.positions.scale,
            Some(Culprit::Translate) => self.positions.translate,
            None => otherwise,
        }
    }

    fn depth_error(&self, culprit: Option<Culprit>, vertex: usize, depth: f64, near_side: bool) -> SceneError {
        let (near, far) = (self.camera.near, self.camera.far);
        let plane = if near_side { "near" } else { "far" };
        match culprit {
            Some(c @ (Culprit::Scale | Culprit::Translate)) => {
                let (field, without) = match c {
                    Culprit::Scale => ("model.scale", "with scale [1, 1, 1]"),
                    _ => ("model.translate", "without the translation"),
                };
                let reason = format!(
                    "`{field}` puts vertex {vertex} at eye-space depth {depth:e} (distance along the view \
                     direction), outside the depth range [{near}, {far}], so the mesh crosses the {plane} plane \
                     ({without} it would not); change `{field}`, or move `camera.eye` / widen `camera.near` … \
                     `camera.far` to take the mesh in"
                );
                let kind = ErrorKind::Placement { scene: self.name.clone(), reason };
                self.error_at(field, self.culprit_position(Some(c), None), kind)
            }
            _ => {
                let (field, position) = if near_side {
                    ("camera.near", self.positions.near)
                } else {
                    ("camera.far", self.positions.far.or(self.positions.near))
                };
                let kind = ErrorKind::OutsideDepthRange { scene: self.name.clone(), vertex, depth, near, far };
                self.error_at(field, position, kind)
            }
        }
    }

    fn error_at(&self, field: &str, position: Option<Position>, kind: ErrorKind) -> SceneError {
        SceneError { file: self.file.clone(), position, field: Some(field.into()), kind: Box::new(kind) }
    }
}

fn culprit_field(culprit: Option<Culprit>) -> Option<&'static str> {
    match culprit? {
        Culprit::Fov => Some("camera.fov_y_degrees"),
        Culprit::Scale => Some("model.scale"),
        Culprit::Translate => Some("model.translate"),
    }
}
