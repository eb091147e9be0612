//! Pages that never yield or exhaust memory: the run ends at its limit (or at the crash), returns data
//! rather than an error, and leaves no browser process behind.

use std::time::Duration;

use browser::Ending;

use crate::common::*;

#[test]
fn an_endless_loop_at_load_times_out_at_the_limit() {
    let Some(chromium) = chromium() else { return };
    let folder = page("loop", &[("index.html", "<!doctype html><script>while (true) {}</script>")]);
    let mut request = request(&folder, &deliver_at_load("{}"));
    request.limit = Duration::from_secs(3);
    let run = run_alone(&chromium, &request);
    assert_eq!(run.ending, Ending::TimedOut, "{run:#?}");
    println!("timed out {:.2} s after launch (limit 3 s)", run.seconds);
    assert!(run.seconds < 4.0, "ended {:.2} s after launch", run.seconds);
}

#[test]
fn an_endless_animation_frame_times_out() {
    let Some(chromium) = chromium() else { return };
    let html = "<!doctype html><script>requestAnimationFrame(function f() { for (;;) {} });</script>";
    let folder = page("raf-loop", &[("index.html", html)]);
    // Delivered only once the page has drawn a frame, which it never finishes.
    let inject = format!(
        "const d = window.{BINDING}; delete window.{BINDING}; \
         addEventListener('load', () => requestAnimationFrame(() => requestAnimationFrame(() => d('drawn'))));"
    );
    let mut request = request(&folder, &inject);
    request.limit = Duration::from_secs(3);
    let run = run_alone(&chromium, &request);
    assert_eq!(run.ending, Ending::TimedOut, "{run:#?}");
    println!("timed out {:.2} s after launch (limit 3 s)", run.seconds);
    assert!(run.seconds < 4.0, "ended {:.2} s after launch", run.seconds);
}

#[test]
fn exhausting_memory_is_the_pages_exception_or_a_crash_never_a_hang() {
    let Some(chromium) = chromium() else { return };
    let pages = [
        ("buffer", "try { window.big = new ArrayBuffer(2 ** 31); window.made = big.byteLength; } catch (e) { window.made = String(e); }"),
        ("grow", "const list = []; for (;;) list.push(new Array(1 << 16).fill(list.length));"),
    ];
    for (name, script) in pages {
        let folder =
            page(&format!("memory-{name}"), &[("index.html", &format!("<!doctype html><script>{script}</script>"))]);
        let mut request = request(&folder, &deliver_at_load("{made: window.made}"));
        request.limit = Duration::from_secs(15);
        request.heap_mb = 128;
        let run = run_alone(&chromium, &request);
        println!(
            "{name}: {:?} after {:.2} s; delivered {:?}; exceptions {:?}",
            run.ending, run.seconds, run.delivered, run.exceptions
        );
        match &run.ending {
            Ending::Delivered => {}
            Ending::Crashed(how) => assert!(how.starts_with("out of memory"), "{name}: {how}"),
            other => panic!("{name}: {other:?}: {run:#?}"),
        }
    }
}
