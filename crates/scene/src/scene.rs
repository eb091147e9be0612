//! The validated scene, and loading it from a file.

use std::io::Read;
use std::path::{Path, PathBuf};

use glam::DVec3;

use crate::camera::{Camera, ModelTransform};
use crate::error::{ErrorKind, Position, SceneError};
use crate::format::{RawScene, RawVersion, FORMAT_VERSION};
use crate::mesh::{Mesh, MeshSource, MeshSpec};
use crate::source::Source;
use crate::validate;

/// A light as the scene file gives it, in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Light travelling along `direction` (world space, any non-zero length: the shader normalizes).
    Directional {
        /// The way the light travels.
        direction: DVec3,
    },
    /// A point light at `position` (world space).
    Positional {
        /// Where the light is.
        position: DVec3,
    },
}

/// One of the scene's lights (world space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneLight {
    /// Directional or positional, with its direction or position.
    pub kind: LightKind,
    /// C_l of the diffuse term (linear RGB, ≥ 0).
    pub diffuse: DVec3,
    /// C_l of the specular term (linear RGB, ≥ 0).
    pub specular: DVec3,
    /// (kc, kl, kq), each ≥ 0: a positional light is scaled by 1 / (kc + kl d + kq d²), d in world
    /// units (= eye units: the view is rigid). Passed through unchanged for a directional light, which a
    /// conforming shader does not attenuate.
    pub attenuation: DVec3,
}

/// The surface's material (linear RGB colours, each ≥ 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneMaterial {
    /// C of the ambient term, multiplied by the scene's I_a.
    pub ambient: DVec3,
    /// C_m of the diffuse term.
    pub diffuse: DVec3,
    /// C_m of the specular term.
    pub specular: DVec3,
    /// The Phong exponent n, ≥ 1.
    pub shininess: f64,
}

/// What fills the contract's light slots at index ≥ `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum UnusedSlots {
    /// Bright lights shining from the camera onto everything it sees ([`crate::DECOY_LIGHTS`]): a shader
    /// that loops over all 4 slots instead of `count` visibly over-lights the image.
    #[default]
    Decoy,
    /// All-zero slots.
    Zero,
}

/// The largest scene file [`Scene::load`] reads. Scene files are a few KB (the catalog's largest is
/// 1.3 KB); the cap keeps `scene = /dev/zero` or a mistyped path to a huge file from filling memory.
pub const MAX_SCENE_BYTES: u64 = 1 << 20;

/// Positions of the fields that [`Scene::frame`] may blame; `None` where the field was defaulted.
#[derive(Clone, Debug, PartialEq, Default)]
pub(crate) struct FieldPositions {
    /// `camera.near`, or `camera.eye` where near is defaulted (the camera table is always there).
    pub near: Option<Position>,
    pub far: Option<Position>,
    pub fov: Option<Position>,
    pub eye: Option<Position>,
    pub scale: Option<Position>,
    pub translate: Option<Position>,
    /// The `shape` or `obj` line.
    pub mesh: Option<Position>,
    /// Each light's `direction` or `position`.
    pub lights: Vec<Option<Position>>,
}

/// A validated scene: every number finite and in range, the mesh built, the camera and model matrices
/// invertible. World space is right-handed; lengths are in arbitrary world units.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Short identifier (`[a-z0-9_-]`, ≤ 64 characters), used in golden file names and reports.
    pub name: String,
    /// What the scene tests, for reports.
    pub description: String,
    /// The file it was loaded from (as given to [`Scene::load`] / [`Scene::parse`]).
    pub file: PathBuf,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The camera (world space).
    pub camera: Camera,
    /// Object → world transform.
    pub model: ModelTransform,
    /// What the mesh was built from.
    pub mesh_spec: MeshSpec,
    /// The built mesh, object space.
    pub mesh: Mesh,
    /// I_a, the ambient light (linear RGB, ≥ 0).
    pub ambient: DVec3,
    /// The lights in use, at most 4, in slot order.
    pub lights: Vec<SceneLight>,
    /// The material.
    pub material: SceneMaterial,
    /// What fills the unused light slots.
    pub unused_slots: UnusedSlots,
    pub(crate) positions: FieldPositions,
}

impl Scene {
    /// Reads and parses the scene file at `path` (see [`Scene::parse`]). OBJ paths in it are relative to
    /// the file's directory. At most [`MAX_SCENE_BYTES`] are read.
    pub fn load(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        let path = path.as_ref();
        let error = |reason: String| SceneError::new(path, ErrorKind::NotSceneText { reason });
        let read_error = |e: std::io::Error| SceneError::new(path, ErrorKind::Read { reason: e.to_string() });
        // Only a regular file is opened: opening a FIFO for reading would block until a writer came.
        let meta = std::fs::metadata(path).map_err(read_error)?;
        if !meta.is_file() {
            let reason = "not a regular file (a folder, FIFO or device); name a scene file (.toml)".to_string();
            return Err(SceneError::new(path, ErrorKind::Read { reason }));
        }
        let file = std::fs::File::open(path).map_err(read_error)?;
        let mut bytes = Vec::new();
        // One byte past the cap tells a file of exactly the cap from a longer one.
        file.take(MAX_SCENE_BYTES + 1).read_to_end(&mut bytes).map_err(read_error)?;
        if bytes.len() as u64 > MAX_SCENE_BYTES {
            return Err(error(format!(
                "the file is longer than MAX_SCENE_BYTES = {MAX_SCENE_BYTES} bytes, which no scene needs; \
                 name a scene file (.toml, a few KB)"
            )));
        }
        let text = String::from_utf8(bytes).map_err(|e| {
            let at = e.utf8_error().valid_up_to();
            let position = Position::of_offset(std::str::from_utf8(&e.as_bytes()[..at]).unwrap_or(""), at);
            SceneError {
                position: Some(position),
                ..error(format!(
                    "the file is not UTF-8 (byte 0x{:02X} here, e.g. Latin-1 text); save it as UTF-8",
                    e.as_bytes()[at]
                ))
            }
        })?;
        Scene::parse(&text, path)
    }

    /// Parses and validates scene text; `path` names the file in errors and anchors relative OBJ paths.
    ///
    /// Checks, in order: TOML syntax, `format = 1`, the schema (unknown fields, types, required fields),
    /// every value (finite, in range), the mesh (built, normals non-degenerate), and finally that the
    /// scene resolves ([`Scene::frame`]: normal matrix exists, geometry inside the depth range).
    pub fn parse(text: &str, path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        Scene::parse_with_meshes(text, path, MeshSource::Files)
    }

    /// [`Scene::parse`], reading an OBJ mesh (`mesh.obj`) from `meshes`: the file system, or memory (a
    /// binary that carries its catalog). See [`MeshSource::Memory`] for the path it looks up.
    pub fn parse_with_meshes(text: &str, path: impl AsRef<Path>, meshes: MeshSource<'_>) -> Result<Scene, SceneError> {
        let source = Source { path: path.as_ref(), text };
        let version: RawVersion = toml::from_str(text).map_err(|e| source.toml_error(&e, true))?;
        match &version.format {
            Some(v) if v.get_ref().as_integer() == Some(FORMAT_VERSION) => {}
            Some(v) => {
                let kind = ErrorKind::Format { found: Some(v.get_ref().to_string()) };
                return Err(source.error(v.span(), "format", kind));
            }
            None => return Err(source.error(0..0, "format", ErrorKind::Format { found: None })),
        }
        let raw: RawScene = toml::from_str(text).map_err(|e| source.toml_error(&e, false))?;
        let scene = validate::scene(raw, &source, meshes)?;
        scene.frame()?;
        Ok(scene)
    }

    /// width / height.
    pub fn aspect(&self) -> f64 {
        f64::from(self.width) / f64::from(self.height)
    }
}
