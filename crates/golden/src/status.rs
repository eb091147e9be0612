//! A golden's state, and a golden that is not current with what to do about it.

use std::path::PathBuf;

use crate::BLESS_COMMAND;

/// A golden's state relative to today's scenes and reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// Recorded with this frame and reference version, and reproduced bit for bit.
    Current,
    /// No PNG (or no mask) on disk.
    Missing,
    /// The scene (its resolved frame) changed since the golden was rendered.
    SceneChanged,
    /// Rendered by another reference version.
    ReferenceVersionChanged { recorded: u32, current: u32 },
    /// Hashes agree but the reference no longer reproduces the pixels (or the PNG was edited):
    /// `pixels` differ by up to `max_code_diff` 16-bit codes; `mask_differs` if the mask changed.
    PixelsChanged { pixels: usize, max_code_diff: u16, mask_differs: bool },
    /// A golden on disk with no scene in the catalog.
    Orphan,
    /// The PNG or mask at the problem's path cannot be read: truncated, not a PNG, another pixel format.
    Unreadable { reason: String },
    /// The PNG or mask at the problem's path has other dimensions than the scene renders: it was not
    /// rendered from this scene, so no comparison with it means anything.
    WrongSize { golden: (u32, u32), scene: (u32, u32) },
    /// The files are on disk but the manifest has no entry for them.
    Unrecorded,
    /// The PNG's pixels are not the ones the manifest recorded (found without rendering, by hash).
    Edited,
    /// The manifest cannot be read or parsed; plain bless rebuilds it from scratch.
    ManifestUnreadable { reason: String },
    /// A temporary file of an interrupted bless, whose process `pid` is gone.
    StaleTemporary { pid: u32 },
}

/// A golden that is not current (or a damaged file of the golden folder), with what to do about it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// The golden's stem `<scene>.<model>` (for the manifest or a temporary: its file name).
    pub stem: String,
    /// What is wrong.
    pub status: Status,
    /// The file concerned: the PNG (or the mask, when it is the damaged one), the manifest, the temporary.
    pub path: PathBuf,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (stem, path) = (&self.stem, self.path.display());
        let golden = |what: &str| format!("golden {stem} ({path}) {what}; regenerate with: {BLESS_COMMAND}");
        let message = match &self.status {
            Status::Current => golden("is current"),
            Status::Missing => golden("is missing"),
            Status::SceneChanged => golden("is stale: its scene changed since it was blessed"),
            Status::ReferenceVersionChanged { recorded, current } => {
                golden(&format!("is stale: rendered by reference version {recorded}, the code is version {current}"))
            }
            Status::PixelsChanged { pixels, max_code_diff, mask_differs } => golden(&format!(
                "is not reproduced by the reference: {pixels} pixels differ by up to {max_code_diff}/65535{}; \
                 if the reference changed on purpose, bump reference::VERSION",
                if *mask_differs { ", and the exemption mask differs" } else { "" }
            )),
            Status::Orphan => golden("has no scene in the catalog (delete it, or bless to remove it)"),
            Status::Unreadable { reason } => golden(&format!("is unreadable: {reason}")),
            Status::WrongSize { golden: (gw, gh), scene: (sw, sh) } => {
                format!("golden {stem} ({path}) is {gw}x{gh}, the scene renders {sw}x{sh}; re-bless: {BLESS_COMMAND}")
            }
            Status::Unrecorded => golden("has no entry in the golden manifest"),
            Status::Edited => {
                golden("does not hold the pixels the manifest recorded: it was edited or damaged since it was blessed")
            }
            Status::ManifestUnreadable { reason } => {
                format!("golden manifest {path} is unreadable: {reason}; rebuild it with: {BLESS_COMMAND}")
            }
            Status::StaleTemporary { pid } => format!(
                "{path} is a temporary file left by a bless that was interrupted (process {pid} is gone); \
                 delete it, or run: {BLESS_COMMAND}"
            ),
        };
        f.write_str(&message)
    }
}

/// A problem is also the error of [`crate::load_expected`], so a caller can pass it on with `?`.
impl std::error::Error for Problem {}
