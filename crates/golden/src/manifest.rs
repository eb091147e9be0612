use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::GoldenError;

/// The manifest's file name inside the golden directory.
pub const MANIFEST_FILE: &str = "manifest.toml";

/// What one golden was rendered from, so a stale one is detected and named without rendering.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The scene file, relative to the repository root (for the reader).
    pub scene_file: String,
    /// [`scene::Frame::content_hash`] of the frame rendered: any change to what is drawn changes it.
    pub frame_hash: String,
    /// [`reference::VERSION`] of the reference that rendered it.
    pub reference_version: u32,
    pub width: u32,
    pub height: u32,
    /// SHA-256 of the 16-bit RGBA codes (big-endian, row-major): detects an edited or corrupted PNG.
    pub pixels_hash: String,
    /// Pixels the mask exempts from comparison.
    pub exempt_pixels: usize,
}

/// Every golden's [`Entry`], keyed by its stem `<scene>.<model>`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub format: u32,
    #[serde(default)]
    pub golden: BTreeMap<String, Entry>,
}

impl Manifest {
    pub const FORMAT: u32 = 1;

    /// Reads `<dir>/manifest.toml`; an absent file is an empty manifest (every golden then "missing").
    pub fn load(dir: &Path) -> Result<Self, GoldenError> {
        let path = dir.join(MANIFEST_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Ok(Manifest { format: Self::FORMAT, golden: BTreeMap::new() })
            }
            Err(source) => return Err(GoldenError::Io { path, source }),
        };
        let manifest: Manifest = toml::from_str(&text).map_err(|e| GoldenError::Manifest {
            path: path.clone(),
            line: e.span().map(|s| text[..s.start].lines().count().max(1)).unwrap_or(0),
            message: e.message().to_string(),
        })?;
        if manifest.format != Self::FORMAT {
            return Err(GoldenError::Manifest {
                path,
                line: 1,
                message: format!("format {} is not the supported format {}", manifest.format, Self::FORMAT),
            });
        }
        Ok(manifest)
    }

    /// Writes `<dir>/manifest.toml` atomically.
    pub fn save(&self, dir: &Path) -> Result<(), GoldenError> {
        let text = toml::to_string_pretty(self).expect("a manifest always serializes");
        let header = "# Written by `shadecheck bless`; do not edit by hand. One entry per golden image.\n";
        framebuffer::write_atomic(&dir.join(MANIFEST_FILE), format!("{header}{text}").as_bytes())?;
        Ok(())
    }
}
