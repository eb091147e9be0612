//! The text `shadecheck grade` prints on a terminal: problems with their source lines, one line per
//! scene, the verdict and the hint, every word in the report's language.

use outcome::{Graded, Localizer, Message};

/// `text` safe to print on a terminal: every control character but the newline and the tab, and the
/// bidirectional overrides that reorder what a reader sees, written as `\u{…}`. A submission's bytes
/// (a source line under a problem, a file name in a class) then cannot clear the screen, set the
/// window's title or hide code from the reader.
pub fn printable(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        let bidi = matches!(c, '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}');
        if (c.is_control() && c != '\n' && c != '\t') || bidi {
            out.push_str(&format!("\\u{{{:x}}}", c as u32));
        } else {
            out.push(c);
        }
    }
    out
}

/// The terminal text of `g`: problems with their source lines (a caret under the column), one line per
/// scene with its status and message, ill-conditioning notes, skipped scenes, the verdict, the hint and
/// where the images are — every word in `g.lang`, and nothing a terminal would obey ([`printable`]).
pub fn terminal(g: &Graded) -> String {
    let l = Localizer::get(g.lang);
    let mut out = String::new();
    for p in &g.problems {
        out += &format!("{}\n", p.message.text);
        if let Some(at) = &p.location {
            out += &format!("    {}\n    {}^\n", at.source_line, " ".repeat(at.column.saturating_sub(1) as usize));
        }
    }
    if let Some(a) = &g.adapter {
        let model = g.judged_model.as_deref().unwrap_or("?");
        let line =
            Message::new("term-graded-as").arg("file", g.file.as_str()).arg("model", model).arg("adapter", a.as_str());
        out += &format!("{}\n", l.render(&line));
    }
    if let Some(name) = &g.assignment {
        out += &format!("  {}: {}\n", l.render(&Message::new("label-assignment")), printable(name));
    }
    if let Some(language) = &g.language {
        out += &format!("  {}\n", language.text);
    }
    for n in &g.notes {
        out += &format!("{}\n", n.message.text);
    }
    let status = |s: &outcome::SceneResult| l.render(&Message::new("term-scene-status").arg("status", s.status.code()));
    let width = g
        .scenes
        .iter()
        .map(|s| &s.scene)
        .chain(g.skipped.iter().map(|s| &s.scene))
        .map(|s| s.chars().count())
        .max()
        .unwrap_or(0);
    let status_width = g.scenes.iter().map(|s| status(s).chars().count()).max().unwrap_or(0);
    for s in &g.scenes {
        out += &format!("  {:<width$}  {:<status_width$}  {}\n", s.scene, status(s), s.message.text);
        if let Some(ill) = &s.ill_conditioned {
            let indent = " ".repeat(width + status_width + 6);
            out += &format!("{indent}{}\n", ill.note.text);
            for cause in &ill.causes {
                out += &format!("{indent}  - {}\n", cause.text);
            }
        }
        if let Some(note) = &s.hidden_on_canvas {
            out += &format!("{}{}\n", " ".repeat(width + status_width + 6), note.text);
        }
    }
    if let Some(page) = &g.page {
        out += &page_lines(page, l);
    }
    let skipped = l.render(&Message::new("term-skipped"));
    for s in &g.skipped {
        out += &format!("  {:<width$}  {:<status_width$}  {}\n", s.scene, skipped, s.reason.text);
    }
    let verdict = l.render(&Message::new("term-status").arg("status", g.status.code()));
    out += &format!("{verdict}: {}\n", g.summary.text);
    if let Some(h) = &g.hint {
        let word = l.render(&Message::new("term-hint"));
        let indent = " ".repeat(word.chars().count() + 2);
        out += &format!("{word}: {}\n{indent}{}\n", h.name.text, h.advice.text);
    }
    let images: Vec<&std::path::Path> =
        g.scenes.iter().filter_map(|s| s.images.as_ref()).filter_map(|i| i.diff.parent()).collect();
    if let Some(dir) = images.first() {
        out += &format!("{}\n", l.render(&Message::new("term-images").arg("dir", dir.display().to_string())));
    } else if g.scenes.iter().any(|s| !s.status.passed()) {
        out += &format!("{}\n", l.render(&Message::new("term-images-how")));
    }
    out += &format!("({:.2} s)\n", g.seconds);
    printable(&out)
}

/// A page's run: its JavaScript errors at their lines, the requests refused, the dialogs dismissed.
fn page_lines(page: &outcome::PageResult, l: &Localizer) -> String {
    let mut out = String::new();
    if !page.errors.is_empty() {
        out += &format!("{}\n", l.render(&Message::new("term-page-errors").arg("count", page.errors.len())));
        for e in page.errors.iter().take(10) {
            match &e.location {
                Some(at) => {
                    out += &format!("  {}:{}:{}: {}\n", at.file, at.line, at.column, e.text);
                    if !at.source_line.is_empty() {
                        let caret = " ".repeat(at.column.saturating_sub(1) as usize);
                        out += &format!("      {}\n      {caret}^\n", at.source_line);
                    }
                }
                None => out += &format!("  {}\n", e.text),
            }
        }
    }
    if !page.refused.is_empty() {
        out += &format!("{}\n", l.render(&Message::new("term-page-refused").arg("count", page.refused.len())));
        for r in page.refused.iter().take(10) {
            out += &format!("  {r}\n");
        }
    }
    if !page.dialogs.is_empty() {
        out += &format!("{}\n", l.render(&Message::new("term-page-dialogs").arg("count", page.dialogs.len())));
        for d in page.dialogs.iter().take(5) {
            out += &format!("  {d}\n");
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_and_bidi_overrides_are_shown_not_obeyed() {
        let hostile = "let x = 1; \u{1b}]0;owned\u{7}\u{1b}[2J // \u{202e}evil\nnext\tline";
        let shown = printable(hostile);
        assert_eq!(shown, "let x = 1; \\u{1b}]0;owned\\u{7}\\u{1b}[2J // \\u{202e}evil\nnext\tline");
        assert!(!shown.chars().any(|c| c.is_control() && c != '\n' && c != '\t'));
        assert_eq!(printable("Açaí — ok"), "Açaí — ok");
    }
}
