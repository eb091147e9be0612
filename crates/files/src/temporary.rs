//! The temporary files of [`crate::write_atomic`]: `.<name>.<pid>.tmp` beside the target, and finding
//! the ones a killed process left behind.

use std::path::{Path, PathBuf};

use crate::FileError;

/// A temporary file [`crate::write_atomic`] left behind: its writer died between creating and renaming it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Temporary {
    /// The temporary file itself.
    pub path: PathBuf,
    /// The file name it was to be renamed to, e.g. `cube.phong.png`.
    pub target: String,
    /// The process that wrote it.
    pub pid: u32,
}

/// `<dir>/.<name>.<pid>.tmp` for `<dir>/<name>`: hidden, beside the target (so the rename stays on one
/// file system), and named by process so concurrent writers never share one.
pub(crate) fn temporary_path(path: &Path) -> PathBuf {
    let file_name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{file_name}.{}.tmp", std::process::id()))
}

/// Parses a temporary's file name into (target name, pid).
fn parse(name: &str) -> Option<(&str, u32)> {
    let (target, pid) = name.strip_prefix('.')?.strip_suffix(".tmp")?.rsplit_once('.')?;
    let pid = pid.parse().ok().filter(|_| pid.bytes().all(|b| b.is_ascii_digit()))?;
    Some((target, pid)).filter(|(t, _)| !t.is_empty())
}

/// Whether a process with this id is running. Linux answers through `/proc`; where there is no `/proc`
/// every other process's temporary counts as stale (two writers into one folder would race anyway).
pub(crate) fn alive(pid: u32) -> bool {
    Path::new("/proc/self").exists() && Path::new("/proc").join(pid.to_string()).exists()
}

/// The temporaries directly in `dir` that no running writer will rename: our naming, a regular file,
/// and its process neither this one nor alive. An absent `dir` has none. Sorted by path.
pub fn stale_temporaries(dir: &Path) -> Result<Vec<Temporary>, FileError> {
    let io = |source| FileError::Io { path: dir.to_path_buf(), source };
    let entries = match std::fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io(e)),
    };
    let mut stale = Vec::new();
    for entry in entries {
        let entry = entry.map_err(io)?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some((target, pid)) = parse(&name) else { continue };
        if pid == std::process::id() || alive(pid) || !entry.file_type().map_err(io)?.is_file() {
            continue;
        }
        stale.push(Temporary { path: entry.path(), target: target.to_string(), pid });
    }
    stale.sort_by(|a, b| a.path.cmp(&b.path));
    Ok(stale)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atomic::scratch;

    #[test]
    fn names_parse_back() {
        assert_eq!(parse(".cube.phong.png.29850.tmp"), Some(("cube.phong.png", 29850)));
        assert_eq!(parse(".manifest.toml.7.tmp"), Some(("manifest.toml", 7)));
        for other in ["cube.png", ".cube.png.tmp", ".cube.png.+5.tmp", "..5.tmp", "x.5.tmp", ".cube.png.5.tmp~"] {
            assert_eq!(parse(other), None, "{other}");
        }
        let own = temporary_path(Path::new("d/a.png"));
        assert_eq!(parse(own.file_name().unwrap().to_str().unwrap()), Some(("a.png", std::process::id())));
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn only_dead_writers_temporaries_are_stale() {
        let dir = scratch("stale");
        // PIDs above the kernel's maximum (4194304) can never be running.
        let dead = dir.join(".a.png.4999999.tmp");
        let own = temporary_path(&dir.join("b.png"));
        let live = dir.join(format!(".c.png.{}.tmp", std::os::unix::process::parent_id()));
        for p in [&dead, &own, &live, &dir.join("d.png"), &dir.join(".e.png.x.tmp")] {
            std::fs::write(p, b"").unwrap();
        }
        std::fs::create_dir(dir.join(".f.png.4999998.tmp")).unwrap();
        let stale = stale_temporaries(&dir).unwrap();
        assert_eq!(stale, [Temporary { path: dead, target: "a.png".into(), pid: 4999999 }]);
        assert_eq!(stale_temporaries(&dir.join("absent")).unwrap(), []);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
