//! A many-file output written in full beside its folder, then switched into the folder's place in one
//! step, so a reader sees the old contents or the new ones — never a mixture, and never files a
//! previous, larger run left behind.
//!
//! Layout: the run writes into `.<name>.<pid>.staging` beside `<name>` (the same parent, so the switch is
//! a rename on one file system). [`Staged::publish`] exchanges the two folders atomically
//! (`renameat2(RENAME_EXCHANGE)`, Linux ≥ 3.15) and removes the old contents. Where the file system
//! cannot exchange, it renames the old folder aside and the new one into place: for that instant the
//! folder is absent, which a reader sees as "no report yet", still not as a mixture.
//!
//! A killed run leaves its staging folder behind; the next run into the same folder removes it (its
//! writer is dead and it carries the project's marker) before it starts.

use std::path::{Path, PathBuf};

use crate::owned_dir::lock_existing;
use crate::{check_claimable, Claim, DirLock, FileError};

/// A folder being written for one run: held ([`DirLock`]) from [`stage_dir`] until dropped, its new
/// contents in [`Staged::path`] until [`Staged::publish`]. Dropped unpublished (the run failed), the new
/// contents are removed and the folder is left as it was.
#[derive(Debug)]
pub struct Staged {
    /// Where the contents will be published.
    target: PathBuf,
    /// Where the run writes them meanwhile.
    staging: PathBuf,
    _lock: DirLock,
    published: bool,
}

/// Starts a run that replaces the contents of `dir`, a folder the project owns or may take (as
/// [`crate::claim_dir`] decides, with `marker` holding `note`): locks `dir` for the run (creating and
/// marking it when missing, so a second run is refused with [`FileError::Busy`]), removes what killed
/// runs left beside it, and creates an empty, marked staging folder for the new contents.
///
/// `dir` is resolved first, so a link to a folder publishes into the folder it names.
pub fn stage_dir(dir: &Path, marker: &str, note: &str) -> Result<Staged, FileError> {
    let claim = check_claimable(dir, marker)?;
    if claim == Claim::Missing {
        std::fs::create_dir_all(dir).map_err(|e| FileError::write(dir, e))?;
    }
    let target = std::fs::canonicalize(dir).map_err(|source| FileError::Io { path: dir.to_path_buf(), source })?;
    let lock = lock_existing(&target)?;
    // Marked only once locked: a run that finds it Busy must not touch it.
    if claim != Claim::Ours {
        crate::write_atomic(&target.join(marker), note.as_bytes())?;
    }
    let (parent, name) = match (target.parent(), target.file_name()) {
        (Some(parent), Some(name)) => (parent, name.to_string_lossy().into_owned()),
        _ => return Err(FileError::NotAFolder { path: target }),
    };
    remove_dead_stagings(parent, &name, marker);
    let staging = parent.join(format!(".{name}.{}.staging", std::process::id()));
    if std::fs::symlink_metadata(&staging).is_ok() {
        // Our own PID's leftover (a dead process with the same id): ours to replace.
        std::fs::remove_dir_all(&staging).map_err(|e| FileError::write(&staging, e))?;
    }
    std::fs::create_dir(&staging).map_err(|e| FileError::write(&staging, e))?;
    crate::write_atomic(&staging.join(marker), note.as_bytes())?;
    Ok(Staged { target, staging, _lock: lock, published: false })
}

impl Staged {
    /// The folder the run writes its new contents into.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The folder the contents will be published as (resolved).
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// `path` with the staging folder replaced by the target, for a path recorded now and read after
    /// publishing (an image's path in a gradebook). Paths outside the staging folder are unchanged.
    pub fn published_path(&self, path: &Path) -> PathBuf {
        match path.strip_prefix(&self.staging) {
            Ok(rest) => self.target.join(rest),
            Err(_) => path.to_path_buf(),
        }
    }

    /// Switches the new contents into place and removes the old ones. The folder stays locked until
    /// the `Staged` is dropped.
    pub fn publish(mut self) -> Result<PathBuf, FileError> {
        exchange(&self.staging, &self.target)?;
        self.published = true;
        // The staging path now holds the old contents (a folder this project owned and marked).
        let _ = std::fs::remove_dir_all(&self.staging);
        Ok(self.target.clone())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.published {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// Puts `new` at `target` and the old `target` at `new`, atomically where the system can.
fn exchange(new: &Path, target: &Path) -> Result<(), FileError> {
    match exchange_atomically(new, target) {
        Ok(()) => return Ok(()),
        Err(e) if !matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::ENOSYS) | Some(libc::ENOTSUP)) => {
            return Err(FileError::write(target, e));
        }
        Err(_) => {}
    }
    let aside = new.with_extension("old");
    let _ = std::fs::remove_dir_all(&aside);
    std::fs::rename(target, &aside).map_err(|e| FileError::write(target, e))?;
    if let Err(e) = std::fs::rename(new, target) {
        // Put the old contents back: a failed publish leaves the folder as it was.
        let _ = std::fs::rename(&aside, target);
        return Err(FileError::write(target, e));
    }
    std::fs::rename(&aside, new).map_err(|e| FileError::write(new, e))
}

#[cfg(target_os = "linux")]
fn exchange_atomically(a: &Path, b: &Path) -> std::io::Result<()> {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let c = |p: &Path| CString::new(p.as_os_str().as_bytes()).map_err(|_| std::io::ErrorKind::InvalidInput);
    let (a, b) = (c(a)?, c(b)?);
    // SAFETY: both arguments are NUL-terminated paths that outlive the call; no memory is shared.
    let status =
        unsafe { libc::renameat2(libc::AT_FDCWD, a.as_ptr(), libc::AT_FDCWD, b.as_ptr(), libc::RENAME_EXCHANGE) };
    if status == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange_atomically(_: &Path, _: &Path) -> std::io::Result<()> {
    Err(std::io::Error::from_raw_os_error(libc::ENOTSUP))
}

/// Removes `.<name>.<pid>.staging` folders (and their `.old` halves) beside `name` whose writer is
/// dead and that carry `marker`: what a killed run left. Best effort: one that cannot be removed stays.
fn remove_dead_stagings(parent: &Path, name: &str, marker: &str) {
    let Ok(entries) = std::fs::read_dir(parent) else { return };
    let prefix = format!(".{name}.");
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().into_owned();
        let Some(rest) = file_name.strip_prefix(&prefix) else { continue };
        let Some(pid) = rest.strip_suffix(".staging").or_else(|| rest.strip_suffix(".old")) else { continue };
        let Ok(pid) = pid.parse::<u32>() else { continue };
        let path = entry.path();
        let ours = std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir())
            && std::fs::symlink_metadata(path.join(marker)).is_ok_and(|m| m.is_file());
        if ours && pid != std::process::id() && !crate::temporary::alive(pid) {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atomic::scratch;

    const MARK: &str = ".test-marker";

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn publishing_replaces_the_old_contents_whole() {
        let root = scratch("staged-publish");
        let dir = root.join("report");
        let first = stage_dir(&dir, MARK, "note").unwrap();
        for name in ["a.html", "b.html", "c.html"] {
            crate::write_atomic(&first.path().join(name), b"first").unwrap();
        }
        // Until published, the folder holds only the marker.
        assert_eq!(names(&dir), [MARK]);
        first.publish().unwrap();
        assert_eq!(names(&dir), [MARK, "a.html", "b.html", "c.html"]);

        // A smaller second run leaves nothing of the first one behind.
        let second = stage_dir(&dir, MARK, "note").unwrap();
        crate::write_atomic(&second.path().join("a.html"), b"second").unwrap();
        let image = second.path().join("images/x.png");
        assert_eq!(second.published_path(&image), std::fs::canonicalize(&dir).unwrap().join("images/x.png"));
        second.publish().unwrap();
        assert_eq!(names(&dir), [MARK, "a.html"]);
        assert_eq!(std::fs::read(dir.join("a.html")).unwrap(), b"second");
        assert_eq!(names(&root), ["report"], "no staging folder is left beside it");
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_run_that_fails_leaves_the_old_contents_and_nothing_else() {
        let root = scratch("staged-fail");
        let dir = root.join("report");
        let first = stage_dir(&dir, MARK, "note").unwrap();
        crate::write_atomic(&first.path().join("a.html"), b"first").unwrap();
        first.publish().unwrap();
        {
            let failed = stage_dir(&dir, MARK, "note").unwrap();
            crate::write_atomic(&failed.path().join("half.html"), b"half").unwrap();
        }
        assert_eq!(names(&dir), [MARK, "a.html"]);
        assert_eq!(names(&root), ["report"]);
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_killed_runs_staging_folder_is_removed_by_the_next_run() {
        let root = scratch("staged-killed");
        let dir = root.join("report");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(MARK), "note").unwrap();
        // PID 0 is never a process of ours: a dead writer's folder, with the marker.
        let dead = root.join(".report.0.staging");
        std::fs::create_dir(&dead).unwrap();
        std::fs::write(dead.join(MARK), "note").unwrap();
        std::fs::write(dead.join("half.html"), "half").unwrap();
        // Without the marker it is not ours: left alone.
        let foreign = root.join(".report.1.old");
        std::fs::create_dir(&foreign).unwrap();
        let staged = stage_dir(&dir, MARK, "note").unwrap();
        assert!(!dead.exists());
        assert!(foreign.exists());
        drop(staged);
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_second_run_is_busy_and_a_foreign_folder_refused() {
        let root = scratch("staged-busy");
        let dir = root.join("report");
        let held = stage_dir(&dir, MARK, "note").unwrap();
        assert!(matches!(stage_dir(&dir, MARK, "note"), Err(FileError::Busy { .. })));
        drop(held);
        let foreign = root.join("mine");
        std::fs::create_dir(&foreign).unwrap();
        std::fs::write(foreign.join("notes.txt"), "mine").unwrap();
        assert!(matches!(stage_dir(&foreign, MARK, "note"), Err(FileError::ForeignDir { .. })));
        assert_eq!(names(&foreign), ["notes.txt"]);
        std::fs::remove_dir_all(&root).unwrap();
    }
}
