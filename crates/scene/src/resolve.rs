//! A validated [`Scene`] → the [`Frame`] a GPU receives: f64 math, rounded once to f32 at the end.

use glam::{DMat3, DMat4, DVec3};

use crate::error::{ErrorKind, SceneError};
use crate::frame::{Frame, Light, Lighting, Material, MeshData, Transforms, Uniforms};
use crate::scene::{LightKind, Scene, UnusedSlots};

/// How far inside [0, w] every vertex's clip-space z must stay, relative to w. The GPU computes clip
/// coordinates in f32, whose rounding moves z/w by a few units of 2⁻²⁴ ≈ 6e-8; 1e-6 (≈ 16 ulp of 1.0)
/// keeps a vertex that we accept from being clipped by rounding.
pub const DEPTH_MARGIN: f64 = 1e-6;

/// What fills light slot i ≥ `count` under [`UnusedSlots::Decoy`]: directional lights travelling along
/// eye-space −z, i.e. shining from the camera onto every surface it sees, in bright distinct colours
/// (magenta, cyan, yellow, white), with attenuation (1, 0, 0). A shader that reads a slot at or past
/// `count` adds a large, visible contribution; the colour tells which slot it read.
pub const DECOY_LIGHTS: [Light; 4] =
    [decoy([1.0, 0.0, 1.0]), decoy([0.0, 1.0, 1.0]), decoy([1.0, 1.0, 0.0]), decoy([1.0, 1.0, 1.0])];

const fn decoy(colour: [f32; 3]) -> Light {
    Light { position: [0.0, 0.0, -1.0, 0.0], diffuse: colour, specular: colour, attenuation: [1.0, 0.0, 0.0] }
}

/// An all-zero slot, for [`UnusedSlots::Zero`].
pub const ZERO_LIGHT: Light =
    Light { position: [0.0; 4], diffuse: [0.0; 3], specular: [0.0; 3], attenuation: [0.0; 3] };

/// The smallest allowed ratio of the smallest to the largest |scale| component. A model flattened more
/// than this has K entries over 10⁶ times its others: normals survive in f64, but in f32 the flattened
/// axis's positions are within a few ulps of rounding noise, and at ~1e-38 K overflows f32 altogether.
pub const MIN_SCALE_RATIO: f64 = 1e-6;

/// K = ((model_view's 3×3)⁻¹)ᵀ via `lighting::normal_matrix`, refused (with the failing measure) when
/// that reports a singular matrix, when the scale is flatter than [`MIN_SCALE_RATIO`], or when K does
/// not fit in f32.
fn normal_matrix(scale: DVec3, model_view: DMat4) -> Result<DMat3, String> {
    let k = lighting::normal_matrix(DMat3::from_mat4(model_view))
        .map_err(|e| format!("|det| / product of column lengths = {:e}", e.ratio))?;
    let s = scale.abs();
    let ratio = s.min_element() / s.max_element();
    if ratio.is_nan() || ratio < MIN_SCALE_RATIO {
        return Err(format!("smallest / largest |scale| = {ratio:e}, below {MIN_SCALE_RATIO:e}"));
    }
    if !k.to_cols_array().iter().all(|x| (*x as f32).is_finite()) {
        return Err("K overflows f32".into());
    }
    Ok(k)
}

fn f32s<const N: usize>(v: [f64; N]) -> [f32; N] {
    v.map(|x| x as f32)
}

fn mat4(m: DMat4) -> [[f32; 4]; 4] {
    m.to_cols_array_2d().map(f32s)
}

/// How [`Scene::frame`] obtains K.
#[derive(Clone, Copy, PartialEq, Eq)]
enum NormalMatrix {
    /// M₃ when the model-view is rigid, else the inverse transpose.
    Specialised,
    /// Always the inverse transpose.
    Inverse,
}

impl Scene {
    /// Resolves the scene into the numbers a GPU receives, all computed in f64 and rounded to f32 once:
    /// - mesh positions and unit normals in object space;
    /// - `model_view` = view · M_model, `projection` (wgpu depth: clip z in [0, w]);
    /// - `normal_matrix` K = ((model_view's 3×3)⁻¹)ᵀ, from `lighting::normal_matrix`, or M₃ itself when
    ///   the model-view is rigid ([`Scene::rigid`]: the `no-inverse` skip);
    /// - lights in eye space: positions transformed by the view (w = 1), directions by the view's 3×3
    ///   (w = 0) and *not* normalized (the shader does that); attenuation passed through;
    /// - slots at index ≥ count filled per [`Scene::unused_slots`] ([`DECOY_LIGHTS`] by default);
    /// - the material.
    ///
    /// Errors: [`ErrorKind::SingularModel`] when K does not exist; [`ErrorKind::OutsideDepthRange`] when a
    /// vertex's clip-space z (from the f32 matrices) is not inside [0, w] by [`DEPTH_MARGIN`], i.e. the
    /// geometry crosses the near or far plane (renderers may reject or clip such scenes differently), or
    /// [`ErrorKind::Placement`] when the model's scale or translation is what puts it there;
    /// [`ErrorKind::OutsideGuardBand`] when a vertex lands beyond [`crate::GUARD_BAND_PIXELS`];
    /// [`ErrorKind::OutsideF32`] when an f32 of the frame is not finite, or a vertex is farther than
    /// [`crate::MAX_SHADED_DISTANCE`] from a positional light; [`ErrorKind::Placement`] when it is that far
    /// from the eye. Each names the field to change (see `resolve_check`).
    pub fn frame(&self) -> Result<Frame, SceneError> {
        self.resolve(NormalMatrix::Specialised)
    }

    /// [`Scene::frame`] with K always computed by inverting M₃, rigid or not: what the `no-inverse`
    /// skip is tested and measured against.
    pub fn frame_inverting(&self) -> Result<Frame, SceneError> {
        self.resolve(NormalMatrix::Inverse)
    }

    /// Whether the model-view is a rotation and translation: the model's scale is exactly (1, 1, 1)
    /// (the view is rigid by construction and the rotation is built from an axis and an angle).
    pub fn rigid(&self) -> bool {
        self.model.scale == DVec3::ONE
    }

    fn resolve(&self, rule: NormalMatrix) -> Result<Frame, SceneError> {
        let view = self.camera.view();
        let model_view = view * self.model.matrix();
        let k = match rule {
            // (R⁻¹)ᵀ = R for a rotation: K is M₃ itself, and nothing can be singular.
            NormalMatrix::Specialised if self.rigid() => Ok(DMat3::from_mat4(model_view)),
            _ => normal_matrix(self.model.scale, model_view),
        };
        let k = k.map_err(|detail| SceneError {
            file: self.file.clone(),
            position: self.positions.scale,
            field: Some("model.scale".into()),
            kind: Box::new(ErrorKind::SingularModel { detail }),
        })?;
        let transforms = Transforms {
            model_view: mat4(model_view),
            projection: mat4(self.camera.projection(self.aspect())),
            normal_matrix: k.to_cols_array_2d().map(f32s),
        };
        let mesh = MeshData {
            positions: self.mesh.positions.iter().map(|p| f32s(p.to_array())).collect(),
            normals: self.mesh.normals.iter().map(|n| f32s(n.to_array())).collect(),
            indices: self.mesh.triangles.iter().flatten().copied().collect(),
            convex: self.mesh_spec.shape.convex(),
        };

        let mut lights = match self.unused_slots {
            UnusedSlots::Decoy => DECOY_LIGHTS,
            UnusedSlots::Zero => [ZERO_LIGHT; 4],
        };
        for (slot, light) in lights.iter_mut().zip(&self.lights) {
            let position = match light.kind {
                LightKind::Directional { direction } => (DMat3::from_mat4(view) * direction).extend(0.0),
                LightKind::Positional { position } => view.transform_point3(position).extend(1.0),
            };
            *slot = Light {
                position: f32s(position.to_array()),
                diffuse: f32s(light.diffuse.to_array()),
                specular: f32s(light.specular.to_array()),
                attenuation: f32s(light.attenuation.to_array()),
            };
        }
        let m = &self.material;
        let uniforms = Uniforms {
            transforms,
            lighting: Lighting { ambient: f32s(self.ambient.to_array()), count: self.lights.len() as u32, lights },
            material: Material {
                ambient: f32s(m.ambient.to_array()),
                diffuse: f32s(m.diffuse.to_array()),
                specular: f32s(m.specular.to_array()),
                shininess: m.shininess as f32,
            },
        };
        let frame = Frame { width: self.width, height: self.height, mesh, uniforms };
        self.check_frame(&frame)?;
        Ok(frame)
    }
}
