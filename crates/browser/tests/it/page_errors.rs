//! What a page does wrong, recorded at its place: uncaught exceptions, unhandled rejections, console
//! errors, dialogs, pop-ups.

use browser::Ending;

use crate::common::*;

#[test]
fn an_uncaught_exception_is_reported_at_its_file_line_and_column() {
    let Some(chromium) = chromium() else { return };
    let main = "// line 1\n// line 2\n    throw new Error('boom');\n";
    let folder =
        page("exception", &[("index.html", "<!doctype html><script src=\"main.js\"></script>"), ("main.js", main)]);
    let run = run(&chromium, &request(&folder, &deliver_at_load("{}")));
    assert_eq!(run.ending, Ending::Delivered);
    let [e] = run.exceptions.as_slice() else { panic!("{run:#?}") };
    // V8 places an Error where it was made: `new`, after `throw `.
    assert_eq!(
        (e.text.as_str(), e.file.as_deref(), e.line, e.column),
        ("Uncaught Error: boom", Some("main.js"), 3, 11)
    );
}

#[test]
fn an_unhandled_rejection_and_console_errors_are_reported() {
    let Some(chromium) = chromium() else { return };
    let html = "<!doctype html>\n<script>\nPromise.reject(new Error('x'));\nconsole.error('bad normal', 3);\nconsole.warn('careful');\nconsole.log('fine');\n</script>";
    let folder = page("rejection", &[("index.html", html)]);
    let run = run(&chromium, &request(&folder, &deliver_at_load("{}")));
    let [e] = run.exceptions.as_slice() else { panic!("{run:#?}") };
    assert_eq!((e.text.as_str(), e.file.as_deref(), e.line), ("Uncaught (in promise) Error: x", Some("index.html"), 3));
    let console: Vec<_> = run.console.iter().map(|m| (m.level.as_str(), m.text.as_str(), m.line)).collect();
    assert_eq!(console, [("error", "bad normal 3", 4), ("warning", "careful", 5)], "{run:#?}");
}

#[test]
fn dialogs_do_not_block_and_pop_ups_are_refused() {
    let Some(chromium) = chromium() else { return };
    let html = "<!doctype html><script>alert('hi'); const w = window.open('other.html'); window.opened = w === null; confirm('sure?');</script>";
    let folder = page("dialogs", &[("index.html", html), ("other.html", "x")]);
    let run = run(&chromium, &request(&folder, &deliver_at_load("{opened: window.opened}")));
    assert_eq!(run.ending, Ending::Delivered, "{run:#?}");
    assert_eq!(run.dialogs, ["hi", "sure?"]);
    assert_eq!(delivered(&run)["opened"], true, "window.open returned null");
    assert_eq!(run.popups.len(), 1, "{run:#?}");
    assert!(run.popups[0].ends_with("/other.html"), "{:?}", run.popups);
}
