//! The built-in catalog, compiled into the binary: every file of the repository's `scenes/` directory
//! (scenes and the OBJ meshes they name), so that a self-contained `shadecheck` needs no checkout.
//!
//! A test (tests/it/builtin.rs) fails when a file in `scenes/` is missing here, so a new scene cannot be
//! forgotten; add it to [`BUILTIN_FILES`] in file-name order.

use std::path::PathBuf;

use crate::error::SceneError;
use crate::memory::catalog_from_memory;
use crate::scene::Scene;

/// Every file of the repository's `scenes/` directory, as (path relative to the repository root,
/// contents), sorted by path.
pub const BUILTIN_FILES: &[(&str, &str)] = &[
    ("scenes/ambient-only.toml", include_str!("../../../scenes/ambient-only.toml")),
    ("scenes/averaged-normals-cube.toml", include_str!("../../../scenes/averaged-normals-cube.toml")),
    ("scenes/back-light-rim.toml", include_str!("../../../scenes/back-light-rim.toml")),
    ("scenes/behind-light-grazing-view.toml", include_str!("../../../scenes/behind-light-grazing-view.toml")),
    ("scenes/cube.toml", include_str!("../../../scenes/cube.toml")),
    ("scenes/directional-one.toml", include_str!("../../../scenes/directional-one.toml")),
    ("scenes/four-lights.toml", include_str!("../../../scenes/four-lights.toml")),
    ("scenes/grazing-light.toml", include_str!("../../../scenes/grazing-light.toml")),
    ("scenes/high-shininess.toml", include_str!("../../../scenes/high-shininess.toml")),
    ("scenes/low-shininess.toml", include_str!("../../../scenes/low-shininess.toml")),
    ("scenes/meshes/pyramid.obj", include_str!("../../../scenes/meshes/pyramid.obj")),
    ("scenes/mixed-lights.toml", include_str!("../../../scenes/mixed-lights.toml")),
    ("scenes/near-cube.toml", include_str!("../../../scenes/near-cube.toml")),
    ("scenes/non-uniform-scale.toml", include_str!("../../../scenes/non-uniform-scale.toml")),
    ("scenes/obj-pyramid.toml", include_str!("../../../scenes/obj-pyramid.toml")),
    ("scenes/oblique-floor.toml", include_str!("../../../scenes/oblique-floor.toml")),
    ("scenes/positional-attenuation.toml", include_str!("../../../scenes/positional-attenuation.toml")),
    ("scenes/positional-inverse-distance.toml", include_str!("../../../scenes/positional-inverse-distance.toml")),
    ("scenes/squashed-torus.toml", include_str!("../../../scenes/squashed-torus.toml")),
    ("scenes/tessellation-coarse.toml", include_str!("../../../scenes/tessellation-coarse.toml")),
    ("scenes/tessellation-fine.toml", include_str!("../../../scenes/tessellation-fine.toml")),
    ("scenes/torus.toml", include_str!("../../../scenes/torus.toml")),
];

/// The built-in catalog: [`catalog_from_memory`] of [`BUILTIN_FILES`]. Its scenes resolve to the same
/// frames as `catalog("scenes")` in a checkout of the same commit; their paths are relative
/// (`scenes/cube.toml`).
///
/// Errors: as [`catalog_from_memory`] (none for a commit whose tests pass).
pub fn builtin_catalog() -> Result<Vec<(PathBuf, Scene)>, SceneError> {
    catalog_from_memory(BUILTIN_FILES)
}
