use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::{GoldenError, Problem, Status};

/// The largest manifest read: the catalog's is a few KB.
pub(crate) const MAX_MANIFEST_BYTES: u64 = 16 << 20;

/// The manifest's file name inside the golden directory.
pub const MANIFEST_FILE: &str = "manifest.toml";

/// What one golden was rendered from, so a stale one is detected and named without rendering.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The scene file as `<catalog folder>/<file>`, e.g. `scenes/cube.toml` (for the reader): the same
    /// whichever working directory or path form the catalog was named with. See [`crate::Case::scene_file`].
    pub scene_file: String,
    /// [`scene::Frame::content_hash`] of the frame rendered: any change to what is drawn changes it.
    pub frame_hash: String,
    /// [`reference::VERSION`] of the reference that rendered it.
    pub reference_version: u32,
    /// The golden's width in pixels.
    pub width: u32,
    /// The golden's height in pixels.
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
    /// [`Manifest::FORMAT`] of the code that wrote it.
    pub format: u32,
    /// The entries, by stem.
    #[serde(default)]
    pub golden: BTreeMap<String, Entry>,
}

impl Manifest {
    /// The manifest format this code reads and writes.
    pub const FORMAT: u32 = 1;

    /// An empty manifest of today's format: what an absent or unreadable one is rebuilt from.
    pub fn empty() -> Self {
        Manifest { format: Self::FORMAT, golden: BTreeMap::new() }
    }

    /// Like [`Manifest::load`], but a manifest that cannot be read or parsed is not an error: it comes
    /// back as an empty manifest plus the [`Problem`] saying why, so a check can go on to report every
    /// other damaged file and a bless can rebuild it.
    pub fn load_or_damaged(dir: &Path) -> (Self, Option<Problem>) {
        match Self::load(dir) {
            Ok(manifest) => (manifest, None),
            Err(err) => {
                let reason = match err {
                    GoldenError::Manifest { line, message, .. } => format!("line {line}: {message}"),
                    GoldenError::Io { source, .. } => source.to_string(),
                    other => other.to_string(),
                };
                let path = dir.join(MANIFEST_FILE);
                let status = Status::ManifestUnreadable { reason };
                (Self::empty(), Some(Problem { stem: MANIFEST_FILE.to_string(), status, path }))
            }
        }
    }

    /// Reads `<dir>/manifest.toml`; an absent file is an empty manifest (every golden then "missing"); one
    /// that is not a regular file of at most `MAX_MANIFEST_BYTES` (16 MiB) is an error, never opened.
    pub fn load(dir: &Path) -> Result<Self, GoldenError> {
        let path = dir.join(MANIFEST_FILE);
        // A manifest is a regular file of a few KB: anything else (a FIFO would block, a device fill
        // memory) is refused before it is opened.
        match std::fs::symlink_metadata(&path) {
            Ok(m) if !m.is_file() || m.len() > MAX_MANIFEST_BYTES => {
                let what = format!("not a regular file of at most {MAX_MANIFEST_BYTES} bytes");
                return Err(GoldenError::Manifest { path, line: 0, message: what });
            }
            _ => {}
        }
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Self::empty()),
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
        files::write_atomic(&dir.join(MANIFEST_FILE), format!("{header}{text}").as_bytes())?;
        Ok(())
    }
}
