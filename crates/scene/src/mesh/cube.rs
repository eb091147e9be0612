//! The cube with flat faces.

use glam::DVec3;

use super::Mesh;

/// An axis-aligned cube centred at the origin with edge length `size`: 6 faces × 4 vertices, each
/// vertex carrying its face's normal (so shading is flat per face), 12 triangles, counter-clockwise
/// seen from outside. A non-positive or non-finite size gives a degenerate cube; validation refuses it.
pub fn cube(size: f64) -> Mesh {
    let h = size / 2.0;
    // (outward normal n, in-face axes s1, s2) with s1 × s2 = n, so the grid quad (0,0) → (1,0) → (1,1)
    // is counter-clockwise seen from outside.
    let faces = [
        (DVec3::X, DVec3::Y, DVec3::Z),
        (DVec3::NEG_X, DVec3::Z, DVec3::Y),
        (DVec3::Y, DVec3::Z, DVec3::X),
        (DVec3::NEG_Y, DVec3::X, DVec3::Z),
        (DVec3::Z, DVec3::X, DVec3::Y),
        (DVec3::NEG_Z, DVec3::Y, DVec3::X),
    ];
    let mut mesh = Mesh::default();
    for (n, s1, s2) in faces {
        debug_assert_eq!(s1.cross(s2), n);
        let base = mesh.positions.len() as u32;
        for (i, j) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            mesh.positions.push((n + s1 * (2.0 * i - 1.0) + s2 * (2.0 * j - 1.0)) * h);
            mesh.normals.push(n);
        }
        mesh.triangles.push([base, base + 1, base + 2]);
        mesh.triangles.push([base, base + 2, base + 3]);
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::assert_well_formed;

    #[test]
    fn faces_are_flat_and_outward() {
        let m = cube(3.0);
        assert_eq!((m.positions.len(), m.triangles.len()), (24, 12));
        assert_well_formed(&m);
        for (p, n) in m.positions.iter().zip(&m.normals) {
            // Each vertex lies on its face's plane n · p = size / 2 and at a corner (all |coords| = 1.5).
            assert_eq!(n.dot(*p), 1.5, "{p} {n}");
            assert_eq!(p.abs(), DVec3::splat(1.5));
            assert_eq!(n.abs().element_sum(), 1.0, "axis-aligned unit normal {n}");
        }
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            assert_eq!(lighting::face_normal(a, b, c).unwrap(), m.normals[t[0] as usize]);
        }
    }
}
