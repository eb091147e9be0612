//! DevTools events turned into the run's records: exceptions, console messages, log entries. Pure
//! functions of the event's JSON, so the shapes Chromium sends are tested without a browser.

use serde_json::Value;

use crate::server::percent_decode;
use crate::{ConsoleMessage, JsException, Refused};

/// The longest text kept of one message: a page may log megabytes in one call.
const MAX_TEXT: usize = 4000;

/// What Chromium logs when a page asks for a `file://` URL (which never reaches the network).
const LOCAL_RESOURCE: &str = "Not allowed to load local resource: ";
/// How Chromium's log entry begins when the server's Content-Security-Policy stops a connection (a
/// WebSocket to another server, a `fetch` of a `file://` URL).
const CSP_CONNECT: &str = "Connecting to '";

/// `Runtime.exceptionThrown`'s `exceptionDetails` (also what `Runtime.evaluate` answers when the
/// expression throws).
pub(crate) fn exception(details: &Value, origin: &str) -> JsException {
    let text = details["text"].as_str().unwrap_or("Uncaught");
    // The exception's own first line ("Error: boom"); DevTools shows it after "Uncaught".
    let description = details["exception"]["description"]
        .as_str()
        .and_then(|d| d.lines().next())
        .map(String::from)
        .or_else(|| details["exception"].get("value").map(value_text));
    let text = match description {
        Some(d) if !text.ends_with(&d) => format!("{text} {d}"),
        _ => text.to_string(),
    };
    let frame = &details["stackTrace"]["callFrames"][0];
    let url = details["url"].as_str().or_else(|| frame["url"].as_str()).unwrap_or_default();
    JsException {
        text: clipped(text),
        file: file_of(url, origin),
        line: one_based(&details["lineNumber"]),
        column: one_based(&details["columnNumber"]),
    }
}

/// `Runtime.consoleAPICalled`: errors, warnings and failed assertions; other levels are not kept.
pub(crate) fn console_call(params: &Value, origin: &str) -> Option<ConsoleMessage> {
    let level = match params["type"].as_str()? {
        "error" | "assert" => "error",
        "warning" => "warning",
        _ => return None,
    };
    let args = params["args"].as_array().map(Vec::as_slice).unwrap_or_default();
    let text = args.iter().map(remote_text).collect::<Vec<_>>().join(" ");
    let frame = &params["stackTrace"]["callFrames"][0];
    Some(ConsoleMessage {
        level: level.into(),
        text: clipped(text),
        file: file_of(frame["url"].as_str().unwrap_or_default(), origin),
        line: one_based(&frame["lineNumber"]),
        column: one_based(&frame["columnNumber"]),
    })
}

/// `Log.entryAdded`: the browser's own errors (a failed load, a refused local file, a security error).
pub(crate) fn log_entry(params: &Value, origin: &str) -> Option<ConsoleMessage> {
    let entry = &params["entry"];
    if entry["level"].as_str()? != "error" {
        return None;
    }
    Some(ConsoleMessage {
        level: "error".into(),
        text: clipped(entry["text"].as_str().unwrap_or_default().to_string()),
        file: file_of(entry["url"].as_str().unwrap_or_default(), origin),
        line: one_based(&entry["lineNumber"]),
        column: 0,
    })
}

/// The refusal a log entry reports, when it is Chromium refusing a `file://` read or the server's
/// Content-Security-Policy stopping a connection.
pub(crate) fn refusal(message: &ConsoleMessage) -> Option<Refused> {
    let url = match message.text.strip_prefix(LOCAL_RESOURCE) {
        Some(url) => url.trim(),
        None => {
            let (url, rest) = message.text.strip_prefix(CSP_CONNECT)?.split_once('\'')?;
            rest.contains("Content Security Policy").then_some(url)?
        }
    };
    let reason = match url.split(':').next() {
        Some("file") => "file:// read",
        Some("ws" | "wss") => "WebSocket to another server",
        _ => "another host",
    };
    Some(Refused { url: url.to_string(), reason: reason.into() })
}

/// A script's place: relative to the folder when it is the page's server (query and fragment
/// dropped, percent-decoded), else the URL itself; `None` when there is none.
pub(crate) fn file_of(url: &str, origin: &str) -> Option<String> {
    if url.is_empty() {
        return None;
    }
    let Some(path) = url.strip_prefix(origin) else { return Some(url.to_string()) };
    let path = path.split(['?', '#']).next().unwrap_or_default();
    let decoded = percent_decode(path).map(|b| String::from_utf8_lossy(&b).into_owned());
    Some(decoded.unwrap_or_else(|| path.to_string()))
}

/// A value's text as `console` prints it: a string as is, anything else as JSON.
pub(crate) fn value_text(value: &Value) -> String {
    match value {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// A console argument (a `RemoteObject`): its value when it has one, else its description, else its type.
fn remote_text(object: &Value) -> String {
    if let Some(value) = object.get("value") {
        return value_text(value);
    }
    let described = object["description"].as_str().or_else(|| object["unserializableValue"].as_str());
    described.or_else(|| object["type"].as_str()).unwrap_or_default().to_string()
}

/// DevTools counts lines and columns from 0; we, like editors, from 1 (0: unknown).
fn one_based(n: &Value) -> u32 {
    n.as_u64().map_or(0, |n| (n as u32).saturating_add(1))
}

fn clipped(mut text: String) -> String {
    if text.len() > MAX_TEXT {
        let mut cut = MAX_TEXT;
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        text.truncate(cut);
        text.push('…');
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    const ORIGIN: &str = "http://127.0.0.1:4000/";

    #[test]
    fn an_exception_reads_as_devtools_shows_it_at_its_place_in_the_folder() {
        let details = json!({
            "text": "Uncaught", "lineNumber": 2, "columnNumber": 8, "url": "http://127.0.0.1:4000/js/my%20main.js?v=2",
            "exception": {"type": "object", "description": "Error: boom\n    at main.js:3:9"}
        });
        let e = exception(&details, ORIGIN);
        assert_eq!(
            e,
            JsException { text: "Uncaught Error: boom".into(), file: Some("js/my main.js".into()), line: 3, column: 9 }
        );
        let thrown_string = json!({"text": "Uncaught", "exception": {"type": "string", "value": "no"}});
        assert_eq!(exception(&thrown_string, ORIGIN).text, "Uncaught no");
        let syntax = json!({"text": "Uncaught SyntaxError: Unexpected token '}'", "url": "https://cdn.example.com/x.js",
            "exception": {"description": "SyntaxError: Unexpected token '}'"}});
        let e = exception(&syntax, ORIGIN);
        assert_eq!(
            (e.text.as_str(), e.file.as_deref()),
            ("Uncaught SyntaxError: Unexpected token '}'", Some("https://cdn.example.com/x.js"))
        );
    }

    #[test]
    fn console_keeps_errors_and_warnings_with_their_arguments() {
        let call = json!({"type": "warning", "args": [{"type": "string", "value": "n ="}, {"type": "number", "value": 3},
            {"type": "object", "description": "Float32Array(3)"}],
            "stackTrace": {"callFrames": [{"url": "http://127.0.0.1:4000/index.html", "lineNumber": 9, "columnNumber": 4}]}});
        let message = console_call(&call, ORIGIN).unwrap();
        assert_eq!(
            message,
            ConsoleMessage {
                level: "warning".into(),
                text: "n = 3 Float32Array(3)".into(),
                file: Some("index.html".into()),
                line: 10,
                column: 5
            }
        );
        assert!(console_call(&json!({"type": "log", "args": []}), ORIGIN).is_none());
    }

    #[test]
    fn a_refused_local_file_or_web_socket_is_a_refusal_too() {
        let entry = json!({"entry": {"source": "javascript", "level": "error",
            "text": "Not allowed to load local resource: file:///etc/passwd", "url": "http://127.0.0.1:4000/index.html", "lineNumber": 6}});
        let message = log_entry(&entry, ORIGIN).unwrap();
        assert_eq!((message.file.as_deref(), message.line), (Some("index.html"), 7));
        assert_eq!(
            refusal(&message),
            Some(Refused { url: "file:///etc/passwd".into(), reason: "file:// read".into() })
        );
        let text = "Connecting to 'ws://127.0.0.1:9000/' violates the following Content Security Policy directive: \
                    \"connect-src 'self'\". The action has been blocked.";
        let csp = ConsoleMessage { text: text.into(), ..message };
        let socket = Refused { url: "ws://127.0.0.1:9000/".into(), reason: "WebSocket to another server".into() };
        assert_eq!(refusal(&csp), Some(socket));
        assert!(log_entry(&json!({"entry": {"level": "warning", "text": "x"}}), ORIGIN).is_none());
    }

    #[test]
    fn long_texts_are_clipped_on_a_character_boundary() {
        let long = "é".repeat(MAX_TEXT);
        let clipped = clipped(long);
        assert!(clipped.len() <= MAX_TEXT + '…'.len_utf8() && clipped.ends_with('…'));
    }
}
