//! A place in a file a person wrote, as editors and compilers name it — `file:line:column`, 1-based,
//! the column counted in characters — with the text of that line, so a message can show it under
//! itself with a caret. Every diagnostic of the workspace (WGSL validation and lint, the contract's
//! interface, the GLSL front end, the read stage) carries this one type, and the results a report
//! or another process reads serialize it as `{file, line, column, source_line}`.

use serde::{Deserialize, Serialize};

/// A place in a file: 1-based line and column (in characters), and the text of that line.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Location {
    /// The path the source is attributed to (the file the student handed in).
    pub file: String,
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters (a byte-order mark already stripped).
    pub column: u32,
    /// The text of that line, without its line ending.
    pub source_line: String,
}

impl Location {
    /// The location of byte `offset` of `source` (clamped to its length and down to a character
    /// boundary).
    pub fn at(file: &str, source: &str, offset: usize) -> Location {
        let mut offset = offset.min(source.len());
        while !source.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &source[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line = saturate(before.matches('\n').count() + 1);
        let column = saturate(before[line_start..].chars().count() + 1);
        Location { file: file.to_string(), line, column, source_line: line_text(&source[line_start..]) }
    }

    /// Line `line`, column `column` of `source` (both 1-based, as given: a line past the end has no
    /// text).
    pub fn at_line(file: &str, source: &str, line: u32, column: u32) -> Location {
        let text = source.lines().nth(line.saturating_sub(1) as usize).unwrap_or_default();
        Location { file: file.to_string(), line, column, source_line: line_text(text) }
    }

    /// The line with a caret under the column, in the shape of naga's and rustc's diagnostics:
    ///
    /// ```text
    ///   ┌─ student.wgsl:3:5
    ///   │
    /// 3 │     loop {
    ///   │     ^ this loop never ends
    /// ```
    ///
    /// A line longer than a terminal is cut around the column (marked `…`).
    pub fn snippet(&self, label: &str) -> String {
        let chars: Vec<char> = self.source_line.chars().collect();
        let column = (self.column.saturating_sub(1) as usize).min(chars.len());
        let start = column.saturating_sub(SNIPPET_HALF_WIDTH);
        let end = (column + SNIPPET_HALF_WIDTH).min(chars.len());
        let (lead, tail) = (if start > 0 { "…" } else { "" }, if end < chars.len() { "…" } else { "" });
        let shown: String = chars[start..end].iter().collect();
        let caret_at = lead.chars().count() + column - start;
        let number = self.line.to_string();
        let gutter = " ".repeat(number.len());
        format!(
            "{gutter} ┌─ {self}\n{gutter} │\n{number} │ {lead}{shown}{tail}\n{gutter} │ {}^ {label}\n",
            " ".repeat(caret_at)
        )
    }
}

/// How many characters of a long source line a snippet shows on each side of the column.
const SNIPPET_HALF_WIDTH: usize = 40;

/// The first line of `text`, without `\r\n` or `\n`.
fn line_text(text: &str) -> String {
    text.lines().next().unwrap_or_default().to_string()
}

fn saturate(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

impl std::fmt::Display for Location {
    /// `file:line:column`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.column)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_count_lines_and_characters_from_one() {
        let source = "ab\ncdé\r\nf";
        let at = |offset| {
            let l = Location::at("x.wgsl", source, offset);
            (l.line, l.column, l.source_line)
        };
        assert_eq!(at(0), (1, 1, "ab".into()));
        assert_eq!(at(3), (2, 1, "cdé".into()));
        // 'é' is two bytes: an offset inside it rounds down; the 'f' on line 3 is at byte 9.
        assert_eq!(at(5), (2, 3, "cdé".into()));
        assert_eq!(at(6), (2, 3, "cdé".into()));
        assert_eq!(at(9), (3, 1, "f".into()));
        assert_eq!(at(1000), (3, 2, "f".into()));
        assert_eq!(Location::at("x.wgsl", source, 4).to_string(), "x.wgsl:2:2");
        assert_eq!(Location::at_line("x.wgsl", source, 2, 3), Location::at("x.wgsl", source, 5));
        assert_eq!(Location::at_line("x.wgsl", source, 9, 1).source_line, "");
    }

    #[test]
    fn a_snippet_shows_the_line_and_a_caret_under_the_column() {
        let location = Location::at_line("s.wgsl", "fn f() {\n    loop {\n    }\n}\n", 2, 5);
        let text = location.snippet("here");
        println!("{text}");
        assert_eq!(text, "  ┌─ s.wgsl:2:5\n  │\n2 │     loop {\n  │     ^ here\n");
    }

    #[test]
    fn a_long_line_is_cut_around_the_column() {
        let line = format!("let x = {}1.0{};", "(".repeat(500), ")".repeat(500));
        let text = Location::at_line("s.wgsl", &line, 1, 300).snippet("here");
        println!("{text}");
        let shown = text.lines().nth(2).unwrap();
        assert!(shown.starts_with("1 │ …") && shown.ends_with('…'), "{shown}");
        assert_eq!(shown.chars().count(), "1 │ …".chars().count() + 2 * SNIPPET_HALF_WIDTH + 1);
        // The caret sits under the character at the column.
        let caret = text.lines().nth(3).unwrap().chars().position(|c| c == '^').unwrap();
        assert_eq!(shown.chars().nth(caret), line.chars().nth(299));
    }
}
