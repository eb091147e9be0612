//! Stage 4, the shading pass: one colour per pixel that has a winning fragment.
//!
//! Input: the winner's [`Triangle`] (its unsnapped float edge functions and 1/w), the vertex
//! [`Varyings`] and the [`ShadeInputs`]. Output: the pixel's RGBA (alpha 1, colour unclamped).
//!
//! Perspective-correct interpolation at the pixel centre (x, y): the screen-space barycentrics
//! λ_k = e_k(x, y) / A from the float edge functions of the unsnapped window positions, then
//! w_k = (λ_k / w_k) / Σ_j (λ_j / w_j), and a varying is Σ_k w_k · v_k. Snapping decides coverage only.

use lighting::{normalize_or_zero, Real, Vector3};
use scene::ShadingModel;

use crate::setup::Triangle;
use crate::uniforms::ShadeInputs;
use crate::vertex::Varyings;
use crate::PhongNormal;

/// The per-pixel evaluator: the one `lighting::shade` call per fragment (Phong) or the interpolation of
/// the per-vertex results (Gouraud).
pub(crate) struct Shader<'a, V: Vector3> {
    pub inputs: &'a ShadeInputs<V>,
    pub varyings: &'a Varyings<V>,
    pub model: ShadingModel,
    pub phong_normal: PhongNormal,
}

/// Perspective-correct weights of `t`'s raster-order vertices at window position (x, y).
#[inline]
pub(crate) fn weights(t: &Triangle, x: f64, y: f64) -> [f64; 3] {
    let mu: [f64; 3] = std::array::from_fn(|k| t.float_edge(k, x, y) * t.inv_area * t.inv_w[k]);
    let sum = mu[0] + mu[1] + mu[2];
    mu.map(|m| m / sum)
}

impl<V: Vector3> Shader<'_, V> {
    /// The colour of triangle `t`'s fragment at pixel (px, py).
    #[inline]
    pub fn colour(&self, t: &Triangle, px: u32, py: u32) -> [f32; 4] {
        let w = weights(t, f64::from(px) + 0.5, f64::from(py) + 0.5).map(V::Real::from_f64);
        let [i0, i1, i2] = t.vertices.map(|v| v as usize);
        let lerp = |v: &[V]| v[i0] * w[0] + v[i1] * w[1] + v[i2] * w[2];
        let c = match self.model {
            ShadingModel::Gouraud => lerp(&self.varyings.colour),
            ShadingModel::Phong => {
                let p = lerp(&self.varyings.position);
                let mut n = lerp(&self.varyings.normal);
                if self.phong_normal == PhongNormal::ObjectSpace {
                    n = self.inputs.transform_normal(n);
                }
                self.inputs.shade(p, normalize_or_zero(n))
            }
        };
        let [r, g, b] = c.to_array().map(|v| v.to_f64() as f32);
        [r, g, b, 1.0]
    }
}
