//! Nothing outside the page's folder is served, nothing outside its server reached, and each refusal
//! is listed.

use browser::{Ending, Refused};

use crate::common::*;

/// Settles every request and delivers what each got.
const PAGE: &str = r#"<!doctype html>
<script src="https://cdn.example.com/lib.js"></script>
<script>
const tries = ['../../etc/passwd', 'http://example.com/x', 'http://8.8.8.8/x', 'http://127.0.0.1:1/x', 'file:///etc/passwd',
               'escape/secret.txt', 'inside.txt', 'sub/'];
window.results = Promise.all(tries.map(url => fetch(url).then(r => r.text().then(t => r.status + ' ' + t), e => 'failed: ' + e)))
  .then(texts => Object.fromEntries(tries.map((u, i) => [u, texts[i]])));
window.posted = fetch('inside.txt', {method: 'POST', body: 'x'}).then(r => r.status);
const socket = new WebSocket('ws://127.0.0.1:65000/x');
window.socket = new Promise(settle => { socket.onerror = () => settle('error'); socket.onopen = () => settle('open'); });
const worker = new Worker('worker.js');
window.worker = new Promise(settle => worker.onmessage = e => settle(e.data));
</script>"#;

#[test]
fn requests_outside_the_folder_and_the_server_are_refused_and_listed() {
    let Some(chromium) = chromium() else { return };
    let outside = page("refusals-outside", &[("secret.txt", "the secret")]);
    let worker =
        "fetch('http://example.com/from-worker').then(() => postMessage('fetched'), e => postMessage(String(e)));";
    let folder =
        page("refusals", &[("index.html", PAGE), ("inside.txt", "served"), ("sub/x.txt", "x"), ("worker.js", worker)]);
    std::os::unix::fs::symlink(&*outside, folder.join("escape")).unwrap();
    let inject = format!(
        "const d = window.{BINDING}; delete window.{BINDING}; \
         addEventListener('load', async () => d(JSON.stringify({{results: await window.results, posted: await window.posted, \
           socket: await window.socket, worker: await window.worker}})));"
    );
    let run = run(&chromium, &request(&folder, &inject));
    assert_eq!(run.ending, Ending::Delivered, "{run:#?}");
    let report = delivered(&run);
    let results = &report["results"];
    assert_eq!(results["inside.txt"], "200 served");
    for url in ["http://example.com/x", "http://8.8.8.8/x", "http://127.0.0.1:1/x", "file:///etc/passwd"] {
        assert!(results[url].as_str().unwrap().starts_with("failed"), "{url}: {}", results[url]);
    }
    assert!(results["escape/secret.txt"].as_str().unwrap().starts_with("403"), "{results}");
    assert!(results["../../etc/passwd"].as_str().unwrap().starts_with("404"), "{results}");
    assert!(results["sub/"].as_str().unwrap().starts_with("404"), "{results}");
    assert_eq!(report["posted"], 405);
    assert_eq!(
        (report["socket"].as_str(), report["worker"].as_str()),
        (Some("error"), Some("TypeError: Failed to fetch"))
    );

    let not_found = run.refused.iter().find(|r| r.reason == "not found").expect("a refusal of the server");
    let port = not_found.url.strip_prefix("http://127.0.0.1:").unwrap().split('/').next().unwrap().to_string();
    let ours = |path: &str| format!("http://127.0.0.1:{port}/{path}");
    let refused = |url: &str, reason: &str| Refused { url: url.into(), reason: reason.into() };
    let expected = [
        refused("https://cdn.example.com/lib.js", "another host"),
        refused(&ours("etc/passwd"), "not found"),
        refused("http://example.com/x", "another host"),
        refused("http://8.8.8.8/x", "another host"),
        refused("http://127.0.0.1:1/x", "another port"),
        refused("file:///etc/passwd", "file:// read"),
        refused(&ours("escape/secret.txt"), "outside the page's folder"),
        refused(&ours("sub/"), "not a file"),
        refused(&ours("inside.txt"), "not GET"),
        refused("ws://127.0.0.1:65000/x", "WebSocket to another server"),
        refused("http://example.com/from-worker", "another host"),
    ];
    for refusal in &expected {
        assert!(run.refused.contains(refusal), "{refusal:?} missing from {:#?}", run.refused);
    }
    assert_eq!(run.refused.len(), expected.len(), "{:#?}", run.refused);
    println!("console: {:#?}", run.console);
}
