//! The tool's own failures are errors, and say what to do.

use std::path::Path;

use browser::{run_page, BrowserError};

use crate::common::*;

#[test]
fn a_missing_entry_or_folder_is_an_error_before_anything_starts() {
    let folder = page("no-entry", &[("other.html", "x")]);
    let missing = run_page(Path::new("/nonexistent/chromium"), &request(&folder, ""));
    assert!(matches!(missing, Err(BrowserError::Entry { .. })), "{missing:?}");
    let mut outside = request(&folder, "");
    outside.entry = "../../etc/hostname".into();
    assert!(matches!(run_page(Path::new("/nonexistent/chromium"), &outside), Err(BrowserError::Entry { .. })));
    let gone = request(&folder.join("gone"), "");
    assert!(matches!(run_page(Path::new("/nonexistent/chromium"), &gone), Err(BrowserError::Setup { .. })));
}

#[test]
fn a_browser_that_cannot_start_or_speak_is_an_error() {
    let folder = page("no-browser", &[("index.html", "x")]);
    let spawn = run_page(Path::new("/nonexistent/chromium"), &request(&folder, ""));
    assert!(matches!(spawn, Err(BrowserError::Spawn { .. })), "{spawn:?}");
    let mute = run_page(Path::new("/bin/true"), &request(&folder, ""));
    assert!(matches!(mute, Err(BrowserError::Protocol { .. })), "{mute:?}");
}

#[test]
fn no_chromium_says_what_to_install() {
    let text = BrowserError::NotFound.to_string();
    assert!(text.contains("apt-get install chromium") && text.contains("SHADECHECK_CHROMIUM"), "{text}");
}
