//! One page's run: the server and the browser started, the page's target attached and instrumented,
//! the page navigated to, its events recorded until it delivers (or the limit passes, or it crashes),
//! the `after` expressions evaluated, and everything stopped.

use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use serde_json::{json, Value};

use crate::cdp::Cdp;
use crate::launch::{launch, Launched};
use crate::server::{Refusals, Server};
use crate::session::{Failure, Session};
use crate::{events, BrowserError, Ending, PageRequest, PageRun};

/// How much longer than V8's own timeout an `after` expression is waited for: V8 stops a running
/// script itself, but not a promise that never settles, nor a renderer that no longer answers.
const AFTER_GRACE: Duration = Duration::from_millis(500);
/// How long the last round trip to the renderer may take: a page still busy drawing after its delivery
/// answers within a frame or two.
const SETTLE: Duration = Duration::from_millis(250);
/// What Blink logs when V8 reaches its heap limit (the crash event itself does not say why).
const V8_OOM: &str = "V8 javascript OOM";

/// Runs the page `request` describes in `chromium` (see [`crate::find_chromium`]) and returns what it
/// did. `Err` only for failures of the tool: the folder or entry missing, the server, the profile or
/// the browser unable to start, the DevTools pipe failing before the page was loaded.
pub fn run_page(chromium: &Path, request: &PageRequest) -> Result<PageRun, BrowserError> {
    let start = Instant::now();
    let deadline = start + request.limit;
    let folder = request.folder.canonicalize().map_err(|source| BrowserError::Setup {
        what: format!("the page's folder {}", request.folder.display()),
        source,
    })?;
    let entry = folder.join(&request.entry).canonicalize();
    if !entry.is_ok_and(|e| e.starts_with(&folder) && e.is_file()) {
        return Err(BrowserError::Entry { folder, entry: request.entry.clone() });
    }
    let refused = Refusals::default();
    let server = Server::start(folder, Arc::clone(&refused))
        .map_err(|source| BrowserError::Setup { what: "the page's server on 127.0.0.1".into(), source })?;
    let Launched { mut browser, to_browser, from_browser } = launch(chromium, request.window, request.heap_mb)?;
    let cdp = Cdp::new(to_browser, from_browser)
        .map_err(|source| BrowserError::Setup { what: "the DevTools pipe's reader".into(), source })?;
    let mut session = Session::new(cdp, server.origin(), request.binding.clone(), Arc::clone(&refused));

    if let Err(what) = instrument(&mut session, request, deadline) {
        drop(session);
        browser.kill();
        return Err(BrowserError::Protocol { what, log: browser.log() });
    }
    session.pump(deadline);
    let delivered = session.out.delivered.is_some();
    session.out.delivered_at = delivered.then(|| start.elapsed().as_secs_f64());
    if delivered {
        evaluate_after(&mut session, request, deadline);
        // One last round trip to the renderer, so that what it reported just before (an unhandled
        // rejection is reported a task after the delivery that followed it) is recorded too.
        let _ = session.call("Runtime.evaluate", json!({"expression": "0"}), true, Instant::now() + SETTLE);
    }
    // Killed, not closed: `Browser.close` takes 0.2–0.8 s to exit here and saves nothing, since the
    // profile is thrown away.
    browser.kill();
    let mut out = std::mem::take(&mut session.out);
    out.ending = match (delivered, session.ended.take()) {
        (true, _) => Ending::Delivered,
        (false, Some(Ending::Crashed(how))) if browser.log().contains(V8_OOM) => Ending::Crashed(format!(
            "out of memory: the JavaScript heap reached its limit of {} MiB ({how})",
            request.heap_mb
        )),
        (false, Some(ending)) => ending,
        (false, None) => Ending::TimedOut,
    };
    out.browser_log = browser.log();
    drop((session, server, browser));
    out.refused = std::mem::take(&mut *refused.lock().unwrap_or_else(|p| p.into_inner()));
    out.seconds = start.elapsed().as_secs_f64();
    Ok(out)
}

/// Attaches to the page's target, instruments it and navigates it to the entry; what failed, if anything.
fn instrument(session: &mut Session, request: &PageRequest, deadline: Instant) -> Result<(), String> {
    let failed = |what: &str| {
        let what = what.to_string();
        move |failure| match failure {
            Failure::Timeout => format!("{what}: no answer within the run's limit ({:?})", request.limit),
            Failure::Ended => format!("{what}: the browser exited"),
            Failure::Error(message) => format!("{what}: {message}"),
        }
    };
    // The first page target can take a moment to appear after launch.
    let target = loop {
        let targets =
            session.call("Target.getTargets", json!({}), false, deadline).map_err(failed("Target.getTargets"))?;
        let page = targets["targetInfos"].as_array().into_iter().flatten().find(|t| t["type"] == "page");
        if let Some(id) = page.and_then(|t| t["targetId"].as_str()) {
            break id.to_string();
        }
        if Instant::now() > deadline {
            return Err("Target.getTargets: no page target".into());
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let attach = json!({"targetId": target, "flatten": true});
    let attached =
        session.call("Target.attachToTarget", attach, false, deadline).map_err(failed("Target.attachToTarget"))?;
    session.id = attached["sessionId"].as_str().ok_or("Target.attachToTarget: no sessionId")?.to_string();
    let (width, height) = request.window;
    let commands = [
        ("Page.enable", json!({})),
        ("Runtime.enable", json!({})),
        ("Log.enable", json!({})),
        ("Runtime.addBinding", json!({"name": request.binding})),
        ("Page.addScriptToEvaluateOnNewDocument", json!({"source": request.inject})),
        // The new headless mode's window has browser chrome: without this the viewport is shorter than the window.
        (
            "Emulation.setDeviceMetricsOverride",
            json!({"width": width, "height": height, "deviceScaleFactor": 1, "mobile": false}),
        ),
        ("Fetch.enable", json!({"patterns": [{"urlPattern": "*"}]})),
    ];
    // Sent at once, then every answer awaited: the navigation must not start before all are in place
    // (without the wait, a binding was now and then missing from the page).
    let mut sent = Vec::new();
    for (method, params) in commands {
        sent.push((method, session.send(method, params, true).map_err(failed(method))?));
    }
    for (method, id) in sent {
        session.answer(id, deadline).map_err(failed(method))?;
    }
    let url = format!("{}{}", session.origin, encode_path(&request.entry));
    session.navigation =
        Some(session.send("Page.navigate", json!({"url": url}), true).map_err(failed("Page.navigate"))?);
    Ok(())
}

/// Evaluates each `after` expression in turn, each within its own limit and the run's.
fn evaluate_after(session: &mut Session, request: &PageRequest, deadline: Instant) {
    let limit = request.after_limit;
    let mut stuck = None;
    for expression in &request.after {
        if let Some(why) = &stuck {
            session.out.after.push(Err(format!("not evaluated: {why}")));
            continue;
        }
        let params = json!({"expression": expression, "returnByValue": true, "awaitPromise": true, "timeout": limit.as_millis() as u64});
        let (asked, own) = (Instant::now(), Instant::now() + limit + AFTER_GRACE);
        let result = match session.call("Runtime.evaluate", params, true, own.min(deadline)) {
            Ok(answer) => after_value(&answer, &session.origin),
            // V8 stopping a script at the timeout answers a bare "Internal error".
            Err(Failure::Error(message)) if asked.elapsed() >= limit => {
                Err(format!("stopped after {:.1} s: {message}", limit.as_secs_f64()))
            }
            Err(Failure::Error(message)) => Err(message),
            Err(Failure::Timeout) => {
                // The renderer may still be busy with it: the next would wait in vain.
                stuck = Some("an earlier expression never returned".to_string());
                Err(if own <= deadline {
                    format!("no answer within {:.1} s", (limit + AFTER_GRACE).as_secs_f64())
                } else {
                    "the run's limit passed".to_string()
                })
            }
            Err(Failure::Ended) => {
                let why = match &session.ended {
                    Some(Ending::Crashed(how)) => how.clone(),
                    _ => "the page closed".to_string(),
                };
                stuck = Some(why.clone());
                Err(why)
            }
        };
        session.out.after.push(result);
    }
}

/// An `after` expression's answer: a string as is, another value as JSON, or why there is none.
fn after_value(answer: &Value, origin: &str) -> Result<String, String> {
    if let Some(details) = answer.get("exceptionDetails") {
        return Err(events::exception(details, origin).text);
    }
    let result = &answer["result"];
    match result.get("value") {
        Some(value) => Ok(events::value_text(value)),
        None => {
            let what = result["description"].as_str().or_else(|| result["type"].as_str()).unwrap_or("nothing");
            Err(format!("not a string or JSON value: {what}"))
        }
    }
}

/// The entry as a URL path: each byte outside the unreserved set and `/` percent-encoded.
fn encode_path(entry: &str) -> String {
    entry
        .bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => (b as char).to_string(),
            _ => format!("%{b:02X}"),
        })
        .collect()
}
