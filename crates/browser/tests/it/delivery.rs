//! A page's report delivered through the binding, the injection's order, the viewport, the `after`
//! expressions, and the time a trivial page takes.

use std::time::Duration;

use browser::Ending;

use crate::common::*;

#[test]
fn a_page_delivers_its_title_and_has_webgl() {
    let Some(chromium) = chromium() else { return };
    let folder = page("deliver", &[("index.html", "<!doctype html><title>Lit cube</title><p>hi")]);
    let inject = deliver_at_load(
        "{title: document.title, gl: !!document.createElement('canvas').getContext('webgl'), \
          renderer: (g => g.getParameter(g.getExtension('WEBGL_debug_renderer_info').UNMASKED_RENDERER_WEBGL))\
            (document.createElement('canvas').getContext('webgl')), \
          width: innerWidth, height: innerHeight}",
    );
    let run = run(&chromium, &request(&folder, &inject));
    assert_eq!(run.ending, Ending::Delivered, "{run:#?}");
    let report = delivered(&run);
    assert_eq!(report["title"], "Lit cube");
    assert_eq!(report["gl"], true, "SwiftShader WebGL: {run:#?}");
    assert!(report["renderer"].as_str().unwrap().contains("SwiftShader"), "{}", report["renderer"]);
    assert_eq!(
        (report["width"].as_u64(), report["height"].as_u64()),
        (Some(320), Some(240)),
        "the viewport is the window"
    );
    assert!(run.exceptions.is_empty() && run.refused.is_empty(), "{run:#?}");
}

#[test]
fn the_injection_runs_before_the_pages_first_script() {
    let Some(chromium) = chromium() else { return };
    let html =
        "<!doctype html><script>window.seen = typeof window.early === 'number' ? window.early : 'missing';</script>";
    let folder = page("inject-first", &[("index.html", html)]);
    let inject = format!("window.early = 42; {}", deliver_at_load("{seen: window.seen}"));
    let run = run(&chromium, &request(&folder, &inject));
    assert_eq!(delivered(&run)["seen"], 42, "{run:#?}");
}

#[test]
fn only_the_first_delivery_counts() {
    let Some(chromium) = chromium() else { return };
    let folder = page("deliver-twice", &[("index.html", "<!doctype html><title>t</title>")]);
    let inject = format!("const d = window.{BINDING}; d('first'); d('second');");
    let run = run(&chromium, &request(&folder, &inject));
    assert_eq!(run.delivered.as_deref(), Some("first"));
}

#[test]
fn after_expressions_answer_each_within_its_limit() {
    let Some(chromium) = chromium() else { return };
    let folder = page("after", &[("index.html", "<!doctype html><title>After</title>")]);
    let mut request = request(&folder, &deliver_at_load("{}"));
    request.after_limit = Duration::from_millis(500);
    request.after = [
        "document.title",
        "({n: 1, list: [1, 2]})",
        "new Promise(resolve => setTimeout(() => resolve('later'), 50))",
        "undefinedName.x",
        "for (;;) {}",
        "'still answering'",
        "new Promise(() => {})",
        "'not asked'",
    ]
    .map(String::from)
    .to_vec();
    let run = run(&chromium, &request);
    assert_eq!(run.ending, Ending::Delivered);
    assert_eq!(run.after[0], Ok("After".into()));
    assert_eq!(run.after[1], Ok(r#"{"list":[1,2],"n":1}"#.into()));
    assert_eq!(run.after[2], Ok("later".into()));
    assert!(matches!(&run.after[3], Err(e) if e.contains("ReferenceError")), "{:?}", run.after[3]);
    assert!(run.after[4].is_err(), "an endless loop is stopped: {:?}", run.after[4]);
    println!("an endless `after` loop: {:?}; then {:?}", run.after[4], run.after[5]);
    assert!(matches!(&run.after[6], Err(e) if e.contains("no answer")), "{:?}", run.after[6]);
    assert!(matches!(&run.after[7], Err(e) if e.contains("not evaluated")), "{:?}", run.after[7]);
    assert!(run.seconds < 8.0, "the run ends promptly: {run:#?}");
}

#[test]
fn a_trivial_page_is_delivered_quickly() {
    let Some(chromium) = chromium() else { return };
    let folder = page("timing", &[("index.html", "<!doctype html><title>t</title>")]);
    let plain = request(&folder, &deliver_at_load("{}"));
    let webgl = request(&folder, &deliver_at_load("{gl: !!document.createElement('canvas').getContext('webgl')}"));
    for (what, request) in [("a trivial page", &plain), ("a page creating a WebGL context", &webgl)] {
        let mut times: Vec<(f64, f64)> = (0..3)
            .map(|_| {
                let run = run_alone(&chromium, request);
                (run.delivered_at.unwrap_or_else(|| panic!("not delivered: {run:#?}")), run.seconds)
            })
            .collect();
        times.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (delivery, whole) = times[1];
        println!("{what}: launch to delivery {delivery:.3} s (median of 3; whole run {whole:.3} s); all: {times:?}");
        assert!(delivery < 5.0, "{what} took {delivery} s");
    }
}
