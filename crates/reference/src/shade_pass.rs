//! Stage 4, the shading pass: one colour per pixel that has a winning fragment.
//!
//! Input: the winner's [`Triangle`] (its unsnapped float edge functions and 1/w), the vertex
//! [`Varying`]s and the [`ShadeInputs`]. Output: the pixel's RGBA (alpha 1, colour unclamped).
//!
//! Perspective-correct interpolation at the pixel centre (x, y): the screen-space barycentrics
//! λ_k = e_k(x, y) / A from the float edge functions e_k of the unsnapped window positions (A = Σ e_k),
//! then w_k = (λ_k / w_k) / Σ_j (λ_j / w_j), and a varying is Σ_k w_k · v_k. Snapping decides coverage
//! only.

use lighting::{normalize_or_zero, Real, Vector3};
use scene::ShadingModel;

use crate::setup::Triangle;
use crate::uniforms::ShadeInputs;
use crate::vertex::Varying;
use crate::PhongNormal;

/// The per-pixel evaluator: the one `lighting::shade` call per fragment (Phong) or the interpolation of
/// the per-vertex results (Gouraud).
pub(crate) struct Shader<'a, V: Vector3> {
    pub inputs: &'a ShadeInputs<V>,
    pub varyings: &'a [Varying<V>],
    pub model: ShadingModel,
    pub phong_normal: PhongNormal,
}

/// Perspective-correct weights of `t`'s raster-order vertices at window position (x, y):
/// w_k = (λ_k / w_k) / Σ_j (λ_j / w_j) with λ_k = e_k / A. The common factor 1/A cancels in the
/// renormalization, so it is not applied: w_k = (e_k / w_k) / Σ_j (e_j / w_j).
#[inline]
pub(crate) fn weights(t: &Triangle, x: f64, y: f64) -> [f64; 3] {
    let mu: [f64; 3] = std::array::from_fn(|k| t.float_edge(k, x, y) * t.inv_w[k]);
    let r = 1.0 / (mu[0] + mu[1] + mu[2]);
    mu.map(|m| m * r)
}

/// A fragment between interpolation and lighting: for Phong the eye-space point and unit normal, for
/// Gouraud the interpolated colour (in `p`; `n` unused).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Surface<V> {
    pub p: V,
    pub n: V,
}

impl<V: Vector3> Shader<'_, V> {
    /// Interpolates triangle `t`'s varyings at pixel (px, py): Phong p and n = normalize(interpolated
    /// normal, with K applied first for [`PhongNormal::ObjectSpace`]); Gouraud the colour.
    #[inline]
    pub fn interpolate(&self, t: &Triangle, px: u32, py: u32) -> Surface<V> {
        let w = weights(t, f64::from(px) + 0.5, f64::from(py) + 0.5).map(V::Real::from_f64);
        let [v0, v1, v2] = t.vertices.map(|v| &self.varyings[v as usize]);
        let lerp = |j: usize| v0[j] * w[0] + v1[j] * w[1] + v2[j] * w[2];
        match self.model {
            ShadingModel::Gouraud => Surface { p: lerp(0), n: V::ZERO },
            ShadingModel::Phong if !self.inputs.normals => Surface { p: lerp(0), n: V::ZERO },
            ShadingModel::Phong => {
                let mut n = lerp(1);
                if self.phong_normal == PhongNormal::ObjectSpace {
                    n = self.inputs.transform_normal(n);
                }
                Surface { p: lerp(0), n: normalize_or_zero(n) }
            }
        }
    }

    /// The pixel's RGBA: Phong lights the surface (`lighting::shade`), Gouraud passes the colour on.
    #[inline]
    pub fn colour(&self, s: Surface<V>) -> [f32; 4] {
        let c = match self.model {
            ShadingModel::Gouraud => s.p,
            ShadingModel::Phong => self.inputs.shade(s.p, s.n),
        };
        let [r, g, b] = c.to_array().map(|v| v.to_f64() as f32);
        [r, g, b, 1.0]
    }
}
