//! Bringing the goldens up to date, repairing whatever is damaged.

use std::path::{Path, PathBuf};

use reference::Render;

use crate::check::orphans;
use crate::inspect::{inspect, render};
use crate::on_disk::pixels_hash;
use crate::{check, temporaries, Case, Entry, GoldenError, Manifest, Policy, Status, MANIFEST_FILE};

/// What [`bless`] did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BlessReport {
    /// Stems brought up to date, with the reason they were not current.
    pub written: Vec<(String, Status)>,
    /// Of `written`, the stems whose PNG and mask already held the fresh render bit for bit: only their
    /// manifest entry was rewritten, the files were left as they were.
    pub kept_images: Vec<String>,
    /// Stems already current, left untouched (but see `relabelled`).
    pub unchanged: Vec<String>,
    /// Of `unchanged`, the stems whose entry named the scene file otherwise than
    /// [`Case::scene_file`] does (e.g. by an absolute path, as manifests did before): only that field of
    /// the entry was rewritten.
    pub relabelled: Vec<String>,
    /// Orphan stems (goldens of no case given) removed, with `prune`.
    pub removed: Vec<String>,
    /// Orphan stems left as they were, without `prune`: removing goldens of scenes the caller did not
    /// name (`bless --scenes` a folder of one) needs asking for.
    pub kept_orphans: Vec<String>,
    /// Manifest entries whose key is not a plain file stem (`../victim`, an absolute path): dropped
    /// from the manifest, and no file was touched for them — a path is never built from one.
    pub dropped_entries: Vec<String>,
    /// Why the manifest was rebuilt from scratch (it could not be read or parsed); `None` if it was fine.
    pub rebuilt_manifest: Option<String>,
    /// Temporary files of interrupted blesses, removed.
    pub removed_temporaries: Vec<PathBuf>,
}

fn entry_for(case: &Case, render: &Render, codes: &[[u16; 4]]) -> Entry {
    Entry {
        scene_file: case.scene_file(),
        frame_hash: case.frame.content_hash(),
        reference_version: reference::VERSION,
        width: render.image.width,
        height: render.image.height,
        pixels_hash: pixels_hash(codes),
        exempt_pixels: render.mask.count(),
    }
}

/// Whether `stem` can name a golden file inside the golden folder: one path component, not hidden, no
/// separator, no `..`, nothing absolute.
fn plain_stem(stem: &str) -> bool {
    !stem.is_empty()
        && !stem.starts_with('.')
        && !stem.contains(['/', '\\', '\0'])
        && std::path::Path::new(stem).components().count() == 1
}

/// Refuses to bless into a folder that is not a golden folder: one that exists, holds other files and
/// neither the manifest nor only golden images (`*.png`, a golden folder whose manifest was lost) nor
/// hidden files (our temporaries). `bless --golden ~` must not fill someone's folder with PNGs.
fn golden_folder(dir: &Path) -> Result<(), GoldenError> {
    match files::check_claimable(dir, MANIFEST_FILE) {
        Ok(_) => Ok(()),
        Err(e @ files::FileError::ForeignDir { .. }) => {
            let entries =
                std::fs::read_dir(dir).map_err(|source| GoldenError::Io { path: dir.to_path_buf(), source })?;
            let only_goldens = entries.flatten().all(|e| {
                let name = e.file_name().to_string_lossy().into_owned();
                (name.ends_with(".png") || name.starts_with('.')) && e.file_type().is_ok_and(|t| t.is_file())
            });
            if only_goldens {
                Ok(())
            } else {
                Err(GoldenError::File(e))
            }
        }
        Err(e) => Err(GoldenError::File(e)),
    }
}

/// Brings every golden up to date: renders each case and rewrites (atomically: temporary file + rename)
/// only the images, masks and manifest entries that are not current; with `prune`, removes orphans (the
/// goldens of no case given), else lists them in [`BlessReport::kept_orphans`]. Nothing outside `dir`
/// is ever touched: a manifest key that is not a plain stem is dropped, never made into a path.
///
/// It repairs what it finds damaged: an unreadable PNG or mask, or one of the wrong size, is rewritten;
/// an unreadable manifest is rebuilt from scratch (PNGs that still match the reference are kept as they
/// are); temporaries left by an interrupted bless are removed.
///
/// Under [`Policy::CheckOnly`] nothing is written and any problem [`check`] finds is an error listing
/// every one with the command that regenerates it.
pub fn bless(dir: &Path, cases: &[Case], policy: Policy, prune: bool) -> Result<BlessReport, GoldenError> {
    let mut report = BlessReport::default();
    if policy == Policy::CheckOnly {
        let problems = check(dir, cases)?;
        if problems.is_empty() {
            report.unchanged = cases.iter().map(Case::stem).collect();
            return Ok(report);
        }
        let list = problems.iter().map(|p| format!("  - {p}")).collect::<Vec<_>>().join("\n");
        return Err(GoldenError::NotCurrent { count: problems.len(), list });
    }
    golden_folder(dir)?;
    report.removed_temporaries = temporaries::remove_stale(dir)?;
    let (mut manifest, damaged) = Manifest::load_or_damaged(dir);
    report.rebuilt_manifest = damaged.map(|p| match p.status {
        Status::ManifestUnreadable { reason } => reason,
        _ => p.to_string(),
    });
    for case in cases {
        let stem = case.stem();
        let inspection = inspect(case, dir, manifest.golden.get(&stem))?;
        if inspection.status == Status::Current {
            if let Some(entry) = manifest.golden.get_mut(&stem).filter(|e| e.scene_file != case.scene_file()) {
                entry.scene_file = case.scene_file();
                manifest.save(dir)?;
                report.relabelled.push(stem.clone());
            }
            report.unchanged.push(stem);
            continue;
        }
        let render = match inspection.render {
            Some(r) => r,
            None => render(case)?,
        };
        let codes = render.image.to_unorm16();
        if inspection.golden.as_ref().is_some_and(|g| g.difference(&render).is_none()) {
            report.kept_images.push(stem.clone());
        } else {
            framebuffer::write_rgba16_png(&case.image_path(dir), &render.image)?;
            framebuffer::write_mask_png(&case.mask_path(dir), &render.mask)?;
        }
        manifest.golden.insert(stem.clone(), entry_for(case, &render, &codes));
        // The manifest is saved after each golden, so an interrupted bless leaves a consistent state.
        manifest.save(dir)?;
        report.written.push((stem, inspection.status));
    }
    for stem in orphans(&manifest, cases) {
        if !plain_stem(&stem) {
            manifest.golden.remove(&stem);
            manifest.save(dir)?;
            report.dropped_entries.push(stem);
            continue;
        }
        if !prune {
            report.kept_orphans.push(stem);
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
    if report.rebuilt_manifest.is_some() {
        // Even with nothing else to write, a damaged manifest is replaced.
        manifest.save(dir)?;
    }
    Ok(report)
}
