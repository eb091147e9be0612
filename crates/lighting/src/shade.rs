//! The Phong reflection model: ambient + Σ (diffuse + specular), the one `shade()` evaluated per vertex
//! (Gouraud) or per fragment (Phong).

use crate::light::attenuation;
use crate::{ambient, lambert, normalize_or_zero, phong_specular, Light, LightSource, Material, Real, Vector3};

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
/// with r = 2 (n·l) n − l. `lights` are the lights in use (the contract's `count` first slots). A
/// degenerate direction (zero `n`, or the light exactly at `p`) is taken as zero, so the terms that need
/// it vanish and the result stays finite.
pub fn shade<V: Vector3>(p: V, n: V, ambient_light: V, lights: &[Light<V>], material: &Material<V>, terms: Terms) -> V {
    let e = normalize_or_zero(-p);
    let mut colour = ambient(material.ambient, ambient_light);
    for light in lights {
        let (l, att) = match light.source {
            LightSource::Directional { direction } => (normalize_or_zero(-direction), V::Real::ONE),
            LightSource::Positional { position, attenuation: k } => {
                let to_light = position - p;
                let att = if terms.attenuation { attenuation(k, to_light.length()) } else { V::Real::ONE };
                (normalize_or_zero(to_light), att)
            }
        };
        let mut reflected = lambert(light.diffuse, material.diffuse, n, l);
        if terms.specular {
            reflected += phong_specular(light.specular, material.specular, n, l, e, material.shininess);
        }
        colour += reflected * att;
    }
    colour
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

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
        let c = shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::splat(0.2), &[], &material(), Terms::ALL);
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
        let c = shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::splat(0.2), &[light], &material(), Terms::ALL);
        let expected = DVec3::new(0.2, 0.0, 0.0) + (DVec3::splat(0.5) + DVec3::splat(0.25)) * 0.5;
        assert!((c - expected).length() < 1e-15, "{c} vs {expected}");
    }

    #[test]
    fn directional_light_ignores_attenuation_and_travel_direction_points_away() {
        let light = Light {
            source: LightSource::Directional { direction: DVec3::new(0.0, 0.0, -5.0) },
            diffuse: DVec3::ONE,
            specular: DVec3::ZERO,
        };
        let c = shade(DVec3::new(0.0, 0.0, -3.0), DVec3::Z, DVec3::ZERO, &[light], &material(), Terms::ALL);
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
        let full = shade(p, n, DVec3::splat(0.1), &[light], &material(), Terms::ALL);
        let lean = shade(p, n, DVec3::splat(0.1), &[light], &material(), Terms { specular: false, attenuation: false });
        assert_eq!(full, lean);
    }
}
