use std::path::{Path, PathBuf};

use framebuffer::{Image, Mask};
use reference::{Options, Render};
use sha2::{Digest, Sha256};

use crate::{Case, Entry, Manifest, BLESS_COMMAND};

/// Whether goldens may be written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Policy {
    /// Rewrite what is not current (a deliberate change, blessed by a person).
    Write,
    /// Never write; anything not current is a failure (CI, and plain `cargo test`).
    CheckOnly,
}

impl Policy {
    /// CheckOnly when `CI` is set to anything but `false`/`0` (CI never blesses); otherwise Write when
    /// `UPDATE_GOLDEN=1` (the insta-style opt-in), else CheckOnly.
    pub fn from_env() -> Policy {
        if env_set("UPDATE_GOLDEN") {
            Policy::for_bless()
        } else {
            Policy::CheckOnly
        }
    }

    /// What an explicit request to bless (`shadecheck bless`) may do: Write, unless `CI` is set.
    pub fn for_bless() -> Policy {
        if env_set("CI") {
            Policy::CheckOnly
        } else {
            Policy::Write
        }
    }
}

/// Whether the variable is set to something other than empty, `0` or `false`.
fn env_set(name: &str) -> bool {
    std::env::var(name).is_ok_and(|v| !v.is_empty() && v != "0" && v != "false")
}

/// A golden's state relative to today's scenes and reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// Recorded with this frame and reference version, and reproduced bit for bit.
    Current,
    /// No PNG or no manifest entry.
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
}

/// A golden that is not current, with what to do about it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    pub stem: String,
    pub status: Status,
    pub path: PathBuf,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let what = match &self.status {
            Status::Current => "is current".to_string(),
            Status::Missing => "is missing".to_string(),
            Status::SceneChanged => "is stale: its scene changed since it was blessed".to_string(),
            Status::ReferenceVersionChanged { recorded, current } => {
                format!("is stale: rendered by reference version {recorded}, the code is version {current}")
            }
            Status::PixelsChanged { pixels, max_code_diff, mask_differs } => format!(
                "is not reproduced by the reference: {pixels} pixels differ by up to {max_code_diff}/65535{}; \
                 if the reference changed on purpose, bump reference::VERSION",
                if *mask_differs { ", and the exemption mask differs" } else { "" }
            ),
            Status::Orphan => "has no scene in the catalog (delete it, or bless to remove it)".to_string(),
        };
        write!(f, "golden {} ({}) {what}; regenerate with: {BLESS_COMMAND}", self.stem, self.path.display())
    }
}

/// What [`bless`] did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BlessReport {
    /// Stems rewritten, with the reason they were not current.
    pub written: Vec<(String, Status)>,
    /// Stems already current, left untouched.
    pub unchanged: Vec<String>,
    /// Orphan stems removed.
    pub removed: Vec<String>,
}

/// A failure to check or bless goldens.
#[derive(Debug, thiserror::Error)]
pub enum GoldenError {
    #[error(transparent)]
    Scene(#[from] scene::SceneError),
    #[error("{stem}: the reference could not render it: {source}")]
    Render { stem: String, source: reference::RenderError },
    #[error(transparent)]
    Image(#[from] framebuffer::IoError),
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{path}:{line}: malformed golden manifest: {message}; regenerate it with: {BLESS_COMMAND}")]
    Manifest { path: PathBuf, line: usize, message: String },
    #[error(
        "{count} golden(s) are not current and this run may not write them (CI is set, or UPDATE_GOLDEN is not):\n{list}"
    )]
    NotCurrent { count: usize, list: String },
}

/// The reference render of a case, as goldens record it.
fn render(case: &Case) -> Result<Render, GoldenError> {
    reference::render(&case.frame, &Options::new(case.model))
        .map_err(|source| GoldenError::Render { stem: case.stem(), source })
}

/// SHA-256 of the 16-bit codes, big-endian, row-major.
fn pixels_hash(codes: &[[u16; 4]]) -> String {
    let mut h = Sha256::new();
    for p in codes {
        for c in p {
            h.update(c.to_be_bytes());
        }
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

fn entry_for(case: &Case, render: &Render, codes: &[[u16; 4]]) -> Entry {
    Entry {
        scene_file: case.scene_path.display().to_string(),
        frame_hash: case.frame.content_hash(),
        reference_version: reference::VERSION,
        width: render.image.width,
        height: render.image.height,
        pixels_hash: pixels_hash(codes),
        exempt_pixels: render.mask.count(),
    }
}

/// Compares a fresh render with what is on disk; `None` means identical.
fn compare_on_disk(case: &Case, dir: &Path, image: &Image, mask: &Mask) -> Result<Option<Status>, GoldenError> {
    let (path, mask_path) = (case.image_path(dir), case.mask_path(dir));
    if !path.exists() || !mask_path.exists() {
        return Ok(Some(Status::Missing));
    }
    let (w, h, on_disk) = framebuffer::read_rgba16_png(&path)?;
    let fresh = image.to_unorm16();
    let mask_differs = framebuffer::read_mask_png(&mask_path)? != *mask;
    if (w, h) != (image.width, image.height) {
        return Ok(Some(Status::SceneChanged));
    }
    let (mut pixels, mut max_code_diff) = (0, 0);
    for (a, b) in on_disk.iter().zip(&fresh) {
        let d = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        if d > 0 {
            pixels += 1;
            max_code_diff = max_code_diff.max(d);
        }
    }
    Ok((pixels > 0 || mask_differs).then_some(Status::PixelsChanged { pixels, max_code_diff, mask_differs }))
}

/// The status of one case against the manifest, rendering it only when the manifest says it is current.
fn status_of(case: &Case, dir: &Path, manifest: &Manifest) -> Result<(Status, Option<Render>), GoldenError> {
    let Some(entry) = manifest.golden.get(&case.stem()) else {
        return Ok((Status::Missing, None));
    };
    if entry.reference_version != reference::VERSION {
        let status = Status::ReferenceVersionChanged { recorded: entry.reference_version, current: reference::VERSION };
        return Ok((status, None));
    }
    if entry.frame_hash != case.frame.content_hash() {
        return Ok((Status::SceneChanged, None));
    }
    let render = render(case)?;
    let status = compare_on_disk(case, dir, &render.image, &render.mask)?.unwrap_or(Status::Current);
    Ok((status, Some(render)))
}

fn orphans(manifest: &Manifest, cases: &[Case]) -> Vec<String> {
    manifest.golden.keys().filter(|stem| !cases.iter().any(|c| &c.stem() == *stem)).cloned().collect()
}

/// Every golden that is not current (empty when all are), each with the command that regenerates it.
/// Every current golden has been re-rendered and matched bit for bit.
pub fn check(dir: &Path, cases: &[Case]) -> Result<Vec<Problem>, GoldenError> {
    let manifest = Manifest::load(dir)?;
    let mut problems = Vec::new();
    for case in cases {
        let (status, _) = status_of(case, dir, &manifest)?;
        if status != Status::Current {
            problems.push(Problem { stem: case.stem(), status, path: case.image_path(dir) });
        }
    }
    for stem in orphans(&manifest, cases) {
        problems.push(Problem { path: dir.join(format!("{stem}.png")), stem, status: Status::Orphan });
    }
    Ok(problems)
}

/// Brings every golden up to date: renders each case and rewrites (atomically: temporary file + rename)
/// only the images, masks and manifest entries that are not current; removes orphans.
///
/// Under [`Policy::CheckOnly`] nothing is written and any golden not current is an error listing each
/// one with the command that regenerates it.
pub fn bless(dir: &Path, cases: &[Case], policy: Policy) -> Result<BlessReport, GoldenError> {
    let mut manifest = Manifest::load(dir)?;
    let mut report = BlessReport::default();
    let mut problems = Vec::new();
    for case in cases {
        let stem = case.stem();
        let (status, render) = status_of(case, dir, &manifest)?;
        if status == Status::Current {
            report.unchanged.push(stem);
            continue;
        }
        if policy == Policy::CheckOnly {
            problems.push(Problem { stem, status, path: case.image_path(dir) });
            continue;
        }
        let render = match render {
            Some(r) => r,
            None => self::render(case)?,
        };
        let codes = render.image.to_unorm16();
        framebuffer::write_rgba16_png(&case.image_path(dir), &render.image)?;
        framebuffer::write_mask_png(&case.mask_path(dir), &render.mask)?;
        manifest.golden.insert(stem.clone(), entry_for(case, &render, &codes));
        // The manifest is saved after each golden, so an interrupted bless leaves a consistent state.
        manifest.save(dir)?;
        report.written.push((stem, status));
    }
    for stem in orphans(&manifest, cases) {
        if policy == Policy::CheckOnly {
            problems.push(Problem { path: dir.join(format!("{stem}.png")), stem, status: Status::Orphan });
            continue;
        }
        manifest.golden.remove(&stem);
        manifest.save(dir)?;
        for path in [dir.join(format!("{stem}.png")), dir.join(format!("{stem}.mask.png"))] {
            if let Err(source) = std::fs::remove_file(&path) {
                if source.kind() != std::io::ErrorKind::NotFound {
                    return Err(GoldenError::Io { path, source });
                }
            }
        }
        report.removed.push(stem);
    }
    if !problems.is_empty() {
        let list = problems.iter().map(|p| format!("  - {p}")).collect::<Vec<_>>().join("\n");
        return Err(GoldenError::NotCurrent { count: problems.len(), list });
    }
    Ok(report)
}
