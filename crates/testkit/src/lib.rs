//! What the workspace's tests share, written once:
//! - [`present`]: the rule for a test that needs something the machine may lack (a GPU adapter, a
//!   browser): run when it is there; when it is not, print one line saying what was skipped and why
//!   and pass — unless `SHADECHECK_REQUIRE_GPU=1` / `SHADECHECK_REQUIRE_BROWSER=1` (set in CI) turns
//!   the absence into a failure;
//! - [`scratch`]: a fresh folder of the test's own.
//!
//! No dependency on the crates under test: a test passes in what it found (`gpu::adapters()`, a
//! browser's path), so this crate builds in a second.

use std::path::PathBuf;
use std::sync::Mutex;

/// Something a test needs that a machine may not have.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Need {
    /// A wgpu adapter (Vulkan lavapipe, the GL backend, a real GPU).
    Gpu,
    /// A Chromium to open pages in.
    Browser,
}

impl Need {
    /// The variable that, set to `1`, makes the absence a failure.
    pub fn require_variable(self) -> &'static str {
        match self {
            Need::Gpu => "SHADECHECK_REQUIRE_GPU",
            Need::Browser => "SHADECHECK_REQUIRE_BROWSER",
        }
    }

    /// What to install when it is missing.
    pub fn remedy(self) -> &'static str {
        match self {
            Need::Gpu => "install mesa-vulkan-drivers for Vulkan lavapipe, or the EGL/Mesa packages for the GL backend; check WGPU_BACKEND / WGPU_ADAPTER_NAME",
            Need::Browser => "install chromium (Debian's package)",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Need::Gpu => "GPU",
            Need::Browser => "browser",
        }
    }
}

/// Whether the test may go on: `found` as given; when it is false, panics if the need's
/// [`Need::require_variable`] is `1`, else writes (once per process and need, on stderr past the test
/// harness's capture) that the tests needing it were skipped, with `why` and what to install, and returns false.
pub fn present(need: Need, found: bool, why: &str) -> bool {
    if found {
        return true;
    }
    let variable = need.require_variable();
    if std::env::var(variable).is_ok_and(|v| v == "1") {
        panic!("{variable}=1 but {why} ({})", need.remedy());
    }
    static SAID: Mutex<Vec<Need>> = Mutex::new(Vec::new());
    let mut said = SAID.lock().unwrap_or_else(|p| p.into_inner());
    if !said.contains(&need) {
        said.push(need);
        // Straight to stderr, past the test harness's capture, so the skip shows in every log.
        let _ = std::io::Write::write_all(&mut std::io::stderr(), skip_line(need, why).as_bytes());
    }
    false
}

/// The line a skipped need prints.
fn skip_line(need: Need, why: &str) -> String {
    format!("{} tests skipped: {why} ({})\n", need.name(), need.remedy())
}

/// A fresh, empty folder for one test: `<temp>/shadecheck-<name>-<pid>`, removed first if a
/// previous run left it. `name` must be unique among the tests of a binary, which run in parallel.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("shadecheck-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn present_passes_what_was_found_and_says_what_a_skip_is() {
        assert!(present(Need::Gpu, true, "unused"));
        assert_eq!(
            skip_line(Need::Gpu, "no wgpu adapter found"),
            format!("GPU tests skipped: no wgpu adapter found ({})\n", Need::Gpu.remedy())
        );
        assert_eq!(Need::Browser.require_variable(), "SHADECHECK_REQUIRE_BROWSER");
    }

    #[test]
    fn scratch_is_fresh_and_empty() {
        let dir = scratch("testkit-self");
        std::fs::write(dir.join("left-over"), b"").unwrap();
        let again = scratch("testkit-self");
        assert_eq!(again, dir);
        assert_eq!(std::fs::read_dir(&again).unwrap().count(), 0);
        std::fs::remove_dir_all(&again).unwrap();
    }
}
