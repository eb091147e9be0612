//! The grader's front stages on arbitrary bytes: read (`from_bytes`) → naga parse and validate →
//! the contract's interface check (`check`). Any panic (ours, or naga's on any thread: libFuzzer's hook
//! aborts on it), a hang (`-timeout`) or an unbounded allocation (`-rss_limit_mb`, `-malloc_limit_mb`)
//! is a finding. Besides, every rejection must be one a student can read: a message with text, and a
//! location, where there is one, that points into the submission.
#![no_main]

use intake::{check, from_bytes};
use libfuzzer_sys::fuzz_target;
use outcome::Lang;

/// The read stage's limit here. The shaders crate has its own, smaller or equal cap
/// (`shaders::MAX_SOURCE_BYTES`); inputs over either are rejected before naga runs.
const MAX_BYTES: u64 = 64 * 1024;
const FILE: &str = "fuzz.wgsl";

fuzz_target!(|data: &[u8]| {
    let submission = match from_bytes(FILE, data.to_vec(), MAX_BYTES, "phong", Lang::En) {
        Ok(submission) => submission,
        Err(problem) => {
            // The read stage's own location is counted in the bytes, not in a decoded source.
            assert_readable(&problem, None);
            return;
        }
    };
    match check(&submission.file, &submission.source, Lang::En) {
        Ok(validated) => {
            assert_eq!(validated.path, FILE);
        }
        Err(problems) => {
            assert!(!problems.is_empty(), "check rejected the source with no problem listed");
            for problem in &problems {
                assert_readable(problem, Some(&submission.source));
            }
        }
    }
});

/// What a student is shown: text, and a 1-based location inside the source.
fn assert_readable(problem: &outcome::Problem, source: Option<&str>) {
    assert!(!problem.message.text.trim().is_empty(), "a problem without text: {problem:?}");
    // Every rejection serializes (the `--json` report and the course platforms' formats carry it).
    serde_json::to_string(problem).expect("a problem serializes to JSON");
    if let Some(at) = &problem.location {
        assert_eq!(at.file, FILE, "{problem:?}");
        assert!(at.line >= 1 && at.column >= 1, "a location is 1-based: {problem:?}");
        if let Some(source) = source {
            // A source ending in a newline has an (empty) line after the last one naga may point at.
            let lines = source.lines().count() as u32 + 1;
            assert!(at.line <= lines, "line {} of a {}-line source: {problem:?}", at.line, lines - 1);
        }
    }
}
