//! Scene description: what is drawn, from where, under which lights. A [`Scene`] is loaded from a
//! versioned TOML file (docs/SCENE_FORMAT.md) and validated; [`Scene::frame`] resolves it into a
//! [`Frame`], the exact f32 numbers a GPU receives, which both the CPU reference and the GPU renderer
//! consume.
//!
//! # Data flow
//! text → `format` (serde structs, spans) → `validate` (ranges, combinations; builds the [`Mesh`]) →
//! [`Scene`] (f64, world space) → `resolve` ([`Scene::frame`]: eye space, f32) → [`Frame`] →
//! [`Frame::content_hash`].
//!
//! # Conventions
//! - World and eye space are right-handed; the eye looks down −z in eye space with +y up.
//! - Meshes are in object space; front faces wind counter-clockwise seen from outside.
//! - M_model = T · R · S; model_view = view · M_model; K = ((model_view's 3×3)⁻¹)ᵀ.
//! - A directional light is given by the direction its light *travels*.
//! - Colours are linear RGB; all scene numbers must be finite.
//! - Everything is computed in f64 and rounded to f32 once, in [`Scene::frame`].
//!
//! # Non-goals
//! No textures, no per-vertex colours, one mesh and one material per scene.

#![warn(missing_docs)]

mod builtin;
mod camera;
mod catalog;
mod error;
mod format;
mod frame;
mod gpu_range;
mod hash;
mod memory;
pub mod mesh;
mod needs;
mod resolve;
mod resolve_check;
mod scene;
mod source;
mod validate;

pub use builtin::{builtin_catalog, BUILTIN_FILES};
pub use camera::{Camera, ModelTransform};
pub use catalog::{catalog, catalog_with_skipped, Catalog, SkipReason, Skipped};
pub use error::{ErrorKind, Position, SceneError};
pub use format::FORMAT_VERSION;
pub use frame::{Frame, Light, Lighting, Material, MeshData, ShadingModel, Transforms, Uniforms};
pub use gpu_range::{MAX_DIRECTION_LENGTH, MIN_DIRECTION_LENGTH};
/// The reflection model an assignment names beside its shading method (defined with the formulas).
pub use lighting::ReflectionModel;
pub use memory::catalog_from_memory;
pub use mesh::{Mesh, MeshSource, MeshSpec, NormalSource, Shape, MAX_VERTICES};
pub use needs::{Skip, Specialisation};
pub use resolve::{DECOY_LIGHTS, DEPTH_MARGIN, MIN_SCALE_RATIO, ZERO_LIGHT};
pub use resolve_check::{GUARD_BAND_PIXELS, MAX_SHADED_DISTANCE};
pub use scene::{LightKind, Scene, SceneLight, SceneMaterial, UnusedSlots, MAX_SCENE_BYTES};
pub use validate::MAX_IMAGE_SIZE;
