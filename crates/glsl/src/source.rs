//! Where a stage's source came from: a `.vert`/`.frag` file, or a `<script>` element of an HTML page.
//! A stage keeps its place in the file, so every diagnostic points at the file the student handed in.

use serde::{Deserialize, Serialize};

use crate::problem::Place;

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
    /// The stage's text.
    pub text: String,
    /// 0-based line of the file where `text` begins.
    pub line: u32,
    /// What precedes `text` on that line in the file (`<script type="x-shader/x-vertex">`), so a
    /// column on the first line counts from the file's line start.
    pub prefix: String,
}

impl StageSource {
    /// A whole file's text.
    pub fn file(stage: Stage, file: &str, text: String) -> Self {
        StageSource { stage, file: file.to_string(), text, line: 0, prefix: String::new() }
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
        let mut column = before[line_start..].chars().count() as u32 + 1;
        let mut source_line = self.text[line_start..].lines().next().unwrap_or_default().to_string();
        if line_index == 0 {
            column += self.prefix.chars().count() as u32;
            source_line = format!("{}{source_line}", self.prefix);
        }
        Place { file: self.file.clone(), line: self.line + line_index + 1, column, source_line }
    }

    /// The place of the 1-based `line` of `text` (its first column).
    pub fn place_of_line(&self, line: u32) -> Place {
        let offset: usize = self.text.split_inclusive('\n').take(line.saturating_sub(1) as usize).map(str::len).sum();
        self.place(offset)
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
        };
        let p = s.place(5);
        assert_eq!((p.line, p.column), (10, 34 + 5));
        assert!(p.source_line.starts_with("<script"));
        let p = s.place(s.text.find("gl_Position").unwrap());
        assert_eq!((p.line, p.column, p.source_line.as_str()), (11, 3, "  gl_Position = x;"));
        assert_eq!(s.place_of_line(2).line, 11);
    }
}
