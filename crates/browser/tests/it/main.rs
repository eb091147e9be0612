//! The browser crate's integration tests, one module per subject, in one test binary: real pages in a
//! real headless Chromium (skipped with a printed line when there is none, unless
//! `SHADECHECK_REQUIRE_BROWSER=1`).

mod common;
mod delivery;
mod failures;
mod limits;
mod page_errors;
mod refusals;
