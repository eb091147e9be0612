//! What the tests share: Chromium or a skip, pages written into scratch folders, the usual request,
//! and runs that can check no browser process outlived them.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::RwLock;
use std::time::Duration;

use browser::{PageRequest, PageRun};

/// Chromium, or `None` after `testkit::present`'s skip line (a failure under SHADECHECK_REQUIRE_BROWSER=1).
pub fn chromium() -> Option<PathBuf> {
    let found = browser::find_chromium().ok();
    let present = testkit::present(testkit::Need::Browser, found.is_some(), "browser::find_chromium found no Chromium");
    found.filter(|_| present)
}

/// The binding every test page delivers through.
pub const BINDING: &str = "__shadecheckDeliver";

/// An injection that takes the binding away from the page and delivers `expression` (JSON-stringified) at load.
pub fn deliver_at_load(expression: &str) -> String {
    format!(
        "const d = window.{BINDING}; delete window.{BINDING}; \
         addEventListener('load', () => d(JSON.stringify({expression})));"
    )
}

/// A scratch folder, removed when the test is done with it.
pub struct Folder(PathBuf);

impl std::ops::Deref for Folder {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A folder `name` holding `files` (path, contents).
pub fn page(name: &str, files: &[(&str, &str)]) -> Folder {
    let folder = testkit::scratch(&format!("browser-{name}"));
    for (path, text) in files {
        let path = folder.join(path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    Folder(folder)
}

/// The request the tests start from: `index.html` in `folder`, a 10 s limit, 2 s per `after` expression.
pub fn request(folder: &Path, inject: &str) -> PageRequest {
    PageRequest {
        folder: folder.to_path_buf(),
        entry: "index.html".into(),
        inject: inject.into(),
        binding: BINDING.into(),
        after: Vec::new(),
        limit: Duration::from_secs(10),
        after_limit: Duration::from_secs(2),
        window: (320, 240),
        heap_mb: 256,
    }
}

/// Held for reading by every run, for writing by the runs that check for leftover processes (and the
/// timing), so that no other test's browser is running then.
static RUNS: RwLock<()> = RwLock::new(());

/// Runs `request` (alongside other tests' runs).
pub fn run(chromium: &Path, request: &PageRequest) -> PageRun {
    let _shared = RUNS.read().unwrap_or_else(|p| p.into_inner());
    browser::run_page(chromium, request).unwrap_or_else(|e| panic!("run_page failed: {e}"))
}

/// Runs `request` with no other test's browser running, and checks that none of its processes and
/// none of its profile outlive it.
pub fn run_alone(chromium: &Path, request: &PageRequest) -> PageRun {
    let _alone = RUNS.write().unwrap_or_else(|p| p.into_inner());
    let run = browser::run_page(chromium, request).unwrap_or_else(|e| panic!("run_page failed: {e}"));
    let ours = format!("shadecheck-chromium-{}-", std::process::id());
    let left = std::process::Command::new("pgrep").args(["-af", &ours]).output().expect("pgrep runs");
    let left = String::from_utf8_lossy(&left.stdout);
    assert!(left.trim().is_empty(), "processes left after the run:\n{left}");
    let profiles: Vec<_> = std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(&ours))
        .collect();
    assert!(profiles.is_empty(), "profiles left after the run: {profiles:?}");
    run
}

/// The delivered payload as JSON.
pub fn delivered(run: &PageRun) -> serde_json::Value {
    let payload = run.delivered.as_deref().unwrap_or_else(|| panic!("nothing delivered: {run:#?}"));
    serde_json::from_str(payload).unwrap_or_else(|e| panic!("{payload}: {e}"))
}
