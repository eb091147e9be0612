//! The scene file's text, kept to turn byte spans into line:column positions and field names.

use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::error::{ErrorKind, Position, SceneError};

/// A scene file's path and text.
pub(crate) struct Source<'a> {
    pub path: &'a Path,
    pub text: &'a str,
}

impl Source<'_> {
    /// An error at byte span `span` of the text, blaming `field`.
    pub fn error(&self, span: Range<usize>, field: impl Into<String>, kind: ErrorKind) -> SceneError {
        SceneError {
            file: self.path.to_path_buf(),
            position: Some(Position::of_offset(self.text, span.start)),
            field: Some(field.into()),
            kind: Box::new(kind),
        }
    }

    /// Converts a TOML error: a syntax error when the text is not TOML (`syntax`), else a schema error. The
    /// position comes from the error's span; the field from the message (`missing field`, `unknown field`)
    /// or from the key written at that position.
    pub fn toml_error(&self, error: &toml::de::Error, syntax: bool) -> SceneError {
        let message = error.message().trim().replace('\n', ": ");
        let mut offset = error.span().map(|s| s.start);
        if syntax {
            offset = offset.map(|o| unterminated_from(self.text, o));
        }
        let position = offset.map(|o| Position::of_offset(self.text, o));
        let table = offset.map(|o| table_at(self.text, o)).unwrap_or_default();
        let quoted = backquoted(&message);
        let header = offset.and_then(|o| header_at(self.text, o));
        let field = if message.starts_with("unknown field")
            && header.as_deref().zip(quoted).is_some_and(|(h, key)| h == key || h.ends_with(&format!(".{key}")))
        {
            // An unknown table (`[extra]`, `[camera.extra]`): the key is the header itself, not a key in it.
            header
        } else if message.starts_with("missing field") || message.starts_with("unknown field") {
            quoted.map(|key| join(&table, key))
        } else if header.is_some() {
            header
        } else {
            offset.and_then(|o| key_at(self.text, o)).map(|key| join(&table, &key))
        }
        .or_else(|| (!table.is_empty()).then(|| table.clone()));
        let kind = if syntax { ErrorKind::Syntax { message } } else { ErrorKind::Schema { message } };
        SceneError { file: PathBuf::from(self.path), position, field, kind: Box::new(kind) }
    }
}

/// A syntax error reported at the start of a line (nothing but blanks before it) is nearly always an
/// unterminated construct from above (`eye = [0, 0, 5` with no `]`): blame the end of the previous
/// non-blank line instead. Other offsets are returned unchanged.
fn unterminated_from(text: &str, offset: usize) -> usize {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    if line_start == 0 || !text[line_start..offset].trim().is_empty() {
        return offset;
    }
    let before = text[..line_start].trim_end();
    if before.is_empty() {
        offset
    } else {
        before.len()
    }
}

/// The table named on a `[name]` / `[[name]]` header line holding byte `offset`, even if the header is
/// malformed (`[camera` names `camera`).
fn header_at(text: &str, offset: usize) -> Option<String> {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text[start..end].trim();
    let name = line.strip_prefix('[')?.split('#').next()?.trim_matches(['[', ']', ' ', '\t']);
    (!name.is_empty()).then(|| name.to_string())
}

fn join(table: &str, key: &str) -> String {
    if table.is_empty() {
        key.to_string()
    } else {
        format!("{table}.{key}")
    }
}

/// The first `name` in backquotes in a serde message (`missing field `eye``).
fn backquoted(message: &str) -> Option<&str> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(&message[start..start + len])
}

/// The table in effect at byte `offset`: the last `[name]` or `[[name]]` header before it, with the
/// element index for arrays of tables (`lights[2]`, counting from 0). Empty at the top level.
fn table_at(text: &str, offset: usize) -> String {
    let mut current = String::new();
    let mut counts: Vec<(String, usize)> = Vec::new();
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        if start > offset {
            break;
        }
        let trimmed = line.trim();
        if let Some(rest) = trimmed.strip_prefix("[[") {
            if let Some(end) = rest.find("]]") {
                let name = rest[..end].trim().to_string();
                let index = match counts.iter_mut().find(|(n, _)| *n == name) {
                    Some((_, c)) => {
                        *c += 1;
                        *c - 1
                    }
                    None => {
                        counts.push((name.clone(), 1));
                        0
                    }
                };
                current = format!("{name}[{index}]");
            }
        } else if let Some(rest) = trimmed.strip_prefix('[') {
            if let Some(end) = rest.find(']') {
                current = rest[..end].trim().to_string();
            }
        }
        start += line.len();
    }
    current
}

/// The key whose `key = value` line holds byte `offset`, or the nearest such line above it (a value may
/// span lines). None on a header line or before any key.
fn key_at(text: &str, offset: usize) -> Option<String> {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    for line in text[..line_end].lines().rev() {
        let trimmed = line.trim_start();
        if trimmed.starts_with('[') {
            return None;
        }
        if let Some(eq) = trimmed.find('=') {
            let key = trimmed[..eq].trim();
            if !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || "_-.\"' ".contains(c)) {
                return Some(key.trim_matches(['"', '\'']).to_string());
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_lines_and_characters_from_one() {
        let text = "a = 1\nbé = 2\n";
        assert_eq!(Position::of_offset(text, 0), Position { line: 1, column: 1 });
        assert_eq!(Position::of_offset(text, 6), Position { line: 2, column: 1 });
        // 'é' is two bytes: the '=' after "bé " is the 4th character.
        assert_eq!(Position::of_offset(text, 10), Position { line: 2, column: 4 });
        // Inside a multi-byte character and past the end: no panic.
        assert_eq!(Position::of_offset(text, 8), Position { line: 2, column: 2 });
        assert_eq!(Position::of_offset(text, 999), Position { line: 3, column: 1 });
    }

    #[test]
    fn tables_and_keys_are_found_from_an_offset() {
        let text = "format = 1\n[camera]\nnear = 0\n[[lights]]\nkind = 1\n[[lights]]\ndiffuse = [\n 1,\n 2]\n";
        let at = |s: &str| text.find(s).unwrap();
        assert_eq!(table_at(text, at("format")), "");
        assert_eq!(table_at(text, at("near")), "camera");
        assert_eq!(key_at(text, at("0\n")), Some("near".to_string()));
        assert_eq!(table_at(text, at("kind")), "lights[0]");
        assert_eq!(table_at(text, at(" 2]")), "lights[1]");
        assert_eq!(key_at(text, at(" 2]")), Some("diffuse".to_string()));
        assert_eq!(key_at(text, at("[camera]")), None);
    }
}
