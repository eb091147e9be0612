//! Frames built by hand for the tests and the benchmark: flat window-space triangles with identity
//! transforms, and a UV sphere seen through a perspective camera.
#![allow(dead_code)]

use glam::{Mat4, Vec3};
use scene::{Frame, Light, Lighting, Material, MeshData, Transforms, Uniforms};

pub const IDENTITY4: [[f32; 4]; 4] =
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
pub const IDENTITY3: [[f32; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// An unused light slot holding garbage a conforming renderer never reads.
pub const DECOY: Light = Light {
    position: [9.0, -9.0, 9.0, 1.0],
    diffuse: [7.0, 7.0, 7.0],
    specular: [7.0, 7.0, 7.0],
    attenuation: [0.0, 0.0, 5.0],
};

/// A directional light travelling along `direction`.
pub fn directional(direction: [f32; 3], diffuse: [f32; 3], specular: [f32; 3]) -> Light {
    Light { position: [direction[0], direction[1], direction[2], 0.0], diffuse, specular, attenuation: [1.0, 0.0, 0.0] }
}

/// Uniforms with identity transforms, ambient light `ambient`, material ambient `c_a`, diffuse 1,
/// specular 0, and the given lights.
pub fn uniforms(ambient: [f32; 3], c_a: [f32; 3], lights: &[Light]) -> Uniforms {
    let mut slots = [DECOY; 4];
    slots[..lights.len()].copy_from_slice(lights);
    Uniforms {
        transforms: Transforms { model_view: IDENTITY4, projection: IDENTITY4, normal_matrix: IDENTITY3 },
        lighting: Lighting { ambient, count: lights.len() as u32, lights: slots },
        material: Material { ambient: c_a, diffuse: [1.0; 3], specular: [0.0; 3], shininess: 1.0 },
    }
}

/// A frame whose vertices are given in window coordinates (pixels, y down) and depth z, with identity
/// transforms (so NDC x = 2x/W − 1, y = 1 − 2y/H, exact for the quarter-pixel values the tests use).
/// Normals are +z. Lighting is ambient only, colour 1: alpha shows coverage.
pub fn window_frame(width: u32, height: u32, verts: &[[f32; 3]], indices: &[u32]) -> Frame {
    let positions =
        verts.iter().map(|&[x, y, z]| [2.0 * x / width as f32 - 1.0, 1.0 - 2.0 * y / height as f32, z]).collect();
    Frame {
        width,
        height,
        mesh: MeshData {
            positions,
            normals: vec![[0.0, 0.0, 1.0]; verts.len()],
            indices: indices.to_vec(),
            convex: false,
        },
        uniforms: uniforms([1.0; 3], [1.0; 3], &[]),
    }
}

/// Whether pixel (x, y) was written.
pub fn written(image: &framebuffer::Image, x: u32, y: u32) -> bool {
    image.get(x, y)[3] == 1.0
}

/// A UV sphere of radius 1: `segments` around the y axis, `rings` from pole to pole, one vertex per
/// pole, the seam duplicated (at φ = 0, facing −z). Normals = positions; triangles wind
/// counter-clockwise seen from outside.
pub fn sphere(segments: u32, rings: u32) -> MeshData {
    let point = |i: u32, j: u32| {
        let (theta, phi) =
            (std::f32::consts::PI * i as f32 / rings as f32, std::f32::consts::TAU * j as f32 / segments as f32);
        [theta.sin() * phi.sin(), theta.cos(), -theta.sin() * phi.cos()]
    };
    let mut positions = vec![[0.0, 1.0, 0.0]];
    for i in 1..rings {
        positions.extend((0..=segments).map(|j| point(i, j)));
    }
    positions.push([0.0, -1.0, 0.0]);
    let south = positions.len() as u32 - 1;
    let ring = |i: u32, j: u32| 1 + (i - 1) * (segments + 1) + j;
    let mut tris = Vec::new();
    for j in 0..segments {
        tris.push([0, ring(1, j), ring(1, j + 1)]);
        tris.push([south, ring(rings - 1, j), ring(rings - 1, j + 1)]);
        for i in 1..rings - 1 {
            tris.push([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)]);
            tris.push([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)]);
        }
    }
    // Wind each triangle counter-clockwise seen from outside: its normal points away from the centre.
    let v = |i: u32| Vec3::from(positions[i as usize]);
    let mut indices = Vec::new();
    for [a, b, c] in tris {
        let outward = (v(b) - v(a)).cross(v(c) - v(a)).dot(v(a) + v(b) + v(c)) > 0.0;
        indices.extend(if outward { [a, b, c] } else { [a, c, b] });
    }
    MeshData { normals: positions.clone(), positions, indices, convex: false }
}

/// The benchmark scene: a radius-1 sphere at z = −3 seen with a 45° field of view, one directional
/// light, shininess 40.
pub fn sphere_frame(width: u32, height: u32, segments: u32, rings: u32) -> Frame {
    let light = directional([-1.0, -1.0, -1.0], [0.8, 0.7, 0.6], [1.0, 1.0, 1.0]);
    let mut u = uniforms([0.2, 0.2, 0.2], [0.3, 0.2, 0.1], &[light]);
    u.transforms.model_view = Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)).to_cols_array_2d();
    u.transforms.projection =
        Mat4::perspective_rh(45f32.to_radians(), width as f32 / height as f32, 0.1, 100.0).to_cols_array_2d();
    u.material =
        Material { ambient: [0.3, 0.2, 0.1], diffuse: [0.6, 0.5, 0.4], specular: [0.5, 0.5, 0.5], shininess: 40.0 };
    Frame { width, height, mesh: sphere(segments, rings), uniforms: u }
}
