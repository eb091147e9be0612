//! Where a stage's source came from: a `.vert`/`.frag` file, or a `<script>` element of an HTML page.
//! A stage keeps its place in the file, so every diagnostic points at the file the student handed in.

use serde::{Deserialize, Serialize};

use crate::problem::Place;
use crate::tokens::{tokenize, Kind};

/// A shader stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Stage {
    Vertex,
    Fragment,
}

impl Stage {
    /// `vertex` or `fragment`.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Vertex => "vertex",
            Stage::Fragment => "fragment",
        }
    }
}

/// One stage's GLSL ES source and its place in the file it came from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StageSource {
    pub stage: Stage,
    /// The file as given (diagnostics name it): the `.vert` file, or the HTML page.
    pub file: String,
    /// The stage's text as every compiler reads it: the file's text with each `#line` directive
    /// blanked (see [`blank_line_directives`]), so a location is always the student's physical line.
    pub text: String,
    /// 0-based line of the file where `text` begins.
    pub line: u32,
    /// What precedes `text` on that line in the file (`<script type="x-shader/x-vertex">`), so a
    /// column on the first line counts from the file's line start.
    pub prefix: String,
    /// The `#line` directives blanked out of `text`, as the student wrote them (a place on their line
    /// shows them; validation still judges them).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub line_directives: Vec<LineDirective>,
}

/// A `#line` directive taken out of a stage's text.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LineDirective {
    /// Byte offset of its `#` in the stage's text.
    pub at: usize,
    /// Its text as written, from `#` to the end of its line (continuation lines included).
    pub text: String,
}

impl LineDirective {
    /// What follows `line` in the directive: its line number and source string number, if any.
    pub fn arguments(&self) -> &str {
        let after_hash = self.text.strip_prefix('#').unwrap_or(&self.text).trim_start_matches([' ', '\t']);
        after_hash.strip_prefix("line").unwrap_or(after_hash)
    }
}

/// `text` with every `#line` directive blanked, and those directives. `#line N` renumbers the lines
/// after it for the compiler, so glslang would report a line that is not the student's (or one past
/// the end of the file), and naga's front end refuses some numbers glslang takes (`#line -3`). A
/// directive only renumbers diagnostics, and the grader's diagnostics are always the file's own
/// lines: each byte of the directive but its line breaks becomes a space, so every other byte keeps
/// its offset and every line its number. (Whether a browser would accept the directive is still
/// judged, by [`crate::es::validate`].)
pub fn blank_line_directives(text: &str) -> (String, Vec<LineDirective>) {
    let directives: Vec<LineDirective> = tokenize(text)
        .into_iter()
        .filter(|t| t.kind == Kind::Directive && is_line_directive(t.text(text)))
        .map(|t| LineDirective { at: t.start, text: t.text(text).to_string() })
        .collect();
    if directives.is_empty() {
        return (text.to_string(), directives);
    }
    let mut bytes = text.as_bytes().to_vec();
    for d in &directives {
        for b in &mut bytes[d.at..d.at + d.text.len()] {
            if !matches!(*b, b'\n' | b'\r') {
                *b = b' ';
            }
        }
    }
    // Whole characters (every byte of each) became ASCII spaces: still UTF-8.
    (String::from_utf8(bytes).expect("blanking keeps UTF-8"), directives)
}

/// Whether a directive's text (`#  line 12 3`) is a `#line` directive.
fn is_line_directive(directive: &str) -> bool {
    let name = directive.strip_prefix('#').unwrap_or(directive).trim_start_matches([' ', '\t']);
    name.strip_prefix("line").is_some_and(|rest| !rest.starts_with(|c: char| c == '_' || c.is_ascii_alphanumeric()))
}

impl StageSource {
    /// A whole file's text.
    pub fn file(stage: Stage, file: &str, text: String) -> Self {
        StageSource::within(stage, file, &text, 0, String::new())
    }

    /// Text that begins on the 0-based `line` of `file`, after `prefix` on that line (a script of a page).
    pub fn within(stage: Stage, file: &str, text: &str, line: u32, prefix: String) -> Self {
        let (text, line_directives) = blank_line_directives(text);
        StageSource { stage, file: file.to_string(), text, line, prefix, line_directives }
    }

    /// The `#line` directives blanked out of `text` that are still blank there (text edited after it was
    /// read, as the known mistakes do, keeps only the directives it did not move).
    pub fn blanked_line_directives(&self) -> impl Iterator<Item = &LineDirective> {
        self.line_directives.iter().filter(|d| {
            self.text.as_bytes().get(d.at..d.at + d.text.len()).is_some_and(|b| {
                b.iter().zip(d.text.bytes()).all(|(b, w)| *b == b' ' || (*b == w && matches!(w, b'\n' | b'\r')))
            })
        })
    }

    /// The bytes `range` of `text` as the student wrote them (with their `#line` directives).
    fn as_written(&self, range: std::ops::Range<usize>) -> String {
        let mut bytes = self.text.as_bytes()[range.clone()].to_vec();
        for d in self.blanked_line_directives() {
            let (start, end) = (d.at.max(range.start), (d.at + d.text.len()).min(range.end));
            if start < end {
                bytes[start - range.start..end - range.start]
                    .copy_from_slice(&d.text.as_bytes()[start - d.at..end - d.at]);
            }
        }
        String::from_utf8_lossy(&bytes).into_owned()
    }

    /// The place of byte `offset` of `text` in the file.
    pub fn place(&self, offset: usize) -> Place {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &self.text[..offset];
        let line_index = before.matches('\n').count() as u32;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line_end = self.text[line_start..].find('\n').map_or(self.text.len(), |e| line_start + e);
        let mut source_line = self.as_written(line_start..line_end);
        let mut at = offset - line_start;
        while !source_line.is_char_boundary(at) {
            at -= 1;
        }
        let mut column = source_line[..at].chars().count() as u32 + 1;
        if line_end < self.text.len() && source_line.ends_with('\r') {
            source_line.pop();
        }
        if line_index == 0 {
            column += self.prefix.chars().count() as u32;
            source_line = format!("{}{source_line}", self.prefix);
        }
        Place { file: self.file.clone(), line: self.line + line_index + 1, column, source_line }
    }

    /// The place of the 1-based `line` of `text` (its first column).
    pub fn place_of_line(&self, line: u32) -> Place {
        self.place(self.offset_of_line(line))
    }

    /// The byte offset in `text` where its 1-based `line` starts (the end of `text` past its last line).
    pub fn offset_of_line(&self, line: u32) -> usize {
        self.text.split_inclusive('\n').take(line.saturating_sub(1) as usize).map(str::len).sum()
    }
}

/// The two stages of a GLSL ES submission.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Sources {
    pub vertex: StageSource,
    pub fragment: StageSource,
}

impl Sources {
    pub fn stage(&self, stage: Stage) -> &StageSource {
        match stage {
            Stage::Vertex => &self.vertex,
            Stage::Fragment => &self.fragment,
        }
    }

    /// The file diagnostics of the whole submission name: the HTML page, or the vertex file.
    pub fn file(&self) -> &str {
        &self.vertex.file
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn places_count_from_the_files_line_start() {
        let s = StageSource {
            stage: Stage::Vertex,
            file: "page.html".into(),
            text: "void main() {\n  gl_Position = x;\n}".into(),
            line: 9,
            prefix: "<script type=\"x-shader/x-vertex\">".into(),
            line_directives: Vec::new(),
        };
        let p = s.place(5);
        assert_eq!((p.line, p.column), (10, 34 + 5));
        assert!(p.source_line.starts_with("<script"));
        let p = s.place(s.text.find("gl_Position").unwrap());
        assert_eq!((p.line, p.column, p.source_line.as_str()), (11, 3, "  gl_Position = x;"));
        assert_eq!(s.place_of_line(2).line, 11);
    }

    #[test]
    fn line_directives_are_blanked_in_place_and_shown_as_written() {
        let written = "precision highp float;\n  #  line 100 7 // é\n#linear\nvoid main() {}\n#line 3 \\\n 4\nx";
        let s = StageSource::file(Stage::Fragment, "s.frag", written.to_string());
        assert_eq!(s.text.len(), written.len());
        assert_eq!(s.text.lines().count(), written.lines().count());
        assert!(!s.text.contains("line 100") && s.text.contains("#linear") && !s.text.contains("#line 3"));
        let at: Vec<usize> = s.line_directives.iter().map(|d| d.at).collect();
        assert_eq!(at, [written.find('#').unwrap(), written.find("#line 3").unwrap()]);
        assert_eq!(s.line_directives[0].arguments(), " 100 7 // é");
        // A place on a directive's line shows it as written, columns in the student's characters.
        let p = s.place(written.find('#').unwrap());
        assert_eq!((p.line, p.column, p.source_line.as_str()), (2, 3, "  #  line 100 7 // é"));
        assert_eq!(s.place(written.find('x').unwrap()).line, 7);
        // Text edited after it was read keeps only the directives it did not move.
        let mut edited = s.clone();
        edited.text = edited.text.replacen("precision", "", 1);
        assert_eq!(edited.blanked_line_directives().count(), 0);
        assert_eq!(edited.place(0).source_line, " highp float;");
    }
}
