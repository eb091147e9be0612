//! The frame every HTML page shares: head (UTF-8, language, inline style, a content security policy
//! that lets nothing be fetched), badges, and the footer.

use std::fmt::Write as _;

use outcome::{Lang, SceneStatus, Status};

use crate::escape::escape;
use crate::labels::{labels, scene_status_word, status_word};

/// The policy every page carries: no scripts, no fetches; only the inline style and `data:` images.
pub(crate) const CONTENT_SECURITY_POLICY: &str =
    "default-src 'none'; img-src data:; style-src 'unsafe-inline'; base-uri 'none'; form-action 'none'";

/// Opens a page: doctype, `<html lang>`, head with `title`, and `<body><main>`.
pub(crate) fn open(out: &mut String, lang: Lang, title: &str) {
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"{}\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta http-equiv=\"Content-Security-Policy\" content=\"{CONTENT_SECURITY_POLICY}\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <meta name=\"referrer\" content=\"no-referrer\">\n<meta name=\"color-scheme\" content=\"light\">\n\
         <title>{}</title>\n<style>\n{}</style>\n</head>\n<body>\n<main>\n",
        lang.tag(),
        escape(title),
        include_str!("style.css")
    );
}

/// Closes a page opened by [`open`], with a footer naming the tool.
pub(crate) fn close(out: &mut String, lang: Lang, tool_version: &str) {
    let _ = write!(
        out,
        "<footer>{} shadecheck {}</footer>\n</main>\n</body>\n</html>\n",
        escape(labels(lang).generated_by),
        escape(tool_version)
    );
}

/// The badge class of a scene verdict: `pass`, `fail`, or `other` (not run, tool error).
pub(crate) fn scene_class(status: SceneStatus) -> &'static str {
    match status {
        SceneStatus::Pass => "pass",
        SceneStatus::Fail | SceneStatus::TimedOut => "fail",
        SceneStatus::NotRun | SceneStatus::Error => "other",
    }
}

/// The badge class of a submission's status.
pub(crate) fn status_class(status: Status) -> &'static str {
    match status {
        Status::Passed => "pass",
        Status::Failed | Status::Rejected => "fail",
        Status::ToolError => "other",
    }
}

/// A scene's verdict badge.
pub(crate) fn scene_badge(status: SceneStatus, lang: Lang) -> String {
    format!("<span class=\"badge {}\">{}</span>", scene_class(status), escape(&scene_status_word(status, lang)))
}

/// A submission's status badge; `large` for the page's heading.
pub(crate) fn status_badge(status: Status, lang: Lang, large: bool) -> String {
    format!(
        "<span class=\"badge {}{}\">{}</span>",
        status_class(status),
        if large { " large" } else { "" },
        escape(&status_word(status, lang))
    )
}
