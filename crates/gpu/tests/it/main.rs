//! The gpu crate's integration tests, one module per subject
//! (one test binary for the crate: each binary links the whole dependency tree once, so one is
//! built and linked instead of one per file).

mod smoke;
mod validated;

/// Held by a test for as long as it uses the adapters: the process shares one device per adapter, and
/// the tests count the pipelines it creates, which another test's draws would change.
pub static DEVICES: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// [`DEVICES`], whether or not a test that held it failed.
pub fn devices() -> std::sync::MutexGuard<'static, ()> {
    DEVICES.lock().unwrap_or_else(|p| p.into_inner())
}
