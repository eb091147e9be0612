//! The TOML file as written, before validation: serde structs that mirror docs/SCENE_FORMAT.md one to
//! one. Every field is `Spanned` so that validation can point at its line; unknown fields are errors.

use serde::Deserialize;
use toml::Spanned;

/// The scene format version this build reads.
pub const FORMAT_VERSION: i64 = 1;

/// Read first, before the full schema, so that a file of another version gets a version error rather
/// than a confusing schema error.
#[derive(Deserialize)]
pub(crate) struct RawVersion {
    pub format: Option<Spanned<toml::Value>>,
}

/// A whole scene file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawScene {
    #[allow(dead_code)] // checked by `RawVersion`
    pub format: Spanned<i64>,
    pub name: Spanned<String>,
    pub description: Option<Spanned<String>>,
    pub ambient: Option<Spanned<[f64; 3]>>,
    pub unused_slots: Option<Spanned<RawUnusedSlots>>,
    pub image: Option<RawImage>,
    pub camera: RawCamera,
    pub mesh: Spanned<RawMesh>,
    pub model: Option<RawModel>,
    #[serde(default)]
    pub lights: Vec<RawLight>,
    pub material: RawMaterial,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawUnusedSlots {
    Decoy,
    Zero,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawImage {
    pub width: Spanned<u32>,
    pub height: Spanned<u32>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCamera {
    pub eye: Spanned<[f64; 3]>,
    pub target: Option<Spanned<[f64; 3]>>,
    pub up: Option<Spanned<[f64; 3]>>,
    pub fov_y_degrees: Option<Spanned<f64>>,
    pub near: Option<Spanned<f64>>,
    pub far: Option<Spanned<f64>>,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawShape {
    Sphere,
    Cube,
    Plane,
    Torus,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawNormals {
    Analytic,
    File,
    Unweighted,
    Area,
    Angle,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMesh {
    pub shape: Option<Spanned<RawShape>>,
    pub obj: Option<Spanned<String>>,
    pub normals: Option<Spanned<RawNormals>>,
    pub radius: Option<Spanned<f64>>,
    pub stacks: Option<Spanned<u32>>,
    pub slices: Option<Spanned<u32>>,
    pub size: Option<Spanned<f64>>,
    pub subdivisions: Option<Spanned<u32>>,
    pub major_radius: Option<Spanned<f64>>,
    pub minor_radius: Option<Spanned<f64>>,
    pub rings: Option<Spanned<u32>>,
    pub sides: Option<Spanned<u32>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawModel {
    pub translate: Option<Spanned<[f64; 3]>>,
    pub rotate_axis: Option<Spanned<[f64; 3]>>,
    pub rotate_degrees: Option<Spanned<f64>>,
    pub scale: Option<Spanned<[f64; 3]>>,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawLightKind {
    Directional,
    Positional,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLight {
    pub kind: Spanned<RawLightKind>,
    pub direction: Option<Spanned<[f64; 3]>>,
    pub position: Option<Spanned<[f64; 3]>>,
    pub diffuse: Spanned<[f64; 3]>,
    pub specular: Spanned<[f64; 3]>,
    pub attenuation: Option<Spanned<[f64; 3]>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMaterial {
    pub ambient: Spanned<[f64; 3]>,
    pub diffuse: Spanned<[f64; 3]>,
    pub specular: Spanned<[f64; 3]>,
    pub shininess: Spanned<f64>,
}
