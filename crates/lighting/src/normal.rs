//! Normals: normalization that never returns NaN, face normals by the cross product, and vertex normals
//! for shared vertices by averaging ("Calculando o vetor normal (vértices compartilhados)").

use crate::{Real, Vector3};

/// Why a vector has no direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Degenerate {
    /// Every component is zero (e.g. the cross product of parallel edges, or normals that cancel).
    #[error("the vector is zero, so it has no direction")]
    Zero,
    /// A component is NaN or infinite.
    #[error("the vector has a NaN or infinite component")]
    NonFinite,
}

/// v / ‖v‖, computed without overflow or underflow: v is first divided by its largest component
/// magnitude m, so the squared length lies in [1, 3] whatever the scale of v (1e-300 or 1e300 both work).
///
/// Returns [`Degenerate::Zero`] for the zero vector and [`Degenerate::NonFinite`] for NaN/∞ components;
/// it never returns NaN.
pub fn normalize<V: Vector3>(v: V) -> Result<V, Degenerate> {
    let [x, y, z] = v.to_array();
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return Err(Degenerate::NonFinite);
    }
    let m = x.abs().max(y.abs()).max(z.abs());
    if m == V::Real::ZERO {
        return Err(Degenerate::Zero);
    }
    let scaled = V::new(x / m, y / m, z / m);
    let length = scaled.dot(scaled).sqrt();
    Ok(scaled * (V::Real::ONE / length))
}

/// [`normalize`], with the documented result zero for a degenerate vector. Shading uses it where a
/// direction may legitimately vanish (e.g. interpolated normals that cancel): a zero direction makes
/// every dot product zero, so the lighting terms that depend on it vanish instead of turning NaN.
pub fn normalize_or_zero<V: Vector3>(v: V) -> V {
    normalize(v).unwrap_or(V::ZERO)
}

/// The unit normal of triangle ABC: N = normalize((B − A) × (C − A)). It points towards the side from
/// which A, B, C appear counter-clockwise (right-hand rule).
///
/// Each edge is first scaled by a power of two that brings its largest component into [1, 2): exact,
/// and [`normalize`] divides by the largest component anyway, so the result is bit-identical to the
/// plain formula wherever that neither overflows nor underflows — and still right where it would
/// (f32 edges beyond ~1e19 or below ~1e-19, whose products leave f32's range).
///
/// Errors with [`Degenerate::Zero`] when the computed cross product vanishes: for repeated vertices,
/// for collinear ones whose edges are exact, and for triangles so flat (sin of the angle at A below a
/// few ε) that rounding leaves no direction — where rounding leaves one instead, it is noise. Errors
/// with [`Degenerate::NonFinite`] for an edge that is not finite (e.g. B − A overflowing).
pub fn face_normal<V: Vector3>(a: V, b: V, c: V) -> Result<V, Degenerate> {
    normalize(unit_binade(b - a).cross(unit_binade(c - a)))
}

/// v · 2^−e, e the exponent of v's largest |component|, so that component lies in [1, 2). Exact (v's
/// direction is kept to the bit); v unchanged when zero or not finite.
pub(crate) fn unit_binade<V: Vector3>(v: V) -> V {
    let [x, y, z] = v.to_array();
    let e = x.abs().max(y.abs()).max(z.abs()).exponent();
    V::new(x.scale_pow2(-e), y.scale_pow2(-e), z.scale_pow2(-e))
}

/// How the face normals around a shared vertex are weighted before normalizing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum NormalWeighting {
    /// The lecture's rule: N = N1 + N2 + … of the unit face normals, then normalize.
    #[default]
    Unweighted,
    /// Each face normal weighted by the triangle's area (the unnormalized cross product): large faces dominate.
    Area,
    /// Each unit face normal weighted by the triangle's angle at the vertex: independent of how a face
    /// is split into triangles.
    Angle,
}

/// The normal of every vertex, from the triangles that share it: the weighted sum of their face normals
/// (see [`NormalWeighting`]), normalized. A degenerate triangle contributes nothing.
///
/// The positions are first scaled by one power of two that brings the mesh's largest coordinate into
/// [1, 2): exact, and every step after it (edge differences, cross products, their sums, [`normalize`]'s
/// division by the largest component) is invariant under it, so the result is bit-identical to the plain
/// formula wherever that neither overflows nor underflows — and still right where it would (f32 meshes
/// beyond ~1e19 or below ~1e-19, whose edge products leave f32's range). A triangle far smaller than
/// the mesh, whose cross product still underflows to zero, gets its direction from [`face_normal`]
/// (under `Area` weighting it weighs nothing).
///
/// Entry i is [`Degenerate::Zero`] when vertex i is used by no (non-degenerate) triangle or its face
/// normals cancel. Indices out of range are skipped (the caller validates meshes).
pub fn vertex_normals<V: Vector3>(
    positions: &[V],
    triangles: &[[u32; 3]],
    weighting: NormalWeighting,
) -> Vec<Result<V, Degenerate>> {
    let largest = positions
        .iter()
        .flat_map(|p| p.to_array())
        .filter(|x| x.is_finite())
        .fold(V::Real::ZERO, |m, x| m.max(x.abs()));
    let shift = -largest.exponent();
    let scale = |v: V| {
        let [x, y, z] = v.to_array();
        V::new(x.scale_pow2(shift), y.scale_pow2(shift), z.scale_pow2(shift))
    };
    let mut sums = vec![V::ZERO; positions.len()];
    for tri in triangles {
        let Some(p) = tri.iter().map(|&i| positions.get(i as usize).map(|&v| scale(v))).collect::<Option<Vec<V>>>()
        else {
            continue;
        };
        let cross = (p[1] - p[0]).cross(p[2] - p[0]);
        let unit = match normalize(cross) {
            Ok(unit) => unit,
            Err(Degenerate::Zero) if weighting != NormalWeighting::Area => {
                let Ok(unit) = face_normal(p[0], p[1], p[2]) else { continue };
                unit
            }
            Err(_) => continue,
        };
        for corner in 0..3 {
            let weighted = match weighting {
                NormalWeighting::Unweighted => unit,
                NormalWeighting::Area => cross,
                NormalWeighting::Angle => {
                    let u = normalize_or_zero(p[(corner + 1) % 3] - p[corner]);
                    let w = normalize_or_zero(p[(corner + 2) % 3] - p[corner]);
                    unit * u.dot(w).max(-V::Real::ONE).min(V::Real::ONE).acos()
                }
            };
            sums[tri[corner] as usize] += weighted;
        }
    }
    sums.into_iter().map(normalize).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec3, Vec3};

    #[test]
    fn lecture_cross_product_gives_unit_z() {
        // The lecture's example: v1 = B − A and v2 = C − A in the xy plane give v1 × v2 = (0, 0, 1).
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        assert_eq!((b - a).cross(c - a), DVec3::new(0.0, 0.0, 1.0));
        assert_eq!(face_normal(a, b, c), Ok(DVec3::Z));
    }

    #[test]
    fn normalize_survives_extreme_scales() {
        for s in [1e-300, 1e-160, 1.0, 1e160, 1e300] {
            let n = normalize(DVec3::new(3.0 * s, 0.0, 4.0 * s)).unwrap();
            assert!((n - DVec3::new(0.6, 0.0, 0.8)).length() < 1e-15, "scale {s}: {n}");
        }
        let n = normalize(Vec3::new(1e-40, 1e-40, 0.0)).unwrap();
        assert!((n.length() - 1.0).abs() < 1e-6, "{n}");
        assert_eq!(normalize(DVec3::ZERO), Err(Degenerate::Zero));
        assert_eq!(normalize(DVec3::new(f64::NAN, 0.0, 1.0)), Err(Degenerate::NonFinite));
        assert_eq!(normalize(DVec3::new(f64::INFINITY, 0.0, 1.0)), Err(Degenerate::NonFinite));
        assert_eq!(normalize_or_zero(DVec3::ZERO), DVec3::ZERO);
    }

    #[test]
    fn shared_vertex_normal_is_the_lectures_sum() {
        // Two faces meeting at a right angle along the x axis: N1 = +z, N2 = +y; the shared vertices get
        // N = normalize(N1 + N2) = (0, 1/√2, 1/√2) in every weighting (equal areas and angles).
        let p = [DVec3::ZERO, DVec3::X, DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, 0.0, -1.0)];
        let tris = [[0, 2, 1], [0, 1, 3]];
        // Face 0 = (0, 2, 1): (B−A)×(C−A) = (0,−1,0)×(1,0,0) = (0,0,1). Face 1 = (0, 1, 3): (1,0,0)×(0,0,−1) = (0,1,0).
        for w in [NormalWeighting::Unweighted, NormalWeighting::Area] {
            let n = vertex_normals(&p, &tris, w);
            let h = std::f64::consts::FRAC_1_SQRT_2;
            assert!((n[0].unwrap() - DVec3::new(0.0, h, h)).length() < 1e-15, "{w:?}: {:?}", n[0]);
            assert_eq!(n[2], Ok(DVec3::Z));
            assert_eq!(n[3], Ok(DVec3::Y));
        }
        assert_eq!(vertex_normals(&[DVec3::ZERO], &[], NormalWeighting::Unweighted)[0], Err(Degenerate::Zero));
    }

    #[test]
    fn weightings_differ_where_they_should() {
        // A vertex shared by a big face (normal +z) and a small one (normal +x), both right triangles
        // with their right angle at the vertex: area weighting leans to +z, angle and unweighted do not.
        let p = [DVec3::ZERO, DVec3::new(4.0, 0.0, 0.0), DVec3::new(0.0, 4.0, 0.0), DVec3::new(0.0, 0.0, -1.0)];
        let tris = [[0, 1, 2], [0, 2, 3]];
        let un = vertex_normals(&p, &tris, NormalWeighting::Unweighted)[0].unwrap();
        let area = vertex_normals(&p, &tris, NormalWeighting::Area)[0].unwrap();
        let angle = vertex_normals(&p, &tris, NormalWeighting::Angle)[0].unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((un - DVec3::new(-h, 0.0, h)).length() < 1e-15, "{un}");
        assert!((angle - un).length() < 1e-15, "{angle}");
        // Areas 8 and 2: normalize(8 z − 2 x).
        assert!((area - DVec3::new(-2.0, 0.0, 8.0).normalize()).length() < 1e-15, "{area}");
    }

    #[test]
    fn face_normal_of_huge_and_tiny_f32_triangles() {
        // The plain cross product of 1e30 edges is 1e60, beyond f32 (Err(NonFinite) before the edges
        // were rescaled); of 1e-30 edges, 1e-60, which flushes to zero (Err(Zero)).
        for s in [1e-30f32, 1e-20, 1.0, 1e20, 1e30] {
            let n = face_normal(Vec3::ZERO, Vec3::X * s, Vec3::new(0.0, s, 0.0)).unwrap();
            assert_eq!(n, Vec3::Z, "scale {s}");
        }
        // Bit-identical to the plain formula in range.
        let (a, b, c) = (DVec3::new(0.1, 0.2, 0.3), DVec3::new(1.7, -0.4, 0.2), DVec3::new(-0.3, 0.9, 1.1));
        assert_eq!(face_normal(a, b, c), normalize((b - a).cross(c - a)));
        assert_eq!(face_normal(DVec3::ZERO, DVec3::X, DVec3::X * 2.0), Err(Degenerate::Zero));
        assert_eq!(face_normal(DVec3::X * -f64::MAX, DVec3::X * f64::MAX, DVec3::Y), Err(Degenerate::NonFinite));
    }

    #[test]
    fn vertex_normals_of_huge_and_tiny_f32_meshes() {
        // A quad of two triangles in the xy plane, at scales whose edge products leave f32's range.
        let quad = [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
        let triangles = [[0, 1, 2], [0, 2, 3]];
        for scale in [1e-30f32, 1e-20, 1.0, 1e20, 1e30] {
            let positions: Vec<Vec3> = quad.iter().map(|p| Vec3::from_array(*p) * scale).collect();
            for weighting in [NormalWeighting::Unweighted, NormalWeighting::Area, NormalWeighting::Angle] {
                let normals = vertex_normals(&positions, &triangles, weighting);
                assert!(normals.iter().all(|n| *n == Ok(Vec3::Z)), "{scale:e} {weighting:?}: {normals:?}");
            }
        }
        // A tiny triangle in a mesh of size 1: its cross product underflows, its direction does not.
        let positions =
            [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::ZERO, Vec3::new(1e-25, 0.0, 0.0), Vec3::new(0.0, 1e-25, 0.0)];
        assert_eq!((positions[4] - positions[3]).cross(positions[5] - positions[3]), Vec3::ZERO);
        let normals = vertex_normals(&positions, &[[0, 1, 2], [3, 4, 5]], NormalWeighting::Unweighted);
        assert_eq!(normals[4], Ok(Vec3::Z));
    }

    #[test]
    fn vertex_normals_do_not_depend_on_a_power_of_two_scale() {
        // The scaling is exact and everything after it is invariant: bit-identical normals.
        let positions: Vec<DVec3> = [[0.1, 0.2, 0.3], [1.7, -0.4, 0.2], [0.3, 1.1, -0.9], [-0.8, 0.5, 1.3]]
            .iter()
            .map(|p| DVec3::from_array(*p))
            .collect();
        let triangles = [[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2]];
        for weighting in [NormalWeighting::Unweighted, NormalWeighting::Area, NormalWeighting::Angle] {
            let base = vertex_normals(&positions, &triangles, weighting);
            for k in [-60, -7, 3, 90] {
                let scaled: Vec<DVec3> = positions.iter().map(|p| *p * 2f64.powi(k)).collect();
                assert_eq!(vertex_normals(&scaled, &triangles, weighting), base, "2^{k} {weighting:?}");
            }
        }
    }
}
