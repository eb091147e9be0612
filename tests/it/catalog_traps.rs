//! The catalog's traps work as designed, measured on the CPU reference: coarse tessellation separates
//! Gouraud from Phong (the highlight lies inside a triangle, where per-vertex lighting cannot see it),
//! fine tessellation brings them together.

use std::path::Path;

use reference::Options;
use scene::{Scene, ShadingModel};

/// The largest per-channel difference between the Gouraud and Phong renders of a scene.
fn gouraud_vs_phong(scene: &str) -> f32 {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{scene}.toml"));
    let frame = Scene::load(&path).unwrap().frame().unwrap();
    let g = reference::render(&frame, &Options::new(ShadingModel::Gouraud)).unwrap();
    let p = reference::render(&frame, &Options::new(ShadingModel::Phong)).unwrap();
    g.image
        .pixels
        .iter()
        .zip(&p.image.pixels)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f32::max)
}

#[test]
fn tessellation_separates_gouraud_from_phong() {
    let coarse = gouraud_vs_phong("tessellation-coarse");
    let fine = gouraud_vs_phong("tessellation-fine");
    println!("max |Gouraud − Phong|: coarse 8×6 sphere {coarse:.4}, fine 64×48 sphere {fine:.4}");
    // The highlight (specular 0.4 at its peak) is missed entirely by Gouraud on the coarse sphere.
    assert!(coarse > 0.2, "coarse: {coarse}");
    assert!(fine < coarse / 3.0, "fine {fine} vs coarse {coarse}");
}
