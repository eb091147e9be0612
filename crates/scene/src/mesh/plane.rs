//! The subdivided square.

use glam::DVec3;

use super::{check_size, grid, Mesh};
use crate::error::ErrorKind;

/// A square of edge `size` in the y = 0 plane, centred at the origin, facing +y (normal +y everywhere),
/// split into `subdivisions` × `subdivisions` quads: (subdivisions + 1)² vertices at
/// x, z = −size/2 + size · k / subdivisions.
///
/// Errors: [`ErrorKind::OutOfRange`] for subdivisions < 1 or a size that is not positive and finite;
/// [`ErrorKind::MeshTooLarge`] past [`super::MAX_VERTICES`].
pub fn plane(size: f64, subdivisions: u32) -> Result<Mesh, ErrorKind> {
    if subdivisions < 1 {
        return Err(ErrorKind::OutOfRange { value: 0.0, expected: "subdivisions ≥ 1".into() });
    }
    if !(size > 0.0 && size.is_finite()) {
        return Err(ErrorKind::OutOfRange { value: size, expected: "a positive size".into() });
    }
    let n = subdivisions;
    check_size((u64::from(n) + 1).saturating_mul(u64::from(n) + 1))?;
    let coord = |k: u32| -size / 2.0 + size * f64::from(k) / f64::from(n);
    let mut mesh = Mesh::default();
    // Row i runs along +z, column j along +x: ∂p/∂i × ∂p/∂j = ẑ × x̂ = +ŷ, the face normal.
    for i in 0..=n {
        for j in 0..=n {
            mesh.positions.push(DVec3::new(coord(j), 0.0, coord(i)));
            mesh.normals.push(DVec3::Y);
        }
    }
    grid(n, n, |i, j| i * (n + 1) + j, &mut mesh.triangles);
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::assert_well_formed;

    #[test]
    fn grid_faces_up() {
        let m = plane(4.0, 3).unwrap();
        assert_eq!((m.positions.len(), m.triangles.len()), (16, 18));
        assert_well_formed(&m);
        assert!(m.positions.iter().all(|p| p.y == 0.0 && p.x.abs() <= 2.0 && p.z.abs() <= 2.0));
        assert!(m.positions.contains(&DVec3::new(-2.0, 0.0, -2.0)) && m.positions.contains(&DVec3::new(2.0, 0.0, 2.0)));
        assert!(plane(1.0, 0).is_err() && plane(-1.0, 2).is_err());
    }
}
