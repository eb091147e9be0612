//! The resolved draw: exactly the numbers a GPU receives (f32 vertex buffers and uniform blocks), so the
//! CPU reference and the GPU renderer start from bit-identical inputs.

/// Which shading model renders a scene (the lecture's "método de sombreamento").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShadingModel {
    /// Lighting per vertex, the colour interpolated across the triangle ("sombreamento de Goraud").
    Gouraud,
    /// Eye-space position and normal interpolated, lighting per fragment ("sombreamento de Phong").
    Phong,
}

impl ShadingModel {
    /// Both models, in the order reports list them.
    pub const ALL: [ShadingModel; 2] = [ShadingModel::Gouraud, ShadingModel::Phong];

    /// The lower-case name used on the command line and in file names: `gouraud`, `phong`.
    pub fn name(self) -> &'static str {
        match self {
            ShadingModel::Gouraud => "gouraud",
            ShadingModel::Phong => "phong",
        }
    }

    /// Parses [`ShadingModel::name`]'s output.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

impl std::fmt::Display for ShadingModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A triangle list in object space, as the vertex buffers hold it. Front faces wind counter-clockwise
/// as seen by the camera; the renderers cull back faces.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct MeshData {
    /// `@location(0)`: object-space positions.
    pub positions: Vec<[f32; 3]>,
    /// `@location(1)`: object-space unit normals, one per position.
    pub normals: Vec<[f32; 3]>,
    /// Three indices per triangle into `positions`/`normals`.
    pub indices: Vec<u32>,
    /// Every vertex lies on or behind the plane of every triangle (a convex body's surface, or a flat
    /// sheet): however it is placed, its front faces never overlap on screen, so no depth test can
    /// change the image (see [`crate::Specialisation::depth_test`]). Set by construction for the
    /// generated sphere, cube and plane; false (the safe value) for everything else.
    pub convex: bool,
}

/// The contract's `Transforms` block. Matrices are column-major: `model_view[c][r]` is column c, row r.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transforms {
    /// M: object space → eye space (camera at the origin looking down −z).
    pub model_view: [[f32; 4]; 4],
    /// Eye space → clip space, wgpu conventions (z in [0, 1]).
    pub projection: [[f32; 4]; 4],
    /// K = (M⁻¹)ᵀ of M's upper-left 3×3, columns.
    pub normal_matrix: [[f32; 3]; 3],
}

/// The contract's `Light`: one slot of `Lighting::lights`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Eye space. w = 1: positional light at xyz; w = 0: directional, xyz is the direction the light travels.
    pub position: [f32; 4],
    /// C_l of the diffuse term.
    pub diffuse: [f32; 3],
    /// C_l of the specular term.
    pub specular: [f32; 3],
    /// (kc, kl, kq); a positional light is scaled by 1 / (kc + kl d + kq d²). Ignored for directional lights.
    pub attenuation: [f32; 3],
}

/// The contract's `Lighting` block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lighting {
    /// I_a, the scene's ambient light.
    pub ambient: [f32; 3],
    /// Lights in use, 0..=4. Slots at index ≥ count hold decoys that a conforming shader never reads.
    pub count: u32,
    /// The contract's 4 light slots; slots 0..count are the scene's lights, in eye space.
    pub lights: [Light; 4],
}

/// The contract's `Material` block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// C of the ambient term.
    pub ambient: [f32; 3],
    /// C_m of the diffuse term.
    pub diffuse: [f32; 3],
    /// C_m of the specular term.
    pub specular: [f32; 3],
    /// n, ≥ 1.
    pub shininess: f32,
}

/// The three uniform blocks at `@group(0) @binding(0..=2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uniforms {
    /// `@binding(0)`.
    pub transforms: Transforms,
    /// `@binding(1)`.
    pub lighting: Lighting,
    /// `@binding(2)`.
    pub material: Material,
}

/// One draw, fully resolved: image size, vertex data and uniform values.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The vertex and index buffers.
    pub mesh: MeshData,
    /// The uniform blocks.
    pub uniforms: Uniforms,
}
