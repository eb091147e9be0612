//! The lecture's terms: reflection, ambient, Lambert diffuse, Phong specular (and Blinn's variant of it).

use crate::{normalize_or_zero, Real, Vector3};

fn debug_assert_unit<V: Vector3>(v: V, what: &str) {
    debug_assert!(
        (v.dot(v).to_f64() - 1.0).abs() < 1e-3 || v == V::ZERO,
        "{what} must be unit length (or zero), got {v:?}"
    );
}

/// The reflection of L about N: R = 2 (L·N) N − L ("Calculando o raio de reflexão").
///
/// `l` points from the surface to the light and `n` is the unit normal; R is the direction the light
/// leaves in, unit length when L is. Identities: R·N = L·N, and R + L = 2 (L·N) N is parallel to N.
pub fn reflect_about<V: Vector3>(l: V, n: V) -> V {
    debug_assert_unit(n, "n");
    n * (V::Real::TWO * l.dot(n)) - l
}

/// The ambient term R(i) = C(i) · I_a(i) for i ∈ {r, g, b}: the material's ambient colour C times the
/// scene's ambient light I_a, per channel. The lecture's example: [1, 0, 0] ⊙ [0.2, 0.2, 0.2] = [0.2, 0, 0].
pub fn ambient<V: Vector3>(c: V, i_a: V) -> V {
    c * i_a
}

/// Lambert's diffuse term F = C_l ⊙ C_m · max(N·L, 0), with N the unit normal and L the unit direction
/// from the surface to the light (the lecture writes −L·N with L pointing towards the surface).
/// Light arriving from behind the surface (N·L < 0) contributes nothing.
pub fn lambert<V: Vector3>(c_l: V, c_m: V, n: V, l: V) -> V {
    debug_assert_unit(n, "n");
    debug_assert_unit(l, "l");
    c_l * c_m * n.dot(l).max(V::Real::ZERO)
}

/// Phong's specular term F_s = C_l ⊙ C_m · max(R·E, 0)ⁿ, R = [`reflect_about`]`(L, N)`, E the unit
/// direction from the surface to the eye, n the shininess (≥ 1).
///
/// Guarded by N·L > 0: a light behind the surface has no highlight, even where R·E > 0 (the mistake a
/// grazing view of a back-lit face exposes).
pub fn phong_specular<V: Vector3>(c_l: V, c_m: V, n: V, l: V, e: V, shininess: V::Real) -> V {
    debug_assert_unit(e, "e");
    if n.dot(l) > V::Real::ZERO {
        let r = reflect_about(l, n);
        c_l * c_m * r.dot(e).max(V::Real::ZERO).powf(shininess)
    } else {
        V::ZERO
    }
}

/// Blinn's specular term F_s = C_l ⊙ C_m · max(N·H, 0)ⁿ with the half vector H = normalize(L + E):
/// the highlight Blinn–Phong courses teach in place of Phong's R·E (for a Phong assignment it is the
/// known mistake `blinn-half-vector`). Same conventions and the same N·L > 0 guard as
/// [`phong_specular`]; H is zero (no highlight) where L = −E exactly.
pub fn blinn_phong_specular<V: Vector3>(c_l: V, c_m: V, n: V, l: V, e: V, shininess: V::Real) -> V {
    debug_assert_unit(e, "e");
    if n.dot(l) > V::Real::ZERO {
        let h = normalize_or_zero(l + e);
        c_l * c_m * n.dot(h).max(V::Real::ZERO).powf(shininess)
    } else {
        V::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn lecture_ambient_example() {
        assert_eq!(ambient(DVec3::new(1.0, 0.0, 0.0), DVec3::splat(0.2)), DVec3::new(0.2, 0.0, 0.0));
    }

    #[test]
    fn reflection_identities() {
        let n = DVec3::Z;
        let l = DVec3::new(0.6, 0.0, 0.8);
        let r = reflect_about(l, n);
        assert!((r - DVec3::new(-0.6, 0.0, 0.8)).length() < 1e-15, "{r}");
        assert!((r.length() - 1.0).abs() < 1e-15);
        assert!((r.dot(n) - l.dot(n)).abs() < 1e-15);
        assert!((r + l).cross(n).length() < 1e-15);
    }

    #[test]
    fn lambert_is_the_cosine_law() {
        let l = DVec3::new(0.0, 0.6, 0.8);
        let f = lambert(DVec3::new(1.0, 0.5, 0.25), DVec3::new(0.5, 1.0, 1.0), DVec3::Z, l);
        assert!((f - DVec3::new(0.4, 0.4, 0.2)).length() < 1e-15, "{f}");
        assert_eq!(lambert(DVec3::ONE, DVec3::ONE, DVec3::Z, -l), DVec3::ZERO);
    }

    #[test]
    fn specular_peaks_along_the_mirror_direction_and_is_guarded() {
        let n = DVec3::Z;
        let l = DVec3::new(0.6, 0.0, 0.8);
        let mirror = DVec3::new(-0.6, 0.0, 0.8);
        assert_eq!(phong_specular(DVec3::ONE, DVec3::splat(0.5), n, l, mirror, 40.0), DVec3::splat(0.5));
        // cos β = R·E = 0.8 for E = +z: (0.8)² at n = 2.
        let s = phong_specular(DVec3::ONE, DVec3::ONE, n, l, DVec3::Z, 2.0);
        assert!((s - DVec3::splat(0.64)).length() < 1e-15, "{s}");
        // Light behind the surface: no highlight although R·E = 0.8 > 0 would give one.
        let behind = DVec3::new(0.6, 0.0, -0.8);
        assert!(reflect_about(behind, n).dot(DVec3::new(-0.6, 0.0, -0.8)) > 0.0);
        assert_eq!(phong_specular(DVec3::ONE, DVec3::ONE, n, behind, DVec3::new(-0.6, 0.0, -0.8), 2.0), DVec3::ZERO);
    }

    #[test]
    fn blinns_highlight_is_the_half_vectors_cosine_and_is_guarded() {
        let n = DVec3::Z;
        let l = DVec3::new(0.6, 0.0, 0.8);
        // E on the mirror direction: H = normalize(L + E) = N, the highlight's peak, as for Phong.
        let mirror = DVec3::new(-0.6, 0.0, 0.8);
        assert_eq!(blinn_phong_specular(DVec3::ONE, DVec3::splat(0.5), n, l, mirror, 40.0), DVec3::splat(0.5));
        // E = +z: L + E = (0.6, 0, 1.8), |L + E| = √3.6, N·H = 1.8/√3.6 = √0.9; squared at n = 2: 0.9
        // (Phong's R·E is 0.8 here, 0.64 squared: Blinn's lobe is wider at the same n).
        let s = blinn_phong_specular(DVec3::ONE, DVec3::ONE, n, l, DVec3::Z, 2.0);
        assert!((s - DVec3::splat(0.9)).length() < 1e-15, "{s}");
        let behind = DVec3::new(0.6, 0.0, -0.8);
        assert_eq!(blinn_phong_specular(DVec3::ONE, DVec3::ONE, n, behind, DVec3::Z, 2.0), DVec3::ZERO);
        // L = −E: no half vector, no highlight (and no NaN).
        let grazing = DVec3::new(1.0, 0.0, 0.0);
        assert_eq!(
            blinn_phong_specular(DVec3::ONE, DVec3::ONE, DVec3::new(0.6, 0.0, 0.8), grazing, -grazing, 2.0),
            DVec3::ZERO
        );
    }
}
