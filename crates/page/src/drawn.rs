//! The draws of a page's first frame as the reference's frames: the same buffers (positions, the
//! normals the page uploaded, its indices), the same uniforms (M, P, the page's K, the light, the
//! material), at the canvas's size — what the reference renders to judge the canvas the page drew.

use outcome::Message;
use scene::{Frame, Light, Lighting, Material, MeshData, Transforms, Uniforms};

use crate::capture::{Capture, CapturedDraw};

/// The page's names for every value the reference needs, all in eye space (the only space the
/// canvas check reads): the interface's, resolved by the caller. A colour the interface does not name
/// takes the grader's rule for what an interface leaves out (`defaults`).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DrawnNames {
    /// The position attribute.
    pub position: String,
    /// The normal attribute.
    pub normal: String,
    /// M, eye space.
    pub model_view: String,
    /// P, OpenGL's depth range.
    pub projection: String,
    /// K (mat3 or mat4); none: the lecture's K of M.
    pub normal_matrix: Option<String>,
    /// A directional light's direction and whether it is written the way the light travels (`true`)
    /// or towards the light.
    pub light_direction: Option<(String, bool)>,
    /// A positional light's position (vec3).
    pub light_position: Option<String>,
    /// I_a.
    pub light_ambient: Option<String>,
    /// The light's diffuse colour.
    pub light_diffuse: Option<String>,
    /// The light's specular colour.
    pub light_specular: Option<String>,
    /// The material's ambient colour.
    pub material_ambient: Option<String>,
    /// The material's diffuse colour.
    pub material_diffuse: Option<String>,
    /// The material's specular colour.
    pub material_specular: Option<String>,
    /// The shininess n.
    pub shininess: Option<String>,
}

/// One draw of the first frame, as a reference frame.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnFrame {
    /// The draw (0-based).
    pub draw: usize,
    /// Its frame.
    pub frame: Frame,
}

/// The clear colour the page's first draw saw (its canvas's background), opaque black if unread.
pub fn clear_colour(capture: &Capture) -> [f32; 4] {
    let c = capture.draws.first().and_then(|d| d.clear.clone()).unwrap_or_default();
    let at = |k: usize| c.get(k).copied().unwrap_or(if k == 3 { 1.0 } else { 0.0 }) as f32;
    [at(0), at(1), at(2), at(3)]
}

/// WebGPU's P from OpenGL's: z_webgpu = (z_gl + w) / 2, column-major.
fn webgpu_from_gl(p: &[f32]) -> [[f32; 4]; 4] {
    let col = |c: usize| [p[4 * c], p[4 * c + 1], p[4 * c + 2], p[4 * c + 3]];
    std::array::from_fn(|c| {
        let [x, y, z, w] = col(c);
        [x, y, 0.5 * (z + w), w]
    })
}

fn mat4(m: &[f32]) -> [[f32; 4]; 4] {
    std::array::from_fn(|c| std::array::from_fn(|r| m[4 * c + r]))
}

/// The 3×3 part of a mat3 (9) or mat4 (16), columns.
fn mat3(m: &[f32]) -> Option<[[f32; 3]; 3]> {
    let stride = match m.len() {
        9 => 3,
        16 => 4,
        _ => return None,
    };
    Some(std::array::from_fn(|c| std::array::from_fn(|r| m[stride * c + r])))
}

fn rgb(v: Option<Vec<f32>>, default: [f32; 3]) -> [f32; 3] {
    match v {
        Some(v) if v.len() >= 3 => [v[0], v[1], v[2]],
        _ => default,
    }
}

/// The first frame's draws (those that drew the canvas) as reference frames of `width` × `height`;
/// `Err` with the reason a draw cannot be, for the student.
pub fn drawn_frames(
    capture: &Capture,
    names: &DrawnNames,
    width: u32,
    height: u32,
) -> Result<Vec<DrawnFrame>, Message> {
    let first = capture.first_frame_draws.min(capture.draws.len());
    if first == 0 {
        return Err(Message::new("page-not-captured"));
    }
    capture.draws[..first].iter().enumerate().map(|(k, d)| frame(capture, d, k, names, width, height)).collect()
}

fn frame(
    capture: &Capture,
    d: &CapturedDraw,
    k: usize,
    names: &DrawnNames,
    width: u32,
    height: u32,
) -> Result<DrawnFrame, Message> {
    let unreadable = |why: String| Message::new("page-canvas-unreadable").arg("draw", k + 1).arg("why", why);
    let uniform = |name: &Option<String>| name.as_ref().and_then(|n| capture.uniform(d, n));
    let required = |name: &String| capture.uniform(d, name).ok_or_else(|| unreadable(format!("{name} is not set")));
    let triangles = capture.triangles(d).map_err(|e| unreadable(e.to_string()))?;
    let count = triangles.iter().flatten().max().map_or(0, |&m| m as usize + 1);
    let positions = capture.attribute::<3>(d, &names.position, count).map_err(|e| unreadable(e.to_string()))?;
    let normals = capture.attribute::<3>(d, &names.normal, count).map_err(|e| unreadable(e.to_string()))?;
    let m = required(&names.model_view)?;
    let p = required(&names.projection)?;
    if m.len() != 16 || p.len() != 16 {
        return Err(unreadable(format!("{} and {} must be mat4", names.model_view, names.projection)));
    }
    let k_matrix = match uniform(&names.normal_matrix).and_then(|n| mat3(&n)) {
        Some(k) => k,
        // An interface without K: the lecture's, from M.
        None => {
            let a = glam::Mat3::from_mat4(glam::Mat4::from_cols_array(&m.clone().try_into().unwrap_or([0.0; 16])));
            a.inverse().transpose().to_cols_array_2d()
        }
    };
    let position = match (&names.light_direction, &names.light_position) {
        (Some((name, travels)), _) => {
            let v = rgb(capture.uniform(d, name), [0.0, 0.0, -1.0]);
            let s = if *travels { 1.0 } else { -1.0 };
            [s * v[0], s * v[1], s * v[2], 0.0]
        }
        (None, Some(name)) => {
            let v = rgb(capture.uniform(d, name), [0.0; 3]);
            [v[0], v[1], v[2], 1.0]
        }
        (None, None) => return Err(unreadable("the interface has no light".into())),
    };
    let light = Light {
        position,
        diffuse: rgb(uniform(&names.light_diffuse), [1.0; 3]),
        specular: rgb(uniform(&names.light_specular), [1.0; 3]),
        attenuation: [1.0, 0.0, 0.0],
    };
    let material = Material {
        ambient: rgb(uniform(&names.material_ambient), [1.0; 3]),
        diffuse: rgb(uniform(&names.material_diffuse), [1.0; 3]),
        specular: rgb(uniform(&names.material_specular), [1.0; 3]),
        shininess: uniform(&names.shininess).and_then(|s| s.first().copied()).unwrap_or(1.0).max(1.0),
    };
    let uniforms = Uniforms {
        transforms: Transforms { model_view: mat4(&m), projection: webgpu_from_gl(&p), normal_matrix: k_matrix },
        lighting: Lighting { ambient: rgb(uniform(&names.light_ambient), [0.0; 3]), count: 1, lights: [light; 4] },
        material,
    };
    let mesh = MeshData { positions, normals, indices: triangles.into_iter().flatten().collect(), convex: false };
    Ok(DrawnFrame { draw: k, frame: Frame { width, height, mesh, uniforms } })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gl_projection_becomes_webgpus_depth_range() {
        // OpenGL's perspective(90°, 1, 1, 3): z_ndc −1 at the near plane, +1 at the far.
        let (n, f) = (1.0f32, 3.0f32);
        let p = [
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            (f + n) / (n - f),
            -1.0,
            0.0,
            0.0,
            2.0 * f * n / (n - f),
            0.0,
        ];
        let w = webgpu_from_gl(&p);
        let depth = |z: f32| {
            let clip: Vec<f32> = (0..4).map(|r| w[2][r] * z + w[3][r]).collect();
            clip[2] / clip[3]
        };
        assert!((depth(-n) - 0.0).abs() < 1e-6 && (depth(-f) - 1.0).abs() < 1e-6, "{} {}", depth(-n), depth(-f));
    }
}
