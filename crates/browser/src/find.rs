//! Which Chromium to run.

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};

use crate::BrowserError;

/// The names Chromium goes by on PATH, in the order they are tried (Debian's, Ubuntu's, Google's).
const NAMES: [&str; 4] = ["chromium", "chromium-browser", "google-chrome", "google-chrome-stable"];

/// Chromium's executable: `$SHADECHECK_CHROMIUM` if set (it must be an executable file), else the first
/// of `chromium`, `chromium-browser`, `google-chrome`, `google-chrome-stable` on PATH.
pub fn find_chromium() -> Result<PathBuf, BrowserError> {
    if let Some(chosen) = std::env::var_os("SHADECHECK_CHROMIUM").filter(|v| !v.is_empty()) {
        let chosen = PathBuf::from(chosen);
        return if executable(&chosen) { Ok(chosen) } else { Err(BrowserError::NotExecutable(chosen)) };
    }
    let path = std::env::var_os("PATH").ok_or(BrowserError::NotFound)?;
    let dirs: Vec<PathBuf> = std::env::split_paths(&path).collect();
    NAMES
        .iter()
        .flat_map(|name| dirs.iter().map(move |dir| dir.join(name)))
        .find(|candidate| executable(candidate))
        .ok_or(BrowserError::NotFound)
}

/// A regular file (after symlinks) with an execute bit.
fn executable(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
}
