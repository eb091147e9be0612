//! What the GLSL front end reports: an identifier with arguments (the grader renders it in the
//! student's language, `glsl-<id>` in its message catalogs), the place in the file the student
//! handed in, and the compiler's own text where there is one.

use serde::{Deserialize, Serialize};

/// A place in a file the student wrote: the workspace's one source-location type.
pub use location::Location as Place;

/// One problem of a GLSL submission.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GlslProblem {
    /// The message's identifier without the `glsl-` prefix (`unknown-uniform`, `es`, …).
    pub id: String,
    /// The message's arguments, by name (every value as text).
    pub args: Vec<(String, String)>,
    pub at: Option<Place>,
    /// The tool's own diagnostic (glslang's or naga's), where there is one.
    pub detail: Option<String>,
}

impl GlslProblem {
    /// A problem `id` at `at`; `file`, `line` and `column` become arguments too.
    pub fn new(id: &str, at: Place) -> Self {
        let p = GlslProblem { id: id.to_string(), args: Vec::new(), at: None, detail: None };
        p.arg("file", &at.file).arg("line", at.line.to_string()).arg("column", at.column.to_string()).placed(at)
    }

    /// A problem of the whole submission (no line).
    pub fn whole(id: &str, file: &str) -> Self {
        GlslProblem { id: id.to_string(), args: vec![("file".into(), file.into())], at: None, detail: None }
    }

    /// With the argument `name` = `value`.
    pub fn arg(mut self, name: &str, value: impl AsRef<str>) -> Self {
        self.args.push((name.to_string(), value.as_ref().to_string()));
        self
    }

    /// With the tool's own text.
    pub fn detail(mut self, detail: impl Into<String>) -> Self {
        self.detail = Some(detail.into());
        self
    }

    fn placed(mut self, at: Place) -> Self {
        self.at = Some(at);
        self
    }

    /// The argument `name`, if given.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.args.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }
}
