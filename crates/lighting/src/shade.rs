//! The colour equation: ambient + Σ (diffuse + specular) in the reflection model asked for, the one
//! `shade()` evaluated per vertex (Gouraud) or per fragment (Phong).

use crate::light::attenuation;
use crate::{
    ambient, blinn_phong_specular, lambert, normalize_or_zero, phong_specular, Light, LightSource, Material, Real,
    ReflectionModel, Vector3,
};

/// Which terms of the colour equation to evaluate. Skipping a term is only correct where it is exactly
/// zero (specular) or exactly one (attenuation) for the scene; then the result is bit-identical to
/// evaluating it, which is what lets a scene that needs less run less.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Terms {
    pub specular: bool,
    pub attenuation: bool,
}

impl Terms {
    pub const ALL: Terms = Terms { specular: true, attenuation: true };
}

/// The colour of the eye-space point `p` with unit normal `n`, exactly as the student contract states:
///
/// ```text
/// e = normalize(−p)
/// directional: l = normalize(−direction), att = 1
/// positional:  l = normalize(position − p), d = |position − p|, att = 1 / (kc + kl d + kq d²)
/// colour = C_a ⊙ I_a + Σ_j att_j (C_m,d ⊙ C_l,d max(n·l, 0) + [n·l > 0] C_m,s ⊙ C_l,s max(r·e, 0)ⁿ)
/// ```
///
/// with r = 2 (n·l) n − l, for the [`ReflectionModel::Phong`] the contract states; `model` replaces the
/// specular term by none ([`ReflectionModel::Lambert`]) or by Blinn's max(n·h, 0)ⁿ
/// ([`ReflectionModel::BlinnPhong`], [`blinn_phong_specular`]). `lights` are the lights in use (the
/// contract's `count` first slots).
///
/// Defined values where the formula has none, so the result is never NaN:
/// - a degenerate direction (zero `n`, or the light exactly at `p`) is taken as zero, so the terms that
///   need it vanish: a light exactly at `p` contributes nothing, whatever its attenuation;
/// - d is computed without overflow or underflow (see [`robust_length`]), so a light 1e-30 away is
///   attenuated by 1 / (kc + kl·1e-30 + …), not by 1 / kc;
/// - an attenuation that is infinite (kc = 0 and d so small that the denominator is 0 in the type) makes
///   the light's non-zero channels +∞ — the exact value exceeds the type — and leaves its zero
///   channels zero, instead of 0 · ∞ = NaN.
///
/// For finite results all three agree bit for bit with the plain formula.
pub fn shade<V: Vector3>(
    p: V,
    n: V,
    ambient_light: V,
    lights: &[Light<V>],
    material: &Material<V>,
    model: ReflectionModel,
    terms: Terms,
) -> V {
    let e = normalize_or_zero(-p);
    let mut colour = ambient(material.ambient, ambient_light);
    for light in lights {
        let (l, att) = match light.source {
            LightSource::Directional { direction } => (normalize_or_zero(-direction), V::Real::ONE),
            LightSource::Positional { position, attenuation: k } => {
                let to_light = position - p;
                let att = if terms.attenuation { attenuation(k, robust_length(to_light)) } else { V::Real::ONE };
                (normalize_or_zero(to_light), att)
            }
        };
        let mut reflected = lambert(light.diffuse, material.diffuse, n, l);
        if terms.specular {
            let (c_l, c_m, shininess) = (light.specular, material.specular, material.shininess);
            match model {
                ReflectionModel::Lambert => {}
                ReflectionModel::Phong => reflected += phong_specular(c_l, c_m, n, l, e, shininess),
                ReflectionModel::BlinnPhong => reflected += blinn_phong_specular(c_l, c_m, n, l, e, shininess),
            }
        }
        let [r, g, b] = reflected.to_array();
        // 0 · att is 0 even for att = ∞; otherwise exactly reflected · att.
        let times_att = |c: V::Real| if c == V::Real::ZERO { c } else { c * att };
        colour += V::new(times_att(r), times_att(g), times_att(b));
    }
    colour
}

/// |v| = 2^e · |v · 2^−e|, e the exponent of v's largest component: the power-of-two scaling is exact,
/// so this is bit-identical to the naive √(v·v) wherever that neither overflows nor underflows, and
/// finite and correct wherever |v| itself is representable (f32: |v| from 1e-45 to 3e38, not only
/// 1e-19 to 1.8e19).
pub fn robust_length<V: Vector3>(v: V) -> V::Real {
    let [x, y, z] = v.to_array();
    let e = x.abs().max(y.abs()).max(z.abs()).exponent();
    let scaled = crate::normal::unit_binade(v);
    scaled.dot(scaled).sqrt().scale_pow2(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec3, Vec3};

    const PHONG: ReflectionModel = ReflectionModel::Phong;

    fn material() -> Material<DVec3> {
        Material {
            ambient: DVec3::new(1.0, 0.0, 0.0),
            diffuse: DVec3::new(0.5, 0.5, 0.5),
            specular: DVec3::new(0.25, 0.25, 0.25),
            shininess: 2.0,
        }
    }

    #[test]
    fn ambient_only_is_the_lecture_example() {
        let c = shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::splat(0.2), &[], &material(), PHONG, Terms::ALL);
        assert_eq!(c, DVec3::new(0.2, 0.0, 0.0));
    }

    #[test]
    fn positional_light_sums_all_terms() {
        // p on the view axis, n facing the eye, light at distance 2 straight up the normal: n·l = 1,
        // r = n, e = n so r·e = 1; att = 1/(0 + 1·2 + 0) = 0.5.
        let light = Light {
            source: LightSource::Positional { position: DVec3::new(0.0, 0.0, -1.0), attenuation: [0.0, 1.0, 0.0] },
            diffuse: DVec3::ONE,
            specular: DVec3::ONE,
        };
        let c =
            shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::splat(0.2), &[light], &material(), PHONG, Terms::ALL);
        let expected = DVec3::new(0.2, 0.0, 0.0) + (DVec3::splat(0.5) + DVec3::splat(0.25)) * 0.5;
        assert!((c - expected).length() < 1e-15, "{c} vs {expected}");
    }

    #[test]
    fn the_reflection_models_differ_only_in_the_specular_term() {
        // Eye on the view axis at p = (0, 0, −3): e = +z; n = +z; a directional light travelling along
        // (−0.6, 0, −0.8), so l = (0.6, 0, 0.8) and n·l = 0.8. Phong: r = (−0.6, 0, 0.8), r·e = 0.8;
        // Blinn: h = normalize(0.6, 0, 1.8), n·h = √0.9. Shininess 2, C_s = 0.25, C_d = 0.5, C_a ⊙ I_a = (0.2, 0, 0).
        let light = Light {
            source: LightSource::Directional { direction: DVec3::new(-0.6, 0.0, -0.8) },
            diffuse: DVec3::ONE,
            specular: DVec3::ONE,
        };
        let at = |model| {
            shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::splat(0.2), &[light], &material(), model, Terms::ALL)
        };
        let lambert = DVec3::new(0.2, 0.0, 0.0) + DVec3::splat(0.5 * 0.8);
        assert!((at(ReflectionModel::Lambert) - lambert).length() < 1e-15, "{}", at(ReflectionModel::Lambert));
        assert!((at(PHONG) - (lambert + DVec3::splat(0.25 * 0.64))).length() < 1e-15, "{}", at(PHONG));
        let blinn = at(ReflectionModel::BlinnPhong);
        assert!((blinn - (lambert + DVec3::splat(0.25 * 0.9))).length() < 1e-15, "{blinn}");
        // Lambert is Phong with a black specular material, bit for bit.
        let matte = Material { specular: DVec3::ZERO, ..material() };
        let phong_matte =
            shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::splat(0.2), &[light], &matte, PHONG, Terms::ALL);
        assert_eq!(at(ReflectionModel::Lambert), phong_matte);
    }

    #[test]
    fn directional_light_ignores_attenuation_and_travel_direction_points_away() {
        let light = Light {
            source: LightSource::Directional { direction: DVec3::new(0.0, 0.0, -5.0) },
            diffuse: DVec3::ONE,
            specular: DVec3::ZERO,
        };
        let c = shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::ZERO, &[light], &material(), PHONG, Terms::ALL);
        assert_eq!(c, DVec3::splat(0.5));
    }

    #[test]
    fn skipping_terms_that_vanish_changes_no_bit() {
        let light = Light {
            source: LightSource::Positional { position: DVec3::new(1.0, 2.0, 0.5), attenuation: [1.0, 0.0, 0.0] },
            diffuse: DVec3::new(0.3, 0.2, 0.1),
            specular: DVec3::ZERO,
        };
        let p = DVec3::new(0.1, -0.2, -2.0);
        let n = DVec3::new(0.2, 0.3, 0.9).normalize();
        let full = shade(p, n, DVec3::splat(0.1), &[light], &material(), PHONG, Terms::ALL);
        let lean =
            shade(p, n, DVec3::splat(0.1), &[light], &material(), PHONG, Terms { specular: false, attenuation: false });
        assert_eq!(full, lean);
    }

    #[test]
    fn a_light_on_the_surface_or_too_close_for_the_type_gives_no_nan() {
        // 1/d attenuation (kc = 0), the light exactly at p: l = 0 and att = 1/0 = ∞; the light adds nothing.
        let p = DVec3::new(0.0, 0.0, -3.0);
        let at = |position: DVec3| Light {
            source: LightSource::Positional { position, attenuation: [0.0, 1.0, 0.0] },
            diffuse: DVec3::new(1.0, 0.0, 1.0),
            specular: DVec3::ZERO,
        };
        let c = shade(p, DVec3::Z, DVec3::splat(0.2), &[at(p)], &material(), PHONG, Terms::ALL);
        assert_eq!(c, DVec3::new(0.2, 0.0, 0.0));
        // f32, the light 1e-30 above p: √(d·d) underflowed to 0 (att = ∞, 0 · ∞ = NaN in the green
        // channel); now d = 1e-30 and att = 1e30, finite. (p at the origin, so that p + 1e-30 is not p.)
        let light = Light {
            source: LightSource::Positional { position: Vec3::ZERO, attenuation: [0.0, 1.0, 0.0] },
            diffuse: Vec3::new(1.0, 0.0, 1.0),
            specular: Vec3::ZERO,
        };
        let m32 = Material { ambient: Vec3::X, diffuse: Vec3::splat(0.5), specular: Vec3::ZERO, shininess: 2.0 };
        let p32 = Vec3::ZERO;
        let above = Light {
            source: LightSource::Positional { position: p32 + Vec3::Z * 1e-30, attenuation: [0.0, 1.0, 0.0] },
            ..light
        };
        let c = shade(p32, Vec3::Z, Vec3::ZERO, &[above], &m32, PHONG, Terms::ALL);
        assert_eq!(c.to_array(), [0.5 * (1.0 / 1e-30f32), 0.0, 0.5 * (1.0 / 1e-30f32)]);
        // kq only, the light 1.4e-45 (f32's smallest subnormal) away: d² rounds to 0 in the type, so
        // att = ∞ (the exact 5e89 exceeds f32); the channels the light reaches are +∞, the others 0.
        let touching = Light {
            source: LightSource::Positional { position: p32 + Vec3::Z * 1e-45, attenuation: [0.0, 0.0, 1.0] },
            ..light
        };
        let c = shade(p32, Vec3::Z, Vec3::ZERO, &[touching], &m32, PHONG, Terms::ALL);
        assert_eq!(c.to_array(), [f32::INFINITY, 0.0, f32::INFINITY]);
    }

    #[test]
    fn robust_length_is_the_naive_length_where_that_works() {
        for v in [DVec3::new(3.0, 4.0, 12.0), DVec3::new(0.1, -0.2, 0.3), DVec3::new(1e-3, 7.0, -2.5)] {
            assert_eq!(robust_length(v), v.length());
        }
        assert_eq!(robust_length(Vec3::new(3e-30, 4e-30, 0.0)), 5e-30);
        assert_eq!(robust_length(Vec3::new(3e30, 0.0, 4e30)), 5e30);
        assert_eq!(robust_length(DVec3::ZERO), 0.0);
    }
}
