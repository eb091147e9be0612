//! Invariants of the lecture's formulas, over random inputs.

use glam::{DMat3, DVec3, Mat3, Vec3};
use lighting::{normal_matrix, normalize, reflect_about, shade, Light, LightSource, Material, Terms};
use proptest::prelude::*;

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not tiny", |(x, y, z)| x * x + y * y + z * z > 1e-4)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

fn colour() -> impl Strategy<Value = DVec3> {
    (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

proptest! {
    /// N·S = 0 and S' = M S, N' = K N ⇒ N'·S' = 0: K = (M⁻¹)ᵀ keeps transformed normals perpendicular to
    /// transformed tangents, under rotation with non-uniform scale (where M itself would not).
    #[test]
    fn normal_matrix_keeps_normals_perpendicular(
        axis in unit(), angle in -3.0..3.0f64,
        sx in 0.05..20.0f64, sy in 0.05..20.0f64, sz in 0.05..20.0f64,
        n in unit(), t in unit(),
    ) {
        let tangent = (t - n * t.dot(n)).normalize_or_zero();
        prop_assume!(tangent != DVec3::ZERO);
        let m = DMat3::from_axis_angle(axis, angle) * DMat3::from_diagonal(DVec3::new(sx, sy, sz));
        let k = normal_matrix(m).unwrap();
        let (n2, s2) = ((k * n).normalize(), (m * tangent).normalize());
        prop_assert!(n2.dot(s2).abs() < 1e-12, "N'·S' = {}", n2.dot(s2));
    }

    /// R is unit length, R·N = L·N, and R + L = 2 (L·N) N is parallel to N.
    #[test]
    fn reflection_identities(l in unit(), n in unit()) {
        let r = reflect_about(l, n);
        prop_assert!((r.length() - 1.0).abs() < 1e-14);
        prop_assert!((r.dot(n) - l.dot(n)).abs() < 1e-14);
        prop_assert!((r + l).cross(n).length() < 1e-14);
    }

    /// Any finite non-zero vector normalizes to unit length, whatever its scale, in both precisions.
    #[test]
    fn normalize_is_unit_for_any_finite_nonzero(
        x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64, exp in -300i32..300,
    ) {
        let v = DVec3::new(x, y, z) * 10f64.powi(exp);
        prop_assume!(v != DVec3::ZERO && v.is_finite());
        let n = normalize(v).unwrap();
        prop_assert!((n.length() - 1.0).abs() < 1e-15, "{v} -> {n}");
        let v32 = Vec3::new(x as f32, y as f32, z as f32) * 10f32.powi(exp.clamp(-37, 37));
        if v32 != Vec3::ZERO && v32.is_finite() {
            prop_assert!((normalize(v32).unwrap().length() - 1.0).abs() < 1e-6);
        }
    }

    /// The colour is finite for every finite valid input (positional lights off the surface), in f64 and f32.
    #[test]
    fn shade_is_finite(
        p in (-10.0..10.0f64, -10.0..10.0f64, -20.0..-0.1f64), n in unit(),
        lpos in (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64), dir in unit(),
        c in colour(), k in (0.01..2.0f64, 0.0..2.0f64, 0.0..2.0f64), shininess in 1.0..500.0f64,
    ) {
        let p = DVec3::new(p.0, p.1, p.2);
        let lights = [
            Light { source: LightSource::Positional { position: DVec3::new(lpos.0, lpos.1, lpos.2), attenuation: [k.0, k.1, k.2] }, diffuse: c, specular: c },
            Light { source: LightSource::Directional { direction: dir }, diffuse: c, specular: c },
        ];
        let material = Material { ambient: c, diffuse: c, specular: c, shininess };
        let out = shade(p, n, c, &lights, &material, lighting::ReflectionModel::Phong, Terms::ALL);
        prop_assert!(out.is_finite(), "{out}");
        let f = |v: DVec3| v.as_vec3();
        let lights32 = [
            Light { source: LightSource::Positional { position: f(DVec3::new(lpos.0, lpos.1, lpos.2)), attenuation: [k.0 as f32, k.1 as f32, k.2 as f32] }, diffuse: f(c), specular: f(c) },
            Light { source: LightSource::Directional { direction: f(dir) }, diffuse: f(c), specular: f(c) },
        ];
        let material32 = Material { ambient: f(c), diffuse: f(c), specular: f(c), shininess: shininess as f32 };
        let out32 = shade(f(p), f(n), f(c), &lights32, &material32, lighting::ReflectionModel::Phong, Terms::ALL);
        prop_assert!(out32.is_finite(), "{out32}");
        // f32 and f64 agree to f32 rounding of the inputs (a few ulps, amplified by the exponent).
        prop_assert!((out32.as_dvec3() - out).abs().max_element() < 1e-3, "{out32} vs {out}");
    }

    /// f32 normal matrices agree with f64 ones for well-conditioned M.
    #[test]
    fn normal_matrix_f32_matches_f64(axis in unit(), angle in -3.0..3.0f64, s in (0.1..10.0f64, 0.1..10.0f64, 0.1..10.0f64)) {
        let m = DMat3::from_axis_angle(axis, angle) * DMat3::from_diagonal(DVec3::new(s.0, s.1, s.2));
        let k64 = normal_matrix(m).unwrap();
        let k32: Mat3 = normal_matrix(m.as_mat3()).unwrap();
        prop_assert!(k32.as_dmat3().abs_diff_eq(k64, 1e-4 * k64.to_cols_array().iter().fold(1.0f64, |a, b| a.max(b.abs()))));
    }
}
