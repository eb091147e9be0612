//! Temporary files an interrupted bless left in the golden folder.

use std::path::Path;

use crate::{GoldenError, Problem, Status, MANIFEST_FILE};

/// The stale temporaries of files bless writes (PNGs and the manifest) directly in `dir`, as problems;
/// see [`files::stale_temporaries`] for when one is stale. Others' files are never touched.
pub(crate) fn stale(dir: &Path) -> Result<Vec<Problem>, GoldenError> {
    Ok(files::stale_temporaries(dir)?
        .into_iter()
        .filter(|t| t.target.ends_with(".png") || t.target == MANIFEST_FILE)
        .map(|t| Problem {
            stem: t.path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(),
            status: Status::StaleTemporary { pid: t.pid },
            path: t.path,
        })
        .collect())
}

/// Removes the stale temporaries in `dir`; returns their paths.
pub(crate) fn remove_stale(dir: &Path) -> Result<Vec<std::path::PathBuf>, GoldenError> {
    let mut removed = Vec::new();
    for problem in stale(dir)? {
        match std::fs::remove_file(&problem.path) {
            Ok(()) => removed.push(problem.path),
            // Another bless got there first: it is gone either way.
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(source) => return Err(GoldenError::Io { path: problem.path, source }),
        }
    }
    Ok(removed)
}
