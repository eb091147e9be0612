//! The project's WGSL and everything that reads WGSL without a GPU: naga parsing and validation with
//! diagnostics that point at the line, the static checks that protect a GPU from a shader, the
//! pipeline constants that specialise a shader for a scene, a plain-data reflection of a module's
//! interface checked against the student contract, and the byte layout of the three uniform blocks.
//!
//! Data flow: source (at most [`MAX_SOURCE_BYTES`], a byte-order mark ignored) → [`validate`] →
//! [`Validated`] → ([`interface`] → [`check_interface`]), ([`lint`]: loops that never end, loop nests
//! without a proven bound within [`LOOP_ITERATION_BUDGET`], private memory over
//! [`PRIVATE_MEMORY_BUDGET`], overrides without a value) and ([`Validated::for_pipeline`]: overrides folded,
//! varyings [`canonicalise`]d → the GPU pipeline, as naga IR). [`pack`] turns `scene::Uniforms` into
//! the bytes of the uniform buffers; its tests prove the offsets against naga's layout of the contract.
//!
//! Every problem is plain data with a stable `id()` (for translated messages) and an English `Display`
//! that names the file, line and column where it has one.
//!
//! This crate never links wgpu.

mod canonical;
mod interface;
mod lint;
mod nesting;
mod pack;
mod reflection;
mod source;
mod specialise;
mod validate;

pub use canonical::canonicalise;
pub use interface::{
    check_interface, interface, BindingInfo, DeclarationInfo, EntryPointInfo, Interface, InterfaceProblem, IoInfo,
    MemberInfo, Stage,
};
pub use lint::{lint, lint_module, LintProblem, LOOP_ITERATION_BUDGET, PRIVATE_MEMORY_BUDGET};
pub use location::Location;
pub use pack::{
    pack, pack_lighting, pack_material, pack_transforms, UniformBytes, LIGHTING_SIZE, MATERIAL_SIZE, TRANSFORMS_SIZE,
};
pub use reflection::{in_reflection_model, model_answer_in, BLINN_SPECULAR, LAMBERT_SPECULAR, PHONG_SPECULAR};
pub use source::MAX_SOURCE_BYTES;
pub use specialise::{fold_overrides, override_constants, ATTENUATION, MAX_LIGHTS, NORMALS, SPECULAR};
pub use validate::{validate, ShaderError, Validated};

/// Re-exported so that callers name the same naga version as this crate.
pub use naga;

/// The reference Gouraud shader ("sombreamento de Gouraud"): lighting per vertex.
pub const GOURAUD_WGSL: &str = include_str!("../../../shaders/gouraud.wgsl");
/// The reference Phong shader ("sombreamento de Phong"): lighting per fragment.
pub const PHONG_WGSL: &str = include_str!("../../../shaders/phong.wgsl");
/// The normative student contract: structs, bindings and vertex inputs, no entry points.
pub const CONTRACT_WGSL: &str = include_str!("../../../shaders/contract.wgsl");

/// Path (relative to the repository root) of [`GOURAUD_WGSL`], as diagnostics name it.
pub const GOURAUD_PATH: &str = "shaders/gouraud.wgsl";
/// Path of [`PHONG_WGSL`].
pub const PHONG_PATH: &str = "shaders/phong.wgsl";
/// Path of [`CONTRACT_WGSL`].
pub const CONTRACT_PATH: &str = "shaders/contract.wgsl";

/// Every WGSL file the project ships, as `(path relative to the repository root, source)`.
pub fn shipped() -> [(&'static str, &'static str); 3] {
    [(GOURAUD_PATH, GOURAUD_WGSL), (PHONG_PATH, PHONG_WGSL), (CONTRACT_PATH, CONTRACT_WGSL)]
}

/// The project's model answer for `model` (`shaders/<model>.wgsl`), as `(path, source)`. ("Reference"
/// is the CPU image everywhere else; this is the shader the project itself hands in.)
pub fn model_answer(model: scene::ShadingModel) -> (&'static str, &'static str) {
    match model {
        scene::ShadingModel::Gouraud => (GOURAUD_PATH, GOURAUD_WGSL),
        scene::ShadingModel::Phong => (PHONG_PATH, PHONG_WGSL),
    }
}

/// What students start from, compiled in so an installed `shadecheck` can hand them out
/// (`shadecheck template`): `(language tag, model, source)` for `templates/[<lang>/]<model>.wgsl`.
pub const TEMPLATES: [(&str, scene::ShadingModel, &str); 4] = [
    ("en", scene::ShadingModel::Phong, include_str!("../../../templates/phong.wgsl")),
    ("en", scene::ShadingModel::Gouraud, include_str!("../../../templates/gouraud.wgsl")),
    ("pt-BR", scene::ShadingModel::Phong, include_str!("../../../templates/pt-BR/phong.wgsl")),
    ("pt-BR", scene::ShadingModel::Gouraud, include_str!("../../../templates/pt-BR/gouraud.wgsl")),
];
