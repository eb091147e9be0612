//! Stage 1, read: a submission is a regular file of UTF-8 text, not empty and within a size limit.

use std::io::Read;
use std::path::Path;

use outcome::{Lang, Location, Message, Problem, Stage, Text};

/// The default size limit of a submission: real shaders are a few KB; a MiB leaves a wide margin and
/// keeps a hostile file from costing the grader more than a read.
pub const DEFAULT_MAX_BYTES: u64 = 1 << 20;

/// A file that was read: its path as given (diagnostics use it) and its text, BOM removed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceFile {
    pub file: String,
    pub source: String,
}

fn problem(message: Message, lang: Lang, location: Option<Location>) -> Box<Problem> {
    Box::new(Problem { stage: Stage::Read, message: Text::new(message, lang), location, detail: None })
}

/// Reads `path` as a submission of at most `max_bytes` bytes. `model` only names the template an empty
/// file is pointed to. Symlinks are followed (a student's folder may link to their file), but only to a
/// regular file; reading stops one byte past the limit, so a huge file or `/dev/zero` costs nothing.
pub fn read_submission(path: &Path, max_bytes: u64, model: &str, lang: Lang) -> Result<SourceFile, Box<Problem>> {
    let file = path.display().to_string();
    let reject = |message: Message| problem(message, lang, None);
    let meta = std::fs::metadata(path)
        .map_err(|e| reject(Message::new("read-not-found").arg("file", file.as_str()).arg("reason", e.to_string())))?;
    if !meta.is_file() {
        let kind = if meta.is_dir() { "a folder" } else { "a device, socket or pipe" };
        return Err(reject(Message::new("read-not-regular").arg("file", file.as_str()).arg("kind", kind)));
    }
    if meta.len() > max_bytes {
        return Err(reject(too_large(&file, meta.len(), max_bytes)));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(max_bytes.saturating_add(1)).read_to_end(&mut bytes))
        .map_err(|e| reject(Message::new("read-not-found").arg("file", file.as_str()).arg("reason", e.to_string())))?;
    if bytes.len() as u64 > max_bytes {
        // It grew while we read it.
        return Err(reject(too_large(&file, bytes.len() as u64, max_bytes)));
    }
    from_bytes(&file, bytes, max_bytes, model, lang)
}

/// The read stage on bytes already in memory (what [`read_submission`] does after reading the file).
pub fn from_bytes(
    file: &str,
    bytes: Vec<u8>,
    max_bytes: u64,
    model: &str,
    lang: Lang,
) -> Result<SourceFile, Box<Problem>> {
    if bytes.len() as u64 > max_bytes {
        return Err(problem(too_large(file, bytes.len() as u64, max_bytes), lang, None));
    }
    let source = decode(file, bytes, lang)?;
    if source.trim().is_empty() {
        return Err(problem(Message::new("read-empty").arg("file", file).arg("model", model), lang, None));
    }
    Ok(SourceFile { file: file.to_string(), source })
}

fn too_large(file: &str, bytes: u64, limit: u64) -> Message {
    Message::new("read-too-large").arg("file", file).arg("bytes", bytes as f64).arg("limit", limit as f64)
}

/// UTF-8 text without a byte-order mark, or the place of the first invalid byte.
fn decode(file: &str, mut bytes: Vec<u8>, lang: Lang) -> Result<String, Box<Problem>> {
    if bytes.starts_with(&[0xEF, 0xBB, 0xBF]) {
        bytes.drain(..3);
    }
    String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        // Safe: the prefix up to `valid_up_to` is valid UTF-8 by definition.
        let before = std::str::from_utf8(valid).unwrap_or_default();
        let line = before.matches('\n').count() as u32 + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() as u32 + 1;
        let source_line =
            String::from_utf8_lossy(&e.as_bytes()[line_start..]).lines().next().unwrap_or_default().to_string();
        let message = Message::new("read-not-utf8").arg("file", file).arg("line", line).arg("column", column);
        problem(message, lang, Some(Location { file: file.to_string(), line, column, source_line }))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("shadecheck-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        path
    }

    #[test]
    fn a_bom_is_dropped_and_text_kept() {
        let path = scratch("bom.wgsl", b"\xEF\xBB\xBF// hi\n");
        let s = read_submission(&path, DEFAULT_MAX_BYTES, "phong", Lang::En).unwrap();
        assert_eq!(s.source, "// hi\n");
    }

    #[test]
    fn latin1_is_rejected_at_its_line_and_column() {
        let path = scratch("latin1.wgsl", b"// ok\n// ilumina\xE7\xE3o\n");
        let p = read_submission(&path, DEFAULT_MAX_BYTES, "phong", Lang::En).unwrap_err();
        assert_eq!(p.message.message.id, "read-not-utf8");
        let at = p.location.unwrap();
        assert_eq!((at.line, at.column), (2, 11));
        assert!(p.message.text.ends_with(":2:11: the file is not UTF-8 text; save it as UTF-8 and hand it in again"));
    }

    #[test]
    fn empty_huge_and_special_files_are_rejected() {
        let empty = scratch("empty.wgsl", b"  \n");
        let p = read_submission(&empty, DEFAULT_MAX_BYTES, "gouraud", Lang::En).unwrap_err();
        assert!(p.message.text.contains("is empty; start from templates/gouraud.wgsl"), "{}", p.message.text);
        let big = scratch("big.wgsl", &vec![b' '; 2000]);
        let p = read_submission(&big, 1000, "phong", Lang::En).unwrap_err();
        assert_eq!(p.message.message.id, "read-too-large");
        let dir = read_submission(big.parent().unwrap(), 1000, "phong", Lang::En).unwrap_err();
        assert_eq!(dir.message.message.id, "read-not-regular");
        let zero = read_submission(Path::new("/dev/zero"), 1000, "phong", Lang::En).unwrap_err();
        assert_eq!(zero.message.message.id, "read-not-regular");
        let missing = read_submission(Path::new("/no/such/file.wgsl"), 1000, "phong", Lang::En).unwrap_err();
        assert_eq!(missing.message.message.id, "read-not-found");
    }
}
