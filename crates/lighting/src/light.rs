//! Light sources ("Fonte de Luz": posicional, direcional) and materials, in eye space.

use crate::{Real, Vector3};

/// Where light comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightSource<V: Vector3> {
    /// Light travelling in `direction` (eye space, any non-zero length): L = normalize(−direction), no
    /// attenuation.
    Directional { direction: V },
    /// A point light at `position` (eye space) attenuated by 1 / (kc + kl·d + kq·d²), `attenuation` =
    /// [kc, kl, kq]. The lecture's "inversely proportional to distance" is [0, 1, 0].
    Positional { position: V, attenuation: [V::Real; 3] },
}

/// One light: its source and the colours C_l of its diffuse and specular terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light<V: Vector3> {
    pub source: LightSource<V>,
    pub diffuse: V,
    pub specular: V,
}

/// A surface's response: C (ambient), C_m of the diffuse and specular terms, and the shininess n ≥ 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material<V: Vector3> {
    pub ambient: V,
    pub diffuse: V,
    pub specular: V,
    pub shininess: V::Real,
}

/// The attenuation factor att = 1 / (kc + kl·d + kq·d²) of a positional light at distance d, with
/// `k` = [kc, kl, kq]. Infinite where the denominator is zero (e.g. [0, 1, 0] at d = 0); callers keep
/// lights off surfaces.
pub fn attenuation<T: Real>(k: [T; 3], d: T) -> T {
    T::ONE / (k[0] + k[1] * d + k[2] * d * d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attenuation_values() {
        assert_eq!(attenuation([0.0, 1.0, 0.0], 4.0), 0.25);
        assert_eq!(attenuation([1.0, 0.0, 0.0], 123.0), 1.0);
        assert_eq!(attenuation([1.0, 0.5, 0.25], 2.0), 1.0 / 3.0);
    }
}
