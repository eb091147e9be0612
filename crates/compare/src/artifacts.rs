//! The files a failed comparison leaves behind, so whoever reads the failure can look at it.

use std::path::{Path, PathBuf};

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

/// Writes `<stem>.expected.png`, `<stem>.actual.png` and `<stem>.diff.png` into `dir` (created if missing)
/// as 16-bit RGBA PNGs, each atomically, and returns their paths. The diff is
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

    #[test]
    fn artifacts_are_written_and_read_back() {
        let dir = std::env::temp_dir().join(format!("compare-artifacts-{}", std::process::id()));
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
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
