//! Triangle meshes in object space, in f64: the generated shapes (sphere, cube, plane, torus), OBJ files,
//! and vertex normals recomputed by the lecture's averaging.
//!
//! Invariants of every [`Mesh`] this module returns: one unit normal per position, every index in range,
//! triangles wound counter-clockwise as seen from the side their normals point to (outside).

mod cube;
mod obj;
mod obj_parse;
mod plane;
mod source;
mod sphere;
mod torus;

use std::path::PathBuf;

use glam::DVec3;
use lighting::NormalWeighting;

use crate::error::ErrorKind;

pub use cube::cube;
pub(crate) use obj::describe;
pub use obj::{load_obj, parse_obj};
pub use obj_parse::{MAX_OBJ_BYTES, MAX_OBJ_LINE_BYTES, MAX_OBJ_TRIANGLES};
pub use plane::plane;
pub use source::{normalize_path, MeshSource};
pub use sphere::sphere;
pub use torus::torus;

/// The most vertices a scene's mesh may have. It bounds memory (a million vertices is ~50 MB in f64) and
/// the reference rasterizer's time, and stops a typo like `stacks = 1000000` from exhausting memory.
pub const MAX_VERTICES: usize = 1 << 20;

/// An indexed triangle mesh in object space (f64).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions, object space.
    pub positions: Vec<DVec3>,
    /// Unit vertex normals, object space, one per position.
    pub normals: Vec<DVec3>,
    /// Vertex indices, three per triangle, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

/// Which surface a scene draws, with its parameters (lengths in object-space units).
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A UV sphere centred at the origin, poles on ±y: `stacks` bands from pole to pole (≥ 2), `slices`
    /// segments around the y axis (≥ 3).
    Sphere {
        /// Radius, > 0.
        radius: f64,
        /// Bands from pole to pole, ≥ 2.
        stacks: u32,
        /// Segments around the y axis, ≥ 3.
        slices: u32,
    },
    /// An axis-aligned cube centred at the origin with edge length `size`; 4 vertices per face so that
    /// its analytic normals are the flat face normals.
    Cube {
        /// Edge length, > 0.
        size: f64,
    },
    /// A square in the y = 0 plane, centred at the origin, edge `size`, facing +y, split into
    /// `subdivisions` × `subdivisions` quads (2 triangles each).
    Plane {
        /// Edge length, > 0.
        size: f64,
        /// Quads along each edge, ≥ 1.
        subdivisions: u32,
    },
    /// A torus around the y axis: the tube's centre circle has radius `major_radius`, the tube radius
    /// `minor_radius` (< major); `rings` segments around y, `sides` around the tube.
    Torus {
        /// Radius of the tube's centre circle, > minor_radius.
        major_radius: f64,
        /// Radius of the tube, > 0.
        minor_radius: f64,
        /// Segments around the y axis, ≥ 3.
        rings: u32,
        /// Segments around the tube, ≥ 3.
        sides: u32,
    },
    /// A Wavefront OBJ file (absolute path, resolved against the scene file's directory); triangulated,
    /// all objects in it concatenated.
    Obj {
        /// The file.
        path: PathBuf,
    },
}

impl Shape {
    /// Whether the generated surface is convex — every vertex on or behind every triangle's plane — by
    /// construction: the UV sphere (its vertices lie on a sphere; each band's quad is a planar trapezoid
    /// of their hull), the cube and the plane (one flat sheet). The torus is not; an OBJ is not assumed
    /// to be. Affine maps keep convexity, so this holds under any model transform (see
    /// [`crate::Specialisation::depth_test`]).
    pub fn convex(&self) -> bool {
        matches!(self, Shape::Sphere { .. } | Shape::Cube { .. } | Shape::Plane { .. })
    }
}

/// Where the vertex normals come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NormalSource {
    /// The generated shape's exact normals (flat face normals for the cube). Generated shapes only.
    Analytic,
    /// The OBJ file's `vn` normals (normalized). OBJ only.
    File,
    /// Recomputed from the faces: vertices at the same position are merged first, then each vertex gets
    /// the weighted sum of its triangles' face normals, normalized (`lighting::vertex_normals`).
    /// `Unweighted` is the lecture's N = N1 + N2 + ….
    Averaged(NormalWeighting),
}

/// A mesh request: a shape and where its normals come from.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshSpec {
    /// The surface.
    pub shape: Shape,
    /// Its vertex normals; `None` is the shape's default: [`NormalSource::Analytic`] for a generated
    /// shape; for an OBJ, [`NormalSource::File`] when the file has `vn` normals, else the lecture's
    /// unweighted average.
    pub normals: Option<NormalSource>,
}

impl MeshSpec {
    /// Builds the mesh: generates or loads the shape (an OBJ from the file system), then recomputes the
    /// normals if asked.
    ///
    /// Errors: [`ErrorKind::MeshTooLarge`] above [`MAX_VERTICES`], [`ErrorKind::ObjRead`],
    /// [`ErrorKind::ObjNotRegular`], [`ErrorKind::ObjLine`], [`ErrorKind::ObjInvalid`] and
    /// [`ErrorKind::ObjTooLarge`] for OBJ problems (see [`load_obj`]), [`ErrorKind::DegenerateNormal`] for
    /// a generated vertex without a normal (an OBJ's is an [`ErrorKind::ObjLine`] at its `v` line),
    /// [`ErrorKind::Conflict`] for a normal source the shape cannot give.
    pub fn build(&self) -> Result<Mesh, ErrorKind> {
        self.build_from(MeshSource::Files)
    }

    /// [`MeshSpec::build`], reading an OBJ from `source` (the file system or memory).
    pub fn build_from(&self, source: MeshSource<'_>) -> Result<Mesh, ErrorKind> {
        let mut obj = None;
        let (mesh, has_normals) = match &self.shape {
            Shape::Sphere { radius, stacks, slices } => (sphere(*radius, *stacks, *slices)?, true),
            Shape::Cube { size } => (cube(*size), true),
            Shape::Plane { size, subdivisions } => (plane(*size, *subdivisions)?, true),
            Shape::Torus { major_radius, minor_radius, rings, sides } => {
                (torus(*major_radius, *minor_radius, *rings, *sides)?, true)
            }
            Shape::Obj { path } => {
                let mut read = obj::read(path, source)?;
                let mesh = std::mem::take(&mut read.mesh);
                let has_normals = read.has_normals;
                obj = Some((path, read));
                (mesh, has_normals)
            }
        };
        let is_obj = matches!(self.shape, Shape::Obj { .. });
        let normals = match self.normals {
            Some(n) => n,
            None if !is_obj => NormalSource::Analytic,
            None if has_normals => NormalSource::File,
            None => NormalSource::Averaged(NormalWeighting::Unweighted),
        };
        match normals {
            NormalSource::Analytic if is_obj => Err(ErrorKind::Conflict {
                reason: "an OBJ mesh has no analytic normals; use \"file\" or a weighting".into(),
            }),
            NormalSource::File if !is_obj => Err(ErrorKind::Conflict {
                reason: "a generated shape has no file normals; use \"analytic\" or a weighting".into(),
            }),
            NormalSource::File if !has_normals => Err(ErrorKind::Conflict {
                reason: "the OBJ file has no `vn` normals; leave `mesh.normals` out or choose a weighting".into(),
            }),
            NormalSource::Analytic | NormalSource::File => Ok(mesh),
            NormalSource::Averaged(weighting) => averaged_from(&mesh, weighting).map_err(|d| match &obj {
                None => ErrorKind::DegenerateNormal { vertex: d.merged, reason: d.reason },
                // Name the vertex as the OBJ does: its `v`, counting from 1, and that line.
                Some((path, read)) => {
                    let v = read.v_of_vertex[d.first] as usize;
                    ErrorKind::ObjLine {
                        obj: path.to_path_buf(),
                        line: read.v_lines[v] as usize,
                        reason: format!(
                            "vertex {} has no normal ({}): its faces are degenerate or their normals cancel; \
                             remove degenerate geometry, or choose another `mesh.normals` weighting",
                            v + 1,
                            d.reason
                        ),
                    }
                }
            }),
        }
    }
}

/// A vertex that averaging left without a normal.
struct NoNormal {
    /// Its index after merging.
    merged: usize,
    /// The first vertex of the input that merged into it.
    first: usize,
    /// Why its normal does not exist.
    reason: String,
}

/// Checks a vertex count against [`MAX_VERTICES`] before anything is allocated.
pub(crate) fn check_size(vertices: u64) -> Result<(), ErrorKind> {
    if vertices > MAX_VERTICES as u64 {
        return Err(ErrorKind::MeshTooLarge { vertices, max: MAX_VERTICES });
    }
    Ok(())
}

/// Appends the triangles of a grid of `rows` × `cols` quads, where `index(i, j)` numbers the vertex at
/// row i, column j (the caller wraps indices for closed surfaces). Quad (i, j) becomes
/// (a, b, c) and (a, c, d) with a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1): these are
/// counter-clockwise seen from the side of ∂p/∂i × ∂p/∂j.
pub(crate) fn grid(rows: u32, cols: u32, index: impl Fn(u32, u32) -> u32, triangles: &mut Vec<[u32; 3]>) {
    for i in 0..rows {
        for j in 0..cols {
            let (a, b, c, d) = (index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
            if a != b && b != c && a != c {
                triangles.push([a, b, c]);
            }
            if a != c && c != d && a != d {
                triangles.push([a, c, d]);
            }
        }
    }
}

/// The mesh with vertices at bit-identical positions merged, and normals recomputed by `weighting` from
/// the faces around each merged vertex.
#[cfg(test)]
pub(crate) fn averaged(mesh: &Mesh, weighting: NormalWeighting) -> Result<Mesh, ErrorKind> {
    averaged_from(mesh, weighting).map_err(|d| ErrorKind::DegenerateNormal { vertex: d.merged, reason: d.reason })
}

/// The merge-and-average of `averaged`, saying which input vertex a normal-less merged vertex came from.
fn averaged_from(mesh: &Mesh, weighting: NormalWeighting) -> Result<Mesh, NoNormal> {
    let mut positions: Vec<DVec3> = Vec::new();
    let mut first: std::collections::HashMap<[u64; 3], u32> = std::collections::HashMap::new();
    let remap: Vec<u32> = mesh
        .positions
        .iter()
        .map(|p| {
            // +0.0 for −0.0 so that the two zeros merge.
            let key = (*p + DVec3::ZERO).to_array().map(f64::to_bits);
            *first.entry(key).or_insert_with(|| {
                positions.push(*p);
                positions.len() as u32 - 1
            })
        })
        .collect();
    let triangles: Vec<[u32; 3]> = mesh.triangles.iter().map(|t| t.map(|i| remap[i as usize])).collect();
    let normals = lighting::vertex_normals(&positions, &triangles, weighting)
        .into_iter()
        .enumerate()
        .map(|(merged, n)| {
            n.map_err(|e| NoNormal {
                merged,
                first: remap.iter().position(|&r| r as usize == merged).unwrap_or(merged),
                reason: e.to_string(),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Mesh { positions, normals, triangles })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Every triangle's face normal points the way its vertices' normals do (CCW seen from outside),
    /// every normal is unit length, every index is in range.
    pub fn assert_well_formed(mesh: &Mesh) {
        assert_eq!(mesh.positions.len(), mesh.normals.len());
        for (i, n) in mesh.normals.iter().enumerate() {
            assert!((n.length() - 1.0).abs() < 1e-12, "normal {i} = {n} has length {}", n.length());
        }
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            let face = lighting::face_normal(a, b, c).unwrap_or_else(|e| panic!("triangle {t:?}: {e}"));
            let avg = t.iter().map(|&i| mesh.normals[i as usize]).sum::<DVec3>();
            assert!(face.dot(avg) > 0.0, "triangle {t:?} winds clockwise seen from outside: {face} vs {avg}");
        }
    }

    #[test]
    fn averaged_cube_gets_diagonal_corner_normals() {
        let smooth = averaged(&cube(2.0), NormalWeighting::Angle).unwrap();
        assert_eq!(smooth.positions.len(), 8, "the 24 face vertices merge into 8 corners");
        assert_well_formed(&smooth);
        for (p, n) in smooth.positions.iter().zip(&smooth.normals) {
            // Angle weighting: each corner sees three faces at 90° each, so N ∝ the corner's direction.
            assert!((*n - p.normalize()).length() < 1e-12, "{p}: {n}");
        }
        // The lecture's unweighted sum counts a face once per triangle touching the corner; it still
        // points into the corner's octant.
        let lecture = averaged(&cube(2.0), NormalWeighting::Unweighted).unwrap();
        for (p, n) in lecture.positions.iter().zip(&lecture.normals) {
            assert!((0..3).all(|k| p[k].signum() == n[k].signum() && n[k].abs() > 0.3), "{p}: {n}");
        }
    }

    #[test]
    fn averaged_reports_an_unused_vertex() {
        let mut mesh = cube(1.0);
        mesh.positions.push(DVec3::new(5.0, 5.0, 5.0));
        mesh.normals.push(DVec3::X);
        let err = averaged(&mesh, NormalWeighting::Unweighted).unwrap_err();
        assert!(matches!(err, ErrorKind::DegenerateNormal { vertex: 8, .. }), "{err:?}");
    }

    #[test]
    fn too_large_is_refused_before_allocating() {
        assert!(matches!(sphere(1.0, 100_000, 100_000), Err(ErrorKind::MeshTooLarge { .. })));
        assert!(matches!(torus(1.0, 0.5, u32::MAX, u32::MAX), Err(ErrorKind::MeshTooLarge { .. })));
        assert!(matches!(plane(1.0, u32::MAX), Err(ErrorKind::MeshTooLarge { .. })));
    }
}
