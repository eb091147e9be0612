//! The atomic file write every writer in the project uses, and the checks that keep it from replacing
//! anything but a regular file.
//!
//! Choice: a symbolic link, pipe (FIFO), device, socket or folder at the output path is refused, never
//! written through. Writing through would give up atomicity (a reader of a pipe or device sees a torn
//! image when a run fails midway), and replacing would destroy what the path named (`--out /dev/stdout`
//! as root would replace the system's link with a PNG). A refusal names the path and what to name instead.

use std::io::Write;
use std::path::Path;

use crate::temporary::temporary_path;
use crate::FileError;

/// Writes `bytes` to `path` atomically: into a temporary file beside it, flushed to disk, then renamed
/// over `path`. An interrupted run leaves either the old file or the new one, never a torn one.
///
/// Errors: [`FileError::NotRegularFile`] when `path` exists and is not a regular file (see the module
/// docs: links, pipes and devices are refused, not written through); [`FileError::Write`], one message
/// with the OS's reason and advice, when the folder cannot be created or written.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    write_replacing(path, bytes, true)
}

/// [`write_atomic`] without the flush to disk: for a cache whose every entry is verified when read
/// back (a power cut may leave an entry empty or short, which the reader rejects and recomputes), where
/// a flush per entry would cost more than the work it keeps. Readers still never see a torn file.
pub fn write_atomic_unsynced(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    write_replacing(path, bytes, false)
}

fn write_replacing(path: &Path, bytes: &[u8], sync: bool) -> Result<(), FileError> {
    refuse_non_regular(path)?;
    if let Some(dir) = parent(path) {
        std::fs::create_dir_all(dir).map_err(|e| FileError::write(dir, e))?;
    }
    let tmp = temporary_path(path);
    let result = (|| {
        // A temporary of our own name can only be a dead process's with our reused PID: ours to replace.
        // `create_new` then refuses to follow anything another process put there in between.
        let _ = std::fs::remove_file(&tmp);
        let mut f = std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        f.write_all(bytes)?;
        if sync {
            f.sync_all()?;
        }
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(|e| FileError::write(path, e))
}

/// Checks, before any work is done, that [`write_atomic`] could write `path`: it is absent or a regular
/// file, and the nearest existing folder on its way accepts a new file (probed by creating and removing
/// a temporary there). Creates nothing that remains, so a run can check all its outputs first.
pub fn check_writable(path: &Path) -> Result<(), FileError> {
    refuse_non_regular(path)?;
    let mut dir = parent(path).unwrap_or(Path::new(".")).to_path_buf();
    loop {
        match std::fs::metadata(&dir) {
            Ok(m) if m.is_dir() => break,
            Ok(_) => return Err(FileError::NotAFolder { path: dir }),
            // A relative path's first folder may be missing too (`--json new/x.json`): its parent is
            // the working directory.
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => match parent(&dir) {
                Some(up) => dir = up.to_path_buf(),
                None if dir.is_relative() && dir != Path::new(".") => dir = Path::new(".").to_path_buf(),
                None => return Err(FileError::write(path, e)),
            },
            Err(e) => return Err(FileError::write(&dir, e)),
        }
    }
    let probe = temporary_path(&dir.join(path.file_name().unwrap_or("probe".as_ref())));
    let _ = std::fs::remove_file(&probe);
    std::fs::OpenOptions::new().write(true).create_new(true).open(&probe).map_err(|e| FileError::write(path, e))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// Refuses a run whose outputs would replace one of its inputs or one another (`grade x.wgsl --json
/// x.wgsl`, `--out a --json a`): `outputs` are (option, path), `inputs` the files the run reads. Paths
/// are compared as the files they name (folders resolved, so `./x` and `x` are one), before anything runs.
pub fn check_outputs(inputs: &[&Path], outputs: &[(&str, &Path)]) -> Result<(), FileError> {
    let key = |p: &Path| -> std::path::PathBuf {
        let dir = parent(p).unwrap_or(Path::new("."));
        let dir = std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
        dir.join(p.file_name().unwrap_or_default())
    };
    for (k, (option, out)) in outputs.iter().enumerate() {
        if let Some(input) = inputs.iter().find(|i| key(i) == key(out)) {
            return Err(FileError::OutputIsInput { option: option.to_string(), path: input.to_path_buf() });
        }
        if let Some((other, _)) = outputs[..k].iter().find(|(_, o)| key(o) == key(out)) {
            return Err(FileError::OutputTwice {
                first: other.to_string(),
                second: option.to_string(),
                path: out.to_path_buf(),
            });
        }
    }
    Ok(())
}

/// `path`'s folder, or `None` for a bare file name (the working directory).
fn parent(path: &Path) -> Option<&Path> {
    path.parent().filter(|d| !d.as_os_str().is_empty())
}

/// [`FileError::NotRegularFile`] when `path` exists and is anything but a regular file (not following a
/// symbolic link: the link itself is what a rename would replace).
fn refuse_non_regular(path: &Path) -> Result<(), FileError> {
    let meta = match std::fs::symlink_metadata(path) {
        Ok(meta) => meta,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(FileError::write(path, e)),
    };
    let file_type = meta.file_type();
    if file_type.is_file() {
        return Ok(());
    }
    let (kind, hint) = if file_type.is_symlink() {
        let target = std::fs::read_link(path).map(|t| t.display().to_string()).unwrap_or_else(|_| "?".into());
        ("a symbolic link", format!(" (the link, not its target {target}, which you may name directly)"))
    } else if file_type.is_dir() {
        ("a folder", " (give a file name inside it)".to_string())
    } else {
        (special_kind(&file_type), " (images are not streamed into pipes or devices)".to_string())
    };
    Err(FileError::NotRegularFile { path: path.to_path_buf(), kind, hint })
}

#[cfg(unix)]
fn special_kind(file_type: &std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if file_type.is_fifo() {
        "a named pipe (FIFO)"
    } else if file_type.is_char_device() {
        "a character device"
    } else if file_type.is_block_device() {
        "a block device"
    } else if file_type.is_socket() {
        "a socket"
    } else {
        "a special file"
    }
}

#[cfg(not(unix))]
fn special_kind(_: &std::fs::FileType) -> &'static str {
    "a special file"
}

/// A fresh, empty scratch folder for a test.
#[cfg(test)]
pub(crate) fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("files-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_output_may_not_replace_an_input_or_another_output() {
        let dir = scratch("outputs");
        let input = dir.join("x.wgsl");
        std::fs::write(&input, b"fn f() {}").unwrap();
        let same = dir.join(".").join("x.wgsl");
        let err = check_outputs(&[&input], &[("--json", &same)]).unwrap_err();
        assert!(matches!(err, FileError::OutputIsInput { .. }) && err.to_string().starts_with("--json "), "{err}");
        let (a, b) = (dir.join("a.json"), dir.join("sub/../a.json"));
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        let err = check_outputs(&[&input], &[("--out", &a), ("--json", &b)]).unwrap_err();
        assert!(err.to_string().contains("--out and --json both name"), "{err}");
        check_outputs(&[&input], &[("--out", &a), ("--json", &dir.join("b.json"))]).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }

    use std::path::PathBuf;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn replaces_a_regular_file_and_leaves_no_temporary() {
        let dir = scratch("regular");
        let path = dir.join("sub").join("a.bin");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        assert_eq!(names(&dir.join("sub")), ["a.bin"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn refuses_to_replace_a_symlink_and_leaves_it_and_its_target_alone() {
        let dir = scratch("symlink");
        let target = dir.join("target.png");
        std::fs::write(&target, b"mine").unwrap();
        let link = dir.join("link.png");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        let err = write_atomic(&link, b"png").unwrap_err();
        assert!(matches!(err, FileError::NotRegularFile { kind: "a symbolic link", .. }), "{err:?}");
        let message = err.to_string();
        assert!(message.contains("link.png") && message.contains("name a regular file"), "{message}");
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(&target).unwrap(), b"mine");
        assert!(check_writable(&link).is_err());
        assert_eq!(names(&dir), ["link.png", "target.png"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn refuses_a_fifo_without_opening_it() {
        let dir = scratch("fifo");
        let fifo = dir.join("pipe.png");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status().expect("mkfifo runs");
        assert!(made.success());
        // Opening a FIFO for writing would block with no reader: returning at all shows it was not opened.
        let err = write_atomic(&fifo, b"png").unwrap_err();
        assert!(matches!(err, FileError::NotRegularFile { kind: "a named pipe (FIFO)", .. }), "{err:?}");
        assert!(check_writable(&fifo).is_err());
        assert_eq!(names(&dir), ["pipe.png"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn refuses_a_folder() {
        let dir = scratch("folder");
        let err = write_atomic(&dir, b"x").unwrap_err();
        assert!(matches!(err, FileError::NotRegularFile { kind: "a folder", .. }), "{err:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A folder this process may not write into: a read-only one, or (as root, whom permissions do not
    /// stop) sysfs, which refuses new files to everyone.
    #[cfg(unix)]
    fn unwritable_folder(dir: &Path) -> Option<PathBuf> {
        use std::os::unix::fs::PermissionsExt;
        let locked = dir.join("locked");
        std::fs::create_dir(&locked).unwrap();
        std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
        if std::fs::File::create(locked.join("probe")).is_err() {
            return Some(locked);
        }
        Some(PathBuf::from("/sys")).filter(|sys| std::fs::File::create(sys.join("probe")).is_err())
    }

    #[cfg(unix)]
    #[test]
    fn an_unwritable_folder_is_one_message_with_the_path_and_advice() {
        let dir = scratch("read-only");
        let Some(locked) = unwritable_folder(&dir) else {
            println!("skipped: no folder here refuses writes to this user");
            return;
        };
        let path = locked.join("x.png");
        let err = write_atomic(&path, b"x").unwrap_err();
        assert!(matches!(&err, FileError::Write { path: p, .. } if *p == path), "{err:?}");
        assert!(std::error::Error::source(&err).is_none(), "the OS error is not repeated as a cause");
        let message = err.to_string();
        assert!(message.starts_with(&format!("cannot write {}: ", path.display())), "{message}");
        assert!(message.contains("make the folder writable, or choose a path"), "{message}");
        assert_eq!(message.matches("denied").count() + message.matches("not permitted").count(), 1, "{message}");
        assert!(check_writable(&path).is_err(), "check_writable sees it before any work");
        assert!(!path.exists());
        let _ = std::process::Command::new("chmod").arg("-R").arg("u+w").arg(&dir).status();
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_relative_path_under_a_new_folder_is_writable() {
        // Relative to the working directory, which the test must not change: a name no run leaves.
        let new = format!("files-new-{}", std::process::id());
        check_writable(&Path::new(&new).join("x.json")).unwrap();
        check_writable(&Path::new(&new).join("deeper").join("x.json")).unwrap();
        assert!(!Path::new(&new).exists(), "the check creates nothing");
    }

    #[test]
    fn check_writable_creates_nothing() {
        let dir = scratch("probe");
        check_writable(&dir.join("new").join("deeper").join("x.png")).unwrap();
        check_writable(&dir.join("x.png")).unwrap();
        assert_eq!(names(&dir), Vec::<String>::new());
        std::fs::write(dir.join("file"), b"").unwrap();
        let message = check_writable(&dir.join("file").join("x.png")).unwrap_err().to_string();
        assert!(message.contains("file/x.png") && message.contains("not a folder"), "{message}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
