//! Scene description: what is drawn, from where, under which lights. A [`Scene`] is loaded from a
//! versioned TOML file and validated; [`Scene::frame`] resolves it into a [`Frame`], the exact f32
//! numbers a GPU receives, which both the CPU reference and the GPU renderer consume.

mod frame;

pub use frame::{Frame, Light, Lighting, Material, MeshData, ShadingModel, Specialisation, Transforms, Uniforms};
