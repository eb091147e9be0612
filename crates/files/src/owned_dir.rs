//! Output folders the project owns: created by it, or empty when it took them, and marked so.
//!
//! A run that writes many files under a folder the user names (failure images, renders) writes only
//! into a folder it owns, so that a slip like `--artifacts /` or `--artifacts ~` is refused instead of
//! scattering files among the user's own.

use std::path::Path;

use crate::{write_atomic, FileError};

/// Makes `dir` a folder this project owns, or refuses: a missing `dir` is created (with its parents) and
/// an empty one taken, each marked with the file `marker` (holding `note`, for whoever finds it); one
/// already holding `marker` is ours. Anything else — a folder with other files and no marker, or a path
/// that is not a folder — is an error naming it and what to do, and nothing is written.
pub fn claim_dir(dir: &Path, marker: &str, note: &str) -> Result<(), FileError> {
    match check_claimable(dir, marker)? {
        Claim::Ours => Ok(()),
        Claim::Missing => {
            std::fs::create_dir_all(dir).map_err(|e| FileError::write(dir, e))?;
            write_atomic(&dir.join(marker), note.as_bytes())
        }
        Claim::Empty => write_atomic(&dir.join(marker), note.as_bytes()),
    }
}

/// What [`check_claimable`] found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Claim {
    /// No folder yet: claiming creates it.
    Missing,
    /// An empty folder: claiming marks it.
    Empty,
    /// Already marked as the project's.
    Ours,
}

/// Whether [`claim_dir`] would take `dir`, without writing anything: for a run that must find a foreign
/// folder before its work, but writes (and so claims) only once the work has succeeded.
pub fn check_claimable(dir: &Path, marker: &str) -> Result<Claim, FileError> {
    match std::fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Claim::Missing),
        Err(e) => Err(FileError::write(dir, e)),
        Ok(m) if !m.is_dir() => Err(FileError::NotAFolder { path: dir.to_path_buf() }),
        Ok(_) => {
            if std::fs::symlink_metadata(dir.join(marker)).is_ok_and(|m| m.is_file()) {
                return Ok(Claim::Ours);
            }
            let mut entries =
                std::fs::read_dir(dir).map_err(|source| FileError::Io { path: dir.to_path_buf(), source })?;
            match entries.next() {
                Some(_) => Err(FileError::ForeignDir { dir: dir.to_path_buf(), marker: marker.to_string() }),
                None => Ok(Claim::Empty),
            }
        }
    }
}

/// An output folder held for one run: while it lives, no other run can claim the folder with
/// [`claim_dir_locked`] (an advisory `flock` on the folder itself, released by the kernel when the
/// process ends however it ends, so a killed run never leaves the folder locked).
#[derive(Debug)]
pub struct DirLock {
    _folder: std::fs::File,
}

/// [`claim_dir`] for a whole run: locks `dir` first (creating it if missing), then claims it, so a
/// second run into the same folder is told plainly that another holds it ([`FileError::Busy`]) instead of
/// finding the first one's half-written files and calling the folder foreign. Keep the lock for as long
/// as the run writes there.
pub fn claim_dir_locked(dir: &Path, marker: &str, note: &str) -> Result<DirLock, FileError> {
    match std::fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            std::fs::create_dir_all(dir).map_err(|e| FileError::write(dir, e))?;
        }
        Err(e) => return Err(FileError::write(dir, e)),
        Ok(m) if !m.is_dir() => return Err(FileError::NotAFolder { path: dir.to_path_buf() }),
        Ok(_) => {}
    }
    let held = lock_existing(dir)?;
    claim_dir(dir, marker, note)?;
    Ok(held)
}

/// Locks the existing folder `dir` for this run, or says another run holds it ([`FileError::Busy`]).
pub(crate) fn lock_existing(dir: &Path) -> Result<DirLock, FileError> {
    let folder = std::fs::File::open(dir).map_err(|source| FileError::Io { path: dir.to_path_buf(), source })?;
    lock(&folder).map_err(|e| match e.kind() {
        std::io::ErrorKind::WouldBlock => FileError::Busy { dir: dir.to_path_buf() },
        _ => FileError::Io { path: dir.to_path_buf(), source: e },
    })?;
    Ok(DirLock { _folder: folder })
}

/// An exclusive, non-blocking advisory lock on `file` (a folder opened for reading).
fn lock(file: &std::fs::File) -> std::io::Result<()> {
    use std::os::fd::AsRawFd;
    // SAFETY: flock takes a file descriptor this `File` owns for the call's duration; no memory is shared.
    let status = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) };
    if status == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atomic::scratch;

    const MARK: &str = ".owned";

    #[test]
    fn claims_new_and_empty_folders_and_keeps_its_own() {
        let dir = scratch("claim");
        let new = dir.join("a").join("b");
        claim_dir(&new, MARK, "note").unwrap();
        assert_eq!(std::fs::read_to_string(new.join(MARK)).unwrap(), "note");
        std::fs::write(new.join("x.png"), b"").unwrap();
        claim_dir(&new, MARK, "note").unwrap();

        let empty = dir.join("empty");
        std::fs::create_dir(&empty).unwrap();
        claim_dir(&empty, MARK, "note").unwrap();
        assert!(empty.join(MARK).is_file());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_locked_folder_is_busy_for_a_second_run_even_beside_the_first_runs_temporaries() {
        let dir = scratch("locked");
        let out = dir.join("report");
        let first = claim_dir_locked(&out, MARK, "note").unwrap();
        // What the first run is in the middle of writing: a second run must not call it foreign.
        std::fs::write(out.join(format!("{MARK}.4242.tmp")), b"half").unwrap();
        let busy = claim_dir_locked(&out, MARK, "note").unwrap_err();
        assert!(matches!(busy, FileError::Busy { .. }), "{busy:?}");
        assert!(busy.to_string().contains("another shadecheck run"), "{busy}");
        drop(first);
        claim_dir_locked(&out, MARK, "note").expect("free again once the first run is over");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn refuses_a_folder_of_someone_else_s_files_and_writes_nothing() {
        let dir = scratch("foreign");
        std::fs::write(dir.join("thesis.tex"), b"mine").unwrap();
        let err = claim_dir(&dir, MARK, "note").unwrap_err();
        assert!(matches!(err, FileError::ForeignDir { .. }), "{err:?}");
        let message = err.to_string();
        assert!(message.contains(&dir.display().to_string()) && message.contains("new or empty folder"), "{message}");
        assert!(!dir.join(MARK).exists());
        let file = dir.join("thesis.tex");
        assert!(matches!(claim_dir(&file, MARK, "note"), Err(FileError::NotAFolder { .. })));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
