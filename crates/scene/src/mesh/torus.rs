//! The torus.

use std::f64::consts::TAU;

use glam::DVec3;

use super::{check_size, grid, Mesh};
use crate::error::ErrorKind;

/// A torus around the y axis with analytic normals. With u ∈ [0, 2π) around y (from +z towards +x) and
/// v ∈ [0, 2π) around the tube (from the outside equator towards +y):
/// n = (cos v sin u, sin v, cos v cos u), p = major · (sin u, 0, cos u) + minor · n.
/// `rings` × `sides` vertices (the grid wraps in both directions), 2 · rings · sides triangles.
///
/// Errors: [`ErrorKind::OutOfRange`] unless rings ≥ 3, sides ≥ 3 and 0 < minor < major (finite);
/// [`ErrorKind::MeshTooLarge`] past [`super::MAX_VERTICES`].
pub fn torus(major: f64, minor: f64, rings: u32, sides: u32) -> Result<Mesh, ErrorKind> {
    if rings < 3 || sides < 3 {
        let (value, expected) = if rings < 3 { (rings, "rings ≥ 3") } else { (sides, "sides ≥ 3") };
        return Err(ErrorKind::OutOfRange { value: value.into(), expected: expected.into() });
    }
    if !(minor > 0.0 && minor < major && major.is_finite()) {
        return Err(ErrorKind::OutOfRange { value: minor, expected: "0 < minor_radius < major_radius".into() });
    }
    check_size(u64::from(rings) * u64::from(sides))?;
    let mut mesh = Mesh::default();
    for i in 0..rings {
        let u = TAU * f64::from(i) / f64::from(rings);
        for j in 0..sides {
            let v = TAU * f64::from(j) / f64::from(sides);
            let n = DVec3::new(v.cos() * u.sin(), v.sin(), v.cos() * u.cos());
            mesh.positions.push(DVec3::new(u.sin(), 0.0, u.cos()) * major + n * minor);
            mesh.normals.push(n);
        }
    }
    // At u = v = 0: ∂p/∂u ∝ +x, ∂p/∂v ∝ +y, and x̂ × ŷ = ẑ = n: the (u, v) quads are counter-clockwise
    // seen from outside.
    grid(rings, sides, |i, j| (i % rings) * sides + j % sides, &mut mesh.triangles);
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::assert_well_formed;

    #[test]
    fn normals_point_away_from_the_tube_centre() {
        let (major, minor) = (1.0, 0.25);
        let m = torus(major, minor, 24, 12).unwrap();
        assert_eq!((m.positions.len(), m.triangles.len()), (288, 576));
        assert_well_formed(&m);
        for (p, n) in m.positions.iter().zip(&m.normals) {
            let centre = DVec3::new(p.x, 0.0, p.z).normalize() * major;
            assert!((*n - (*p - centre) / minor).length() < 1e-12, "{p}: {n}");
        }
        assert!(torus(1.0, 1.0, 8, 8).is_err() && torus(1.0, 0.5, 2, 8).is_err());
    }
}
