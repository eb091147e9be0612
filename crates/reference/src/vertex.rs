//! Stage 1, the vertex stage: object-space f32 vertices → window positions (f64, y down) and the
//! varyings the shading model needs.
//!
//! Input: [`scene::MeshData`], [`scene::Transforms`], the [`ShadeInputs`]. Output: per vertex one
//! [`ScreenVertex`] (with a fault if it cannot be rasterized) and one [`Varying`].

use glam::{DMat4, DVec4};
use lighting::{normalize_or_zero, Vector3};
use rayon::prelude::*;
use scene::{Frame, ShadingModel};

use crate::setup::{GUARD_BAND_SUBPIXELS, SUBPIXELS};
use crate::uniforms::ShadeInputs;
use crate::PhongNormal;

/// Vertices per rayon task: a vertex costs well under a microsecond, so smaller tasks only add overhead.
const VERTICES_PER_TASK: usize = 512;

/// Why a vertex cannot be rasterized (reported only if a triangle uses it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum VertexFault {
    /// Not w > 0 and 0 ≤ z ≤ w: the vertex is behind the eye or beyond the near or far plane.
    DepthRange,
    /// A clip coordinate is NaN or infinite.
    NonFinite,
    /// The snapped window position exceeds [`GUARD_BAND_SUBPIXELS`].
    GuardBand,
}

/// A vertex after the vertex stage.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ScreenVertex {
    /// Clip position P·M·(pos, 1).
    pub clip: [f64; 4],
    /// Window position in pixels (x right, y down, pixel centres at +0.5) and depth z/w.
    pub x: f64,
    pub y: f64,
    pub z: f64,
    /// 1 / w, for perspective-correct interpolation.
    pub inv_w: f64,
    /// round(x · 256), round(y · 256): the position snapped to 1/256 pixel.
    pub sx: i64,
    pub sy: i64,
    pub fault: Option<VertexFault>,
}

/// The values a vertex passes to the fragments, interpolated across triangles: for Phong
/// `[eye-space position M·(pos, 1).xyz, the normal of the PhongNormal reading (K·n normalized, K·n, or
/// n)]`; for Gouraud `[shade(p, normalize(K·n)), zero]`. Kept together so a fragment reads one place
/// per vertex.
pub(crate) type Varying<V> = [V; 2];

fn mat4(m: &[[f32; 4]; 4]) -> DMat4 {
    DMat4::from_cols_array_2d(&m.map(|c| c.map(f64::from)))
}

/// Window coordinates of clip position `c` in a `width × height` framebuffer:
/// x = (x/w · ½ + ½) · W, y = (½ − y/w · ½) · H, z = z/w.
pub(crate) fn screen_vertex(c: DVec4, width: u32, height: u32) -> ScreenVertex {
    let clip = c.to_array();
    let inv_w = 1.0 / c.w;
    let x = (c.x / c.w * 0.5 + 0.5) * f64::from(width);
    let y = (0.5 - c.y / c.w * 0.5) * f64::from(height);
    let z = c.z / c.w;
    let (fsx, fsy) = ((x * SUBPIXELS as f64).round(), (y * SUBPIXELS as f64).round());
    let fault = if !clip.iter().all(|v| v.is_finite()) {
        Some(VertexFault::NonFinite)
    } else if !(c.w > 0.0 && c.z >= 0.0 && c.z <= c.w) {
        Some(VertexFault::DepthRange)
    } else if !(fsx.abs() <= GUARD_BAND_SUBPIXELS as f64 && fsy.abs() <= GUARD_BAND_SUBPIXELS as f64) {
        Some(VertexFault::GuardBand)
    } else {
        None
    };
    let (sx, sy) = if fault.is_none() { (fsx as i64, fsy as i64) } else { (0, 0) };
    ScreenVertex { clip, x, y, z, inv_w, sx, sy, fault }
}

/// Runs the vertex stage over every vertex (`positions.len() == normals.len()` is checked by the
/// caller): p_eye = M·(pos, 1) and clip = P·p_eye in f64 from the f32 inputs, then the varyings.
pub(crate) fn run<V: Vector3>(
    frame: &Frame,
    inputs: &ShadeInputs<V>,
    model: ShadingModel,
    phong_normal: PhongNormal,
) -> (Vec<ScreenVertex>, Vec<Varying<V>>) {
    let m = mat4(&frame.uniforms.transforms.model_view);
    let p = mat4(&frame.uniforms.transforms.projection);
    let mesh = &frame.mesh;
    let mut screen = Vec::new();
    let mut varyings = Vec::new();
    mesh.positions
        .par_iter()
        .zip(&mesh.normals)
        .with_min_len(VERTICES_PER_TASK)
        .map(|(pos, normal)| {
            let [x, y, z] = pos.map(f64::from);
            let eye = m * DVec4::new(x, y, z, 1.0);
            let position = V::from_f64s(eye.truncate().to_array());
            let normal = V::from_f64s(normal.map(f64::from));
            let varying = match (model, phong_normal) {
                // No light: the colour is C_a ⊙ I_a whatever the normal, so none is computed.
                (ShadingModel::Gouraud, _) if !inputs.normals => [inputs.shade(position, V::ZERO), V::ZERO],
                (ShadingModel::Phong, _) if !inputs.normals => [position, V::ZERO],
                (ShadingModel::Gouraud, _) => {
                    [inputs.shade(position, normalize_or_zero(inputs.transform_normal(normal))), V::ZERO]
                }
                (ShadingModel::Phong, PhongNormal::NormalizedPerVertex) => {
                    [position, normalize_or_zero(inputs.transform_normal(normal))]
                }
                (ShadingModel::Phong, PhongNormal::Unnormalized) => [position, inputs.transform_normal(normal)],
                (ShadingModel::Phong, PhongNormal::ObjectSpace) => [position, normal],
            };
            (screen_vertex(p * eye, frame.width, frame.height), varying)
        })
        .unzip_into_vecs(&mut screen, &mut varyings);
    (screen, varyings)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_mapping_is_wgpu_framebuffer_space() {
        // NDC (−1, 1) is the top-left corner, (1, −1) the bottom-right; y grows downwards.
        let v = screen_vertex(DVec4::new(-2.0, 2.0, 1.0, 2.0), 8, 4);
        assert_eq!((v.x, v.y, v.z, v.inv_w), (0.0, 0.0, 0.5, 0.5));
        let v = screen_vertex(DVec4::new(0.25, -0.5, 0.0, 1.0), 8, 4);
        assert_eq!((v.x, v.y), (5.0, 3.0));
        assert_eq!((v.sx, v.sy), (5 * 256, 3 * 256));
        assert_eq!(v.fault, None);
    }

    #[test]
    fn faults() {
        let f = |c: DVec4| screen_vertex(c, 8, 8).fault;
        assert_eq!(f(DVec4::new(0.0, 0.0, 0.5, 0.0)), Some(VertexFault::DepthRange));
        assert_eq!(f(DVec4::new(0.0, 0.0, -0.1, 1.0)), Some(VertexFault::DepthRange));
        assert_eq!(f(DVec4::new(0.0, 0.0, 1.1, 1.0)), Some(VertexFault::DepthRange));
        assert_eq!(f(DVec4::new(f64::NAN, 0.0, 0.5, 1.0)), Some(VertexFault::NonFinite));
        assert_eq!(f(DVec4::new(1e9, 0.0, 0.5, 1.0)), Some(VertexFault::GuardBand));
        assert_eq!(f(DVec4::new(0.0, 0.0, 1.0, 1.0)), None);
    }
}
