//! The files a failed comparison leaves behind, so whoever reads the failure can look at it.
//!
//! Choice: they are written only into a folder shadecheck owns — one it created or found empty, marked
//! with [`Artifacts::MARKER`] — rather than always into a fixed subfolder, so the paths a user names stay
//! the paths they get, and `--artifacts /` is refused instead of filling `/` with adapter folders.

use std::path::{Path, PathBuf};

use files::claim_dir;
use framebuffer::{write_rgba16_png, Image, Mask};
use serde::{Deserialize, Serialize};

use crate::{heat_map, CompareError, Comparison};

/// Where [`write_failure_artifacts`] put its files.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Artifacts {
    /// `<dir>/<stem>.expected.png`: the expected image, linear values as 16-bit codes.
    pub expected: PathBuf,
    /// `<dir>/<stem>.actual.png`: the actual image, likewise (NaN stored as 0, infinities clamped).
    pub actual: PathBuf,
    /// `<dir>/<stem>.diff.png`: the [`heat_map`] scaled to the comparison's tolerance.
    pub diff: PathBuf,
}

impl Artifacts {
    /// The file that marks a folder as shadecheck's artifacts folder.
    pub const MARKER: &'static str = ".shadecheck-artifacts";

    /// Takes `dir` as an artifacts folder, or refuses it: a missing folder is created, an empty one taken,
    /// each marked with [`Artifacts::MARKER`]; one already marked is ours. A folder holding other files
    /// and no marker (`--artifacts /`, `--artifacts ~`) is an error naming it, and nothing is written.
    ///
    /// Call it on the root a run was given before the run (it also finds an unwritable root early);
    /// [`write_failure_artifacts`] claims each folder it writes into the same way.
    ///
    /// A folder holding nothing but failure images by their names (`*.expected.png`, `*.actual.png`,
    /// `*.diff.png`, `*.flip.png`) is one written before folders were marked, and is marked now.
    pub fn claim(dir: &Path) -> Result<(), CompareError> {
        let note = "shadecheck writes its failure images (expected, actual, diff) here and may overwrite them.\n";
        if only_failure_images(dir) {
            files::write_atomic(&dir.join(Self::MARKER), note.as_bytes())?;
        }
        Ok(claim_dir(dir, Self::MARKER, note)?)
    }
}

/// Whether `dir` is an unmarked folder holding only regular files named as failure images.
fn only_failure_images(dir: &Path) -> bool {
    const NAMES: [&str; 4] = [".expected.png", ".actual.png", ".diff.png", ".flip.png"];
    let Ok(entries) = std::fs::read_dir(dir) else { return false };
    let mut any = false;
    for entry in entries {
        let Ok(entry) = entry else { return false };
        let name = entry.file_name().to_string_lossy().into_owned();
        if !entry.file_type().is_ok_and(|t| t.is_file()) || !NAMES.iter().any(|n| name.ends_with(n)) {
            return false;
        }
        any = true;
    }
    any
}

/// Writes `<stem>.expected.png`, `<stem>.actual.png` and `<stem>.diff.png` into `dir` as 16-bit RGBA
/// PNGs, each atomically, and returns their paths. `dir` must be ours by [`Artifacts::claim`]'s rule
/// (missing, empty, or marked), so failure images never land among files that are not shadecheck's. The diff is
/// `heat_map(expected, actual, mask, comparison.tolerance.max_abs)`, so red marks the tolerance.
///
/// Errors if the shapes disagree (as [`crate::compare`] would) or a file cannot be written.
pub fn write_failure_artifacts(
    dir: &Path,
    stem: &str,
    expected: &Image,
    actual: &Image,
    mask: &Mask,
    comparison: &Comparison,
) -> Result<Artifacts, CompareError> {
    let diff_image = heat_map(expected, actual, mask, comparison.tolerance.max_abs)?;
    Artifacts::claim(dir)?;
    let artifacts = Artifacts {
        expected: dir.join(format!("{stem}.expected.png")),
        actual: dir.join(format!("{stem}.actual.png")),
        diff: dir.join(format!("{stem}.diff.png")),
    };
    write_rgba16_png(&artifacts.expected, expected)?;
    write_rgba16_png(&artifacts.actual, actual)?;
    write_rgba16_png(&artifacts.diff, &diff_image)?;
    Ok(artifacts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{compare, Tolerance};
    use framebuffer::read_rgba16_png;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("compare-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn artifacts_are_written_and_read_back() {
        let dir = scratch("artifacts");
        let expected = Image::new(3, 2, [0.25, 0.5, 0.75, 1.0]);
        let mut actual = expected.clone();
        actual.set(2, 1, [0.25, 0.5, 0.5, 1.0]);
        let mask = Mask::none(3, 2);
        let c = compare(&expected, &actual, &mask, &Tolerance::new("t", 0.25, "test")).unwrap();
        let a = write_failure_artifacts(&dir, "sphere-phong", &expected, &actual, &mask, &c).unwrap();
        assert_eq!(a.diff, dir.join("sphere-phong.diff.png"));

        for (path, image) in [(&a.expected, &expected), (&a.actual, &actual)] {
            let (w, h, data) = read_rgba16_png(path).unwrap();
            assert_eq!((w, h), (3, 2));
            assert_eq!(data, image.to_unorm16(), "{}", path.display());
        }
        let (_, _, diff) = read_rgba16_png(&a.diff).unwrap();
        // The one differing pixel is off by exactly the tolerance: full red; the rest black.
        assert_eq!(diff[5], [65535, 0, 0, 65535]);
        assert!(diff[..5].iter().all(|p| *p == [0, 0, 0, 65535]));
        assert!(dir.join(Artifacts::MARKER).is_file());
        // A second failure in the same (now marked) folder is written too.
        write_failure_artifacts(&dir, "cube-phong", &expected, &actual, &mask, &c).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_folder_of_other_files_is_refused_and_nothing_is_written() {
        let dir = scratch("foreign");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("notes.txt"), b"mine").unwrap();
        let image = Image::new(1, 1, [0.0; 4]);
        let mask = Mask::none(1, 1);
        let c = compare(&image, &image, &mask, &Tolerance::new("t", 0.0, "test")).unwrap();
        let err = write_failure_artifacts(&dir, "s", &image, &image, &mask, &c).unwrap_err().to_string();
        assert!(err.contains(&dir.display().to_string()) && err.contains("new or empty folder"), "{err}");
        assert!(Artifacts::claim(&dir).is_err());
        // Failure images alone, as runs before the marker left them, are adopted.
        let legacy = dir.join("llvmpipe");
        std::fs::create_dir(&legacy).unwrap();
        std::fs::write(legacy.join("cube.phong.diff.png"), b"").unwrap();
        write_failure_artifacts(&legacy, "s", &image, &image, &mask, &c).unwrap();
        assert!(legacy.join(Artifacts::MARKER).is_file());
        std::fs::remove_dir_all(&legacy).unwrap();
        let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["notes.txt"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
