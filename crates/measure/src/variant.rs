//! A catalog scene at another image size and tessellation: the two scene parameters the sweep varies.

use scene::{Frame, Scene, Shape};

use crate::MeasureError;

/// The tessellation factor of the catalog as written.
pub const CATALOG_TESSELLATION: f64 = 1.0;

/// `shape` with its segment counts multiplied by `factor` (rounded, at least each shape's minimum:
/// sphere 2 stacks and 3 slices, torus 3 rings and 3 sides, plane 1 subdivision); `None` for shapes
/// without a tessellation (the cube, an OBJ file).
pub fn tessellated(shape: &Shape, factor: f64) -> Option<Shape> {
    let scaled = |n: u32, least: u32| ((f64::from(n) * factor).round() as u32).max(least);
    match shape {
        Shape::Sphere { radius, stacks, slices } => {
            Some(Shape::Sphere { radius: *radius, stacks: scaled(*stacks, 2), slices: scaled(*slices, 3) })
        }
        Shape::Torus { major_radius, minor_radius, rings, sides } => Some(Shape::Torus {
            major_radius: *major_radius,
            minor_radius: *minor_radius,
            rings: scaled(*rings, 3),
            sides: scaled(*sides, 3),
        }),
        Shape::Plane { size, subdivisions } => {
            Some(Shape::Plane { size: *size, subdivisions: scaled(*subdivisions, 1) })
        }
        Shape::Cube { .. } | Shape::Obj { .. } => None,
    }
}

/// `scene` resolved at `side` pixels wide (the height keeps the scene's aspect ratio) with its mesh
/// tessellated by `factor` ([`tessellated`]); everything else — camera, lights, material — as written.
///
/// Errors: the rebuilt mesh or the resolution fails (a factor that makes the mesh too large).
pub fn frame_at(name: &str, scene: &Scene, side: u32, factor: f64) -> Result<Frame, MeasureError> {
    let error = |reason: String| MeasureError::Variant { scene: name.to_string(), side, tessellation: factor, reason };
    let mut s = scene.clone();
    let aspect = f64::from(s.height) / f64::from(s.width);
    s.width = side;
    s.height = ((f64::from(side) * aspect).round() as u32).max(1);
    if factor != CATALOG_TESSELLATION {
        if let Some(shape) = tessellated(&s.mesh_spec.shape, factor) {
            s.mesh_spec.shape = shape;
            s.mesh = s.mesh_spec.build().map_err(|kind| error(kind.to_string()))?;
        }
    }
    s.frame().map_err(|e| error(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn catalog_scene(name: &str) -> Scene {
        scene::builtin_catalog()
            .unwrap()
            .into_iter()
            .find(|(p, _)| p.file_stem().is_some_and(|s| s == name))
            .map(|(_, s)| s)
            .unwrap()
    }

    #[test]
    fn the_catalog_point_is_the_catalog_frame() {
        let s = catalog_scene("torus");
        assert_eq!(frame_at("torus", &s, s.width, CATALOG_TESSELLATION).unwrap(), s.frame().unwrap());
    }

    #[test]
    fn size_and_tessellation_change_only_what_they_name() {
        let s = catalog_scene("tessellation-coarse"); // an 8-slice, 6-stack sphere at 256²
        let f = frame_at("tessellation-coarse", &s, 64, 2.0).unwrap();
        assert_eq!((f.width, f.height), (64, 64));
        // slices × (stacks − 1) + 2 vertices: 16 × 11 + 2 at twice 8 × 6.
        assert_eq!(f.mesh.positions.len(), 16 * 11 + 2);
        assert_eq!(f.uniforms.transforms.projection, s.frame().unwrap().uniforms.transforms.projection);
        let half = tessellated(&Shape::Sphere { radius: 1.0, stacks: 3, slices: 4 }, 0.25).unwrap();
        assert_eq!(half, Shape::Sphere { radius: 1.0, stacks: 2, slices: 3 });
        assert_eq!(tessellated(&Shape::Cube { size: 1.0 }, 2.0), None);
    }
}
