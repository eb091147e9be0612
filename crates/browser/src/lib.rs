//! One untrusted web page (a student's HTML + JavaScript + WebGL) run in headless Chromium, and what it
//! did, as plain data: the report its instrumentation delivered, the expressions evaluated after it,
//! its uncaught exceptions and console errors, every request refused, its dialogs and pop-ups, and how
//! the run ended.
//!
//! How (each a file of its own):
//! - [`find_chromium`] (`find.rs`): the executable, from `$SHADECHECK_CHROMIUM` or PATH;
//! - `server.rs`: a static file server on 127.0.0.1 serving the page's folder read-only (GET/HEAD,
//!   nothing outside the folder, no symlink out of it), recording every request it refuses;
//! - `launch.rs` + `pipe.rs`: Chromium in its own process group with a fresh profile, driven over
//!   `--remote-debugging-pipe` (fds 3 and 4) so that no DevTools port exists for the page to reach;
//! - `cdp.rs`: the DevTools protocol client (NUL-terminated JSON, a reader thread, deadlines);
//! - `session.rs`: the conversation with the page's target, every event recorded as it arrives
//!   (`events.rs` turns DevTools events into records);
//! - `run.rs`: [`run_page`], the run itself, from launch to clean-up.
//!
//! Invariants: everything the page does is data in [`PageRun`], never an `Err` or a panic; every
//! blocking wait has a deadline, so a page that never yields costs [`PageRequest::limit`] and no more;
//! when [`run_page`] returns, no process of the browser is left, its profile is removed and the server
//! has stopped.
//!
//! Non-goals: out-of-process iframes and workers are not attached to (their requests still go through
//! the resolver rules and the server); WebSockets to another port of 127.0.0.1 are not intercepted
//! (the DevTools `Fetch` domain does not see them).

#![warn(missing_docs)]

mod cdp;
mod events;
mod find;
mod launch;
mod pipe;
mod run;
mod server;
mod session;

use std::path::PathBuf;
use std::time::Duration;

use serde::{Deserialize, Serialize};

pub use find::find_chromium;

/// The most records of each kind kept (exceptions, console messages, refusals, dialogs, pop-ups): a
/// page logging in a loop must not grow the report without end.
pub(crate) const MAX_RECORDS: usize = 1000;
pub use run::run_page;

/// One page to run: where it is, what to inject, what to ask it afterwards, and its limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PageRequest {
    /// The folder served (read-only) as the page's origin.
    pub folder: PathBuf,
    /// The page's file, relative to `folder` (e.g. `index.html`).
    pub entry: String,
    /// JavaScript evaluated in every frame before the page's own scripts.
    pub inject: String,
    /// The name of the binding (a global function) the injected script calls once with its report.
    pub binding: String,
    /// JavaScript expressions evaluated in the page after the delivery, in order; each must evaluate
    /// (or resolve) to a string or a JSON-serialisable value.
    pub after: Vec<String>,
    /// The whole run, from launch: the delivery and the `after` expressions must all come within it.
    pub limit: Duration,
    /// Each of the `after` expressions (V8 stops a script running longer; a promise that does not
    /// settle is given up on half a second later).
    pub after_limit: Duration,
    /// The viewport in CSS pixels (the window is this size too).
    pub window: (u32, u32),
    /// The JavaScript heap limit in MiB (V8's `--max-old-space-size`).
    pub heap_mb: u32,
}

/// What the page did.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PageRun {
    /// The binding's payload (its first call only).
    pub delivered: Option<String>,
    /// One per `after` expression: its value (a string as is, anything else as JSON), or the
    /// exception or timeout that stopped it.
    pub after: Vec<Result<String, String>>,
    /// Uncaught exceptions and unhandled promise rejections.
    pub exceptions: Vec<JsException>,
    /// `console.error`/`console.warn`/`console.assert` calls and the browser's own errors (a refused
    /// local file, a failed load, a security error).
    pub console: Vec<ConsoleMessage>,
    /// Every request refused, by the server or before it.
    pub refused: Vec<Refused>,
    /// The texts of the dialogs the page opened (each dismissed at once, so the page never blocks).
    pub dialogs: Vec<String>,
    /// The targets of the windows the page tried to open (none is opened).
    pub popups: Vec<String>,
    /// How the run ended.
    pub ending: Ending,
    /// Seconds from launch to the delivery, when there was one.
    pub delivered_at: Option<f64>,
    /// Seconds from launch to the end.
    pub seconds: f64,
    /// The end of Chromium's stderr (about 4 KB), for a tool failure's message.
    pub browser_log: String,
}

/// An uncaught exception or unhandled rejection.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JsException {
    /// What DevTools shows: "Uncaught Error: boom", "Uncaught (in promise) Error: x".
    pub text: String,
    /// The script's path relative to the folder when it is the page's own, else its URL.
    pub file: Option<String>,
    /// 1-based; 0 when unknown.
    pub line: u32,
    /// 1-based; 0 when unknown.
    pub column: u32,
}

/// A console message or a browser log entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConsoleMessage {
    /// `error` or `warning`.
    pub level: String,
    /// The message's text (arguments joined by spaces).
    pub text: String,
    /// Where it came from, as in [`JsException::file`].
    pub file: Option<String>,
    /// 1-based; 0 when unknown.
    pub line: u32,
    /// 1-based; 0 when unknown.
    pub column: u32,
}

/// A request that was not served.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Refused {
    /// The URL asked for.
    pub url: String,
    /// Why, in short English: "another host", "another port" (of 127.0.0.1), "WebSocket to another
    /// server", "file:// read" (refused before the server); "outside the page's folder", "not found",
    /// "not a file", "not GET", "larger than 64 MiB", "not a path", "bad percent-encoding" (by it).
    pub reason: String,
}

/// How a run ended.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub enum Ending {
    /// The binding was called; the `after` expressions were then evaluated.
    Delivered,
    /// The limit passed without a delivery.
    #[default]
    TimedOut,
    /// The page's renderer crashed or the browser exited, before the delivery: what is known
    /// ("out of memory: the JavaScript heap reached its limit of 128 MiB …").
    Crashed(String),
    /// The page's target went away before the delivery (Chromium does not let a page `window.close()`
    /// itself; kept for a target detached by other means).
    Closed,
}

/// A failure of the tool, not of the page.
#[derive(Debug, thiserror::Error)]
pub enum BrowserError {
    /// No Chromium to run.
    #[error("no Chromium found on PATH: install Debian's package `chromium` (apt-get install chromium) or set SHADECHECK_CHROMIUM")]
    NotFound,
    /// `$SHADECHECK_CHROMIUM` names no executable file.
    #[error("SHADECHECK_CHROMIUM={0} is not an executable file: point it at Chromium, or unset it to search PATH")]
    NotExecutable(PathBuf),
    /// The page's entry is not a regular file inside its folder.
    #[error("{entry}: not a file inside {folder}")]
    Entry {
        /// The folder.
        folder: PathBuf,
        /// The entry, as given.
        entry: String,
    },
    /// The folder, the profile, the pipes or the server could not be set up.
    #[error("{what}: {source}")]
    Setup {
        /// What was being set up.
        what: String,
        /// Why it failed.
        source: std::io::Error,
    },
    /// Chromium could not be started.
    #[error("cannot start {path}: {source}")]
    Spawn {
        /// The executable.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The DevTools conversation failed before the page was loaded.
    #[error("Chromium's DevTools pipe failed before the page loaded: {what}\n--- Chromium's log ---\n{log}")]
    Protocol {
        /// What went wrong.
        what: String,
        /// The end of Chromium's stderr.
        log: String,
    },
}
