//! The DevTools protocol over Chromium's pipe: JSON messages, each ended by a NUL byte, written to its
//! fd 3 and read from its fd 4. A reader thread turns the bytes into messages on a channel, so every
//! wait here has a deadline (`recv`), and a browser that stops writing cannot hang the caller.

use std::io;
use std::os::fd::OwnedFd;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, SyncSender};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use serde_json::{json, Value};

use crate::pipe;

/// How long one message may take to write: the browser process reads the pipe even while a page's
/// renderer is stuck, so a longer wait means the browser itself is gone or hung.
const WRITE_LIMIT: Duration = Duration::from_secs(2);
/// The largest message accepted; a longer one means the pipe is not carrying DevTools messages.
const MAX_MESSAGE: usize = 64 << 20;
/// Messages buffered before the reader waits for us: a page flooding the console slows itself down
/// instead of growing our memory.
const QUEUE: usize = 4096;
/// How often the reader thread looks whether it should stop.
const POLL: Duration = Duration::from_millis(50);

/// One message from the browser.
#[derive(Debug)]
pub(crate) enum Incoming {
    /// The answer to the command with this id: its result, or the protocol's error message.
    Reply { id: u64, result: Result<Value, String> },
    /// An event, with the session it belongs to (none: the browser's own).
    Event { method: String, params: Value, session: Option<String> },
    /// The pipe closed or broke: the browser is gone.
    Closed,
}

/// A DevTools connection over the pipe.
pub(crate) struct Cdp {
    to_browser: OwnedFd,
    incoming: Option<Receiver<Incoming>>,
    stop: Arc<AtomicBool>,
    reader: Option<JoinHandle<()>>,
    next_id: u64,
    closed: bool,
}

impl Cdp {
    /// Talks over `to_browser` (the write end of Chromium's fd 3) and `from_browser` (the read end of its fd 4).
    pub(crate) fn new(to_browser: OwnedFd, from_browser: OwnedFd) -> io::Result<Cdp> {
        pipe::set_nonblocking(&to_browser)?;
        let (tx, rx) = mpsc::sync_channel(QUEUE);
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        let reader = std::thread::Builder::new()
            .name("cdp-reader".into())
            .spawn(move || read_messages(&from_browser, &tx, &flag))?;
        Ok(Cdp { to_browser, incoming: Some(rx), stop, reader: Some(reader), next_id: 0, closed: false })
    }

    /// Sends a command (to `session`, or to the browser when `None`); its id, to match the reply.
    pub(crate) fn send(&mut self, method: &str, params: Value, session: Option<&str>) -> io::Result<u64> {
        self.next_id += 1;
        let mut message = json!({ "id": self.next_id, "method": method, "params": params });
        if let Some(session) = session {
            message["sessionId"] = session.into();
        }
        let mut bytes = serde_json::to_vec(&message).map_err(io::Error::other)?;
        bytes.push(0);
        pipe::write_all(&self.to_browser, &bytes, Instant::now() + WRITE_LIMIT)?;
        Ok(self.next_id)
    }

    /// The next message, or `None` when `deadline` passes first. After `Closed`, always `Closed`.
    pub(crate) fn recv(&mut self, deadline: Instant) -> Option<Incoming> {
        if self.closed {
            return Some(Incoming::Closed);
        }
        let incoming = self.incoming.as_ref()?;
        let message = match incoming.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
            Ok(message) => message,
            Err(RecvTimeoutError::Timeout) => return None,
            Err(RecvTimeoutError::Disconnected) => Incoming::Closed,
        };
        self.closed = matches!(message, Incoming::Closed);
        Some(message)
    }
}

impl Drop for Cdp {
    fn drop(&mut self) {
        // The receiver first: a reader blocked on a full queue then fails its send and ends.
        self.incoming = None;
        self.stop.store(true, Ordering::Relaxed);
        if let Some(reader) = self.reader.take() {
            let _ = reader.join();
        }
    }
}

/// The reader thread: splits the pipe's bytes at NULs into messages until the end of the pipe, an
/// error, `stop`, or a receiver that is gone.
fn read_messages(from_browser: &OwnedFd, tx: &SyncSender<Incoming>, stop: &AtomicBool) {
    let mut pending = Vec::new();
    let mut chunk = vec![0; 64 << 10];
    while !stop.load(Ordering::Relaxed) {
        let n = match pipe::read_some(from_browser, &mut chunk, POLL) {
            Ok(None) => continue,
            Ok(Some(n)) if n > 0 => n,
            _ => break,
        };
        let start = pending.len();
        pending.extend_from_slice(&chunk[..n]);
        // Only the new bytes can hold a NUL that ends a message.
        let mut from = 0;
        let mut search = start;
        while let Some(at) = pending[search..].iter().position(|&b| b == 0) {
            let end = search + at;
            if let Some(message) = parse(&pending[from..end]) {
                if tx.send(message).is_err() {
                    return;
                }
            }
            from = end + 1;
            search = from;
        }
        pending.drain(..from);
        if pending.len() > MAX_MESSAGE {
            break;
        }
    }
    let _ = tx.send(Incoming::Closed);
}

/// One message's JSON; `None` for what is not a DevTools message (skipped, not fatal).
fn parse(bytes: &[u8]) -> Option<Incoming> {
    let mut value: Value = serde_json::from_slice(bytes).ok()?;
    if let Some(id) = value.get("id").and_then(Value::as_u64) {
        let result = match value.get("error") {
            Some(error) => {
                Err(error.get("message").and_then(Value::as_str).map_or_else(|| error.to_string(), String::from))
            }
            None => Ok(value.get_mut("result").map(Value::take).unwrap_or(Value::Null)),
        };
        return Some(Incoming::Reply { id, result });
    }
    let method = value.get("method")?.as_str()?.to_string();
    let session = value.get("sessionId").and_then(Value::as_str).map(String::from);
    let params = value.get_mut("params").map(Value::take).unwrap_or(Value::Null);
    Some(Incoming::Event { method, params, session })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replies_errors_and_events_are_told_apart() {
        let reply = parse(br#"{"id":3,"result":{"a":1}}"#);
        assert!(matches!(reply, Some(Incoming::Reply { id: 3, result: Ok(v) }) if v["a"] == 1));
        let error = parse(br#"{"id":4,"error":{"code":-32000,"message":"No target"}}"#);
        assert!(matches!(error, Some(Incoming::Reply { id: 4, result: Err(m) }) if m == "No target"));
        let event = parse(br#"{"method":"Page.windowOpen","params":{"url":"x"},"sessionId":"S"}"#);
        assert!(
            matches!(event, Some(Incoming::Event { method, params, session }) if method == "Page.windowOpen" && params["url"] == "x" && session.as_deref() == Some("S"))
        );
        assert!(parse(b"not json").is_none());
    }

    #[test]
    fn messages_split_at_nuls_across_reads_and_the_end_is_closed() {
        let (read, write) = pipe::pipe().unwrap();
        let (tx, rx) = mpsc::sync_channel(16);
        let stop = AtomicBool::new(false);
        let writer = std::thread::spawn(move || {
            let deadline = Instant::now() + Duration::from_secs(5);
            pipe::write_all(&write, b"{\"id\":1,\"result\":{}}\0{\"method\":\"A.b\",", deadline).unwrap();
            std::thread::sleep(Duration::from_millis(20));
            pipe::write_all(&write, b"\"params\":{}}\0", deadline).unwrap();
        });
        read_messages(&read, &tx, &stop);
        writer.join().unwrap();
        let got: Vec<Incoming> = rx.try_iter().collect();
        assert!(matches!(got[0], Incoming::Reply { id: 1, .. }), "{got:?}");
        assert!(matches!(&got[1], Incoming::Event { method, .. } if method == "A.b"), "{got:?}");
        assert!(matches!(got[2], Incoming::Closed), "{got:?}");
    }
}
