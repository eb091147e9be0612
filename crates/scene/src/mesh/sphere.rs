//! The UV sphere.

use std::f64::consts::{PI, TAU};

use glam::DVec3;

use super::{check_size, grid, Mesh};
use crate::error::ErrorKind;

/// A sphere of `radius` centred at the origin, poles on ±y, with analytic normals n = p / radius.
///
/// The point at polar angle θ ∈ [0, π] (from +y) and azimuth φ ∈ [0, 2π) (from +z towards +x) is
/// p = radius · (sin θ sin φ, cos θ, sin θ cos φ). Rings i = 1 … stacks − 1 sit at θ = iπ/stacks with
/// `slices` vertices each at φ = 2πj/slices (no seam duplicates); each pole is one vertex. So there are
/// slices · (stacks − 1) + 2 vertices and 2 · slices · (stacks − 1) triangles.
///
/// Errors: [`ErrorKind::OutOfRange`] for stacks < 2, slices < 3 or a radius that is not positive and
/// finite; [`ErrorKind::MeshTooLarge`] past [`super::MAX_VERTICES`].
pub fn sphere(radius: f64, stacks: u32, slices: u32) -> Result<Mesh, ErrorKind> {
    if stacks < 2 || slices < 3 {
        let (value, expected) = if stacks < 2 { (stacks, "stacks ≥ 2") } else { (slices, "slices ≥ 3") };
        return Err(ErrorKind::OutOfRange { value: value.into(), expected: expected.into() });
    }
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(ErrorKind::OutOfRange { value: radius, expected: "a positive radius".into() });
    }
    check_size(u64::from(slices) * u64::from(stacks - 1) + 2)?;
    let mut normals = vec![DVec3::Y];
    for i in 1..stacks {
        let theta = PI * f64::from(i) / f64::from(stacks);
        for j in 0..slices {
            let phi = TAU * f64::from(j) / f64::from(slices);
            normals.push(DVec3::new(theta.sin() * phi.sin(), theta.cos(), theta.sin() * phi.cos()));
        }
    }
    normals.push(DVec3::NEG_Y);
    let south = normals.len() as u32 - 1;
    let index = |i: u32, j: u32| match i {
        0 => 0,
        i if i == stacks => south,
        i => 1 + (i - 1) * slices + j % slices,
    };
    // ∂p/∂θ × ∂p/∂φ points outwards, so the grid's (θ, φ) quads are counter-clockwise from outside.
    let mut triangles = Vec::new();
    grid(stacks, slices, index, &mut triangles);
    let positions = normals.iter().map(|n| *n * radius).collect();
    Ok(Mesh { positions, normals, triangles })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::assert_well_formed;

    #[test]
    fn normals_are_unit_radial_and_triangles_wind_outwards() {
        for (stacks, slices) in [(2, 3), (6, 8), (48, 64)] {
            let radius = 2.5;
            let m = sphere(radius, stacks, slices).unwrap();
            assert_eq!(m.positions.len() as u32, slices * (stacks - 1) + 2);
            assert_eq!(m.triangles.len() as u32, 2 * slices * (stacks - 1));
            assert_well_formed(&m);
            for (p, n) in m.positions.iter().zip(&m.normals) {
                assert!((n.length() - 1.0).abs() < 1e-15, "|n| = {}", n.length());
                assert!((*n - *p / radius).length() < 1e-15, "n = {n}, p / r = {}", *p / radius);
            }
            for t in &m.triangles {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                let centroid = (a + b + c) / 3.0;
                let face = lighting::face_normal(a, b, c).unwrap();
                assert!(face.dot(centroid) > 0.0, "{t:?}: face normal {face} vs centroid {centroid}");
            }
        }
    }

    #[test]
    fn a_vertex_faces_the_camera_on_the_equator() {
        // φ = 0 is +z: with an even stack count the vertex (0, 0, r) exists.
        let m = sphere(1.0, 6, 8).unwrap();
        assert!(m.positions.iter().any(|p| (*p - DVec3::Z).length() < 1e-15));
    }

    #[test]
    fn bad_parameters_are_errors() {
        assert!(sphere(1.0, 1, 8).is_err());
        assert!(sphere(1.0, 4, 2).is_err());
        assert!(sphere(0.0, 4, 8).is_err());
        assert!(sphere(f64::NAN, 4, 8).is_err());
    }
}
