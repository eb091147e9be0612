//! Shaders inside an HTML page, as the WebGL Beginner's Guide writes them:
//! `<script id="shader-vs" type="x-shader/x-vertex"> … </script>` and its `x-shader/x-fragment` twin.

use crate::problem::GlslProblem;
use crate::source::{Sources, Stage, StageSource};

/// One `<script>` element: its `type` attribute, its `id`, and its text's byte range in the page.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Script {
    kind: String,
    id: String,
    text: (usize, usize),
}

/// The value of attribute `name` in a start tag's text (`<script id="a" type=b>`), quotes removed.
fn attribute(tag: &str, name: &str) -> Option<String> {
    let lower = tag.to_ascii_lowercase();
    let mut from = 0;
    while let Some(found) = lower[from..].find(name) {
        let at = from + found;
        from = at + name.len();
        let boundary = lower[..at].ends_with(|c: char| c.is_ascii_whitespace());
        let rest = lower[from..].trim_start();
        if !boundary || !rest.starts_with('=') {
            continue;
        }
        let value_start = tag.len() - rest.len() + 1;
        let value = tag[value_start..].trim_start();
        let (quoted, close) = match value.chars().next() {
            Some(q @ ('"' | '\'')) => (&value[1..], q),
            _ => (value, ' '),
        };
        let end = quoted.find(|c: char| c == close || (close == ' ' && (c.is_ascii_whitespace() || c == '>')));
        return Some(quoted[..end.unwrap_or(quoted.len())].to_string());
    }
    None
}

/// The end of the HTML comment whose `<!--` is at `open` in `lower` (the byte after its `-->`), as a
/// browser reads it: `<!-->` and `<!--->` are whole (empty) comments, `--!>` closes one too, and a
/// comment that never closes runs to the end of the page.
fn comment_end(lower: &str, open: usize) -> usize {
    let body = open + "<!--".len();
    for empty in [">", "->"] {
        if lower[body..].starts_with(empty) {
            return body + empty.len();
        }
    }
    // One pass over the comment, whatever it holds (a hostile page may hold thousands of comments).
    let mut at = body;
    while let Some(dashes) = lower[at..].find("--").map(|d| at + d) {
        let after = &lower[dashes + 2..];
        if after.starts_with('>') {
            return dashes + 3;
        }
        if after.starts_with("!>") {
            return dashes + 4;
        }
        at = dashes + 1;
    }
    lower.len()
}

/// Every `<script>` element of `page` (case-insensitive tags; a script without `</script>` runs to
/// the end of the page, as a browser reads it). What lies inside an HTML comment `<!-- … -->` is no
/// element (a commented-out old shader is not read); inside a script's text `<!--` is the script's own
/// (its text runs to `</script`).
fn scripts(page: &str) -> Vec<Script> {
    let lower = page.to_ascii_lowercase();
    let mut found = Vec::new();
    let mut from = 0;
    let mut next = lower.find("<script");
    while let Some(open) = next {
        if open < from {
            next = lower[from..].find("<script").map(|e| from + e);
            continue;
        }
        if let Some(comment) = lower[from..open].find("<!--") {
            from = comment_end(&lower, from + comment);
            continue;
        }
        let Some(tag_end) = lower[open..].find('>').map(|e| open + e) else { break };
        let tag = &page[open..tag_end];
        let text_start = tag_end + 1;
        let text_end = lower[text_start..].find("</script").map_or(page.len(), |e| text_start + e);
        found.push(Script {
            kind: attribute(tag, "type").unwrap_or_default(),
            id: attribute(tag, "id").unwrap_or_default(),
            text: (text_start, text_end),
        });
        from = text_end;
    }
    found
}

/// The stage a script's `type` names: `x-shader/x-vertex`, `x-shader/x-fragment` (the book's), or any
/// type naming `vertex` / `fragment` (`text/x-vertex-shader`).
fn stage_of(kind: &str) -> Option<Stage> {
    let kind = kind.to_ascii_lowercase();
    if kind.contains("vertex") {
        Some(Stage::Vertex)
    } else if kind.contains("fragment") {
        Some(Stage::Fragment)
    } else {
        None
    }
}

/// The vertex and fragment shaders of the HTML page `page` (the file `file`), each with its place in
/// the page.
pub fn extract(file: &str, page: &str) -> Result<Sources, Vec<GlslProblem>> {
    let all = scripts(page);
    let stage_source = |stage: Stage, s: &Script| {
        let (start, end) = s.text;
        let before = &page[..start];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        StageSource::within(
            stage,
            file,
            &page[start..end],
            before.matches('\n').count() as u32,
            page[line_start..start].to_string(),
        )
    };
    let mut problems = Vec::new();
    let mut pick = |stage: Stage| -> Option<StageSource> {
        let of: Vec<&Script> = all.iter().filter(|s| stage_of(&s.kind) == Some(stage)).collect();
        match of[..] {
            [one] => Some(stage_source(stage, one)),
            [] => {
                problems.push(GlslProblem::whole("html-missing", file).arg("stage", stage.name()).arg(
                    "type",
                    match stage {
                        Stage::Vertex => "x-shader/x-vertex",
                        Stage::Fragment => "x-shader/x-fragment",
                    },
                ));
                None
            }
            _ => {
                let ids: Vec<String> =
                    of.iter().map(|s| if s.id.is_empty() { "(no id)".into() } else { format!("#{}", s.id) }).collect();
                let place = stage_source(stage, of[1]).place(0);
                problems.push(
                    GlslProblem::new("html-several", place)
                        .arg("stage", stage.name())
                        .arg("count", of.len().to_string())
                        .arg("ids", ids.join(", ")),
                );
                None
            }
        }
    };
    let (vertex, fragment) = (pick(Stage::Vertex), pick(Stage::Fragment));
    match (vertex, fragment) {
        (Some(vertex), Some(fragment)) => Ok(Sources { vertex, fragment }),
        _ => Err(problems),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAGE: &str = "<html><head>\n<script id=\"shader-vs\" type=\"x-shader/x-vertex\">\nvoid main(void) {\n}\n</script>\n\
                        <SCRIPT type='x-shader/x-fragment' id=fs>void main() {}</SCRIPT>\n<script src=\"app.js\"></script>\n";

    #[test]
    fn the_books_scripts_are_found_with_their_places() {
        let s = extract("page.html", PAGE).unwrap();
        assert_eq!(s.vertex.text, "\nvoid main(void) {\n}\n");
        assert_eq!(s.vertex.place(1).line, 3);
        assert_eq!(s.fragment.text, "void main() {}");
        let p = s.fragment.place(5);
        assert_eq!((p.line, p.column), (6, 41 + 5 + 1));
        assert!(p.source_line.starts_with("<SCRIPT type='x-shader/x-fragment' id=fs>void main"));
    }

    #[test]
    fn a_missing_or_doubled_stage_is_named() {
        let e = extract("p.html", "<script type=\"x-shader/x-vertex\"></script>").unwrap_err();
        assert_eq!(e.len(), 1);
        assert_eq!((e[0].id.as_str(), e[0].get("stage")), ("html-missing", Some("fragment")));
        let doubled = format!("{PAGE}<script id=\"other\" type=\"x-shader/x-vertex\">x</script>");
        let e = extract("p.html", &doubled).unwrap_err();
        assert_eq!(e[0].id, "html-several");
        assert_eq!(e[0].get("ids"), Some("#shader-vs, #other"));
        assert_eq!(e[0].at.as_ref().unwrap().line, 8);
    }

    #[test]
    fn attributes_are_read_in_any_quoting() {
        assert_eq!(attribute("<script  type = \"a/b\" id='x'", "type").as_deref(), Some("a/b"));
        assert_eq!(attribute("<script id=x type=y", "type").as_deref(), Some("y"));
        assert_eq!(attribute("<script data-type=\"no\"", "type"), None);
    }

    #[test]
    fn comments_end_as_a_browser_ends_them() {
        for (page, end) in
            [("<!-- a -- b -->x", 15), ("<!-->x", 5), ("<!--->x", 6), ("<!-- a --!>x", 11), ("<!-- a", 6)]
        {
            assert_eq!(comment_end(page, 0), end, "{page}");
        }
        let kinds = |page: &str| scripts(page).into_iter().map(|s| s.kind).collect::<Vec<_>>();
        assert_eq!(
            kinds("<!-- <script type=a></script> --!><script type=b>x<!-- y</script><script type=c>"),
            ["b", "c"]
        );
    }
}
