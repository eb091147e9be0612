//! The conversation with the page's target: commands and their answers, and every event recorded the
//! moment it arrives, whatever is being waited for (a paused request or an open dialog must be
//! answered even while an `after` expression runs, or the page would wait for it forever).

use std::collections::HashMap;
use std::time::Instant;

use serde_json::{json, Value};

use crate::cdp::{Cdp, Incoming};
use crate::server::Refusals;
use crate::{events, ConsoleMessage, Ending, PageRun, Refused, MAX_RECORDS};

/// Why a command got no result.
pub(crate) enum Failure {
    /// Its deadline passed.
    Timeout,
    /// The page crashed or closed, or the browser is gone: no answer will come.
    Ended,
    /// The protocol's error message.
    Error(String),
}

/// The browser's connection, the page's session on it, and what the page has done so far.
pub(crate) struct Session {
    pub cdp: Cdp,
    /// The page's server, `http://127.0.0.1:PORT/`.
    pub origin: String,
    /// The delivery binding's name.
    pub binding: String,
    /// The page target's session id (empty until attached).
    pub id: String,
    /// The records so far.
    pub out: PageRun,
    /// Refusals, shared with the server.
    pub refused: Refusals,
    /// Set when the page crashed or closed, or the browser went away.
    pub ended: Option<Ending>,
    /// The `Page.navigate` command, whose failure is the page's (a load error), not ours.
    pub navigation: Option<u64>,
    /// The commands whose answers will be waited for, with the answer once it came: DevTools answers
    /// out of order (Fetch.enable before the Page.enable sent earlier).
    awaited: HashMap<u64, Option<Result<Value, String>>>,
}

impl Session {
    /// A session on `cdp` for a page served at `origin`.
    pub(crate) fn new(cdp: Cdp, origin: String, binding: String, refused: Refusals) -> Session {
        let (id, out, ended, navigation, awaited) = (String::new(), PageRun::default(), None, None, HashMap::new());
        Session { cdp, origin, binding, id, out, refused, ended, navigation, awaited }
    }

    /// Sends a command without waiting (to the page's session, or the browser's); its id for [`Self::answer`].
    pub(crate) fn send(&mut self, method: &str, params: Value, page: bool) -> Result<u64, Failure> {
        let session = page.then(|| self.id.clone());
        let id = self.cdp.send(method, params, session.as_deref()).map_err(|_| Failure::Ended)?;
        self.awaited.insert(id, None);
        Ok(id)
    }

    /// Sends a command and waits for its result.
    pub(crate) fn call(
        &mut self,
        method: &str,
        params: Value,
        page: bool,
        deadline: Instant,
    ) -> Result<Value, Failure> {
        let id = self.send(method, params, page)?;
        self.answer(id, deadline)
    }

    /// Waits for the answer to command `id`, recording whatever else arrives meanwhile.
    pub(crate) fn answer(&mut self, id: u64, deadline: Instant) -> Result<Value, Failure> {
        loop {
            if let Some(Some(result)) = self.awaited.get_mut(&id).map(Option::take) {
                self.awaited.remove(&id);
                return result.map_err(Failure::Error);
            }
            if self.ended.is_some() {
                return Err(Failure::Ended);
            }
            match self.cdp.recv(deadline) {
                None => return Err(Failure::Timeout),
                Some(message) => self.take(message),
            }
        }
    }

    /// Records events until the page delivers or ends, or `deadline` passes.
    pub(crate) fn pump(&mut self, deadline: Instant) {
        while self.out.delivered.is_none() && self.ended.is_none() {
            match self.cdp.recv(deadline) {
                None => return,
                Some(message) => self.take(message),
            }
        }
    }

    /// Records one message that is not the answer being waited for.
    fn take(&mut self, message: Incoming) {
        match message {
            Incoming::Closed => {
                self.ended.get_or_insert(Ending::Crashed("the browser exited".into()));
            }
            Incoming::Reply { id, result } if Some(id) == self.navigation => {
                let failed = match result {
                    Ok(answer) => answer["errorText"].as_str().map(String::from),
                    Err(message) => Some(message),
                };
                if let Some(why) = failed {
                    let text = format!("the page could not be loaded: {why}");
                    keep(
                        &mut self.out.console,
                        ConsoleMessage { level: "error".into(), text, file: None, line: 0, column: 0 },
                    );
                }
            }
            Incoming::Reply { id, result } => {
                if let Some(slot) = self.awaited.get_mut(&id) {
                    *slot = Some(result);
                }
            }
            Incoming::Event { method, params, session } => self.event(&method, &params, session.as_deref()),
        }
    }

    /// Records one event, answering those that wait for an answer (requests, dialogs).
    fn event(&mut self, method: &str, params: &Value, session: Option<&str>) {
        let ours = session == Some(self.id.as_str());
        match method {
            "Fetch.requestPaused" => {
                let (id, url) = (&params["requestId"], params["request"]["url"].as_str().unwrap_or_default());
                if url.starts_with(&self.origin) {
                    let _ = self.cdp.send("Fetch.continueRequest", json!({"requestId": id}), session);
                } else {
                    let failed = json!({"requestId": id, "errorReason": "BlockedByClient"});
                    let _ = self.cdp.send("Fetch.failRequest", failed, session);
                    let host = url.split('/').nth(2).unwrap_or_default();
                    let local = host == "127.0.0.1" || host.starts_with("127.0.0.1:");
                    let reason = if local { "another port" } else { "another host" };
                    self.refuse(Refused { url: url.to_string(), reason: reason.into() });
                }
            }
            "Page.javascriptDialogOpening" => {
                keep(&mut self.out.dialogs, params["message"].as_str().unwrap_or_default().to_string());
                let _ = self.cdp.send("Page.handleJavaScriptDialog", json!({"accept": false}), session);
            }
            "Page.windowOpen" => keep(&mut self.out.popups, params["url"].as_str().unwrap_or_default().to_string()),
            "Runtime.bindingCalled" if params["name"] == self.binding.as_str() && self.out.delivered.is_none() => {
                self.out.delivered = Some(params["payload"].as_str().unwrap_or_default().to_string());
            }
            "Runtime.exceptionThrown" => {
                keep(&mut self.out.exceptions, events::exception(&params["exceptionDetails"], &self.origin));
            }
            "Runtime.consoleAPICalled" => {
                if let Some(message) = events::console_call(params, &self.origin) {
                    keep(&mut self.out.console, message);
                }
            }
            "Log.entryAdded" => {
                if let Some(message) = events::log_entry(params, &self.origin) {
                    if let Some(refusal) = events::refusal(&message) {
                        self.refuse(refusal);
                    }
                    keep(&mut self.out.console, message);
                }
            }
            "Inspector.targetCrashed" if ours => {
                self.ended.get_or_insert(Ending::Crashed("the page's renderer crashed".into()));
            }
            "Target.detachedFromTarget" if params["sessionId"] == self.id.as_str() => {
                self.ended.get_or_insert(Ending::Closed);
            }
            _ => {}
        }
    }

    fn refuse(&mut self, refusal: Refused) {
        let mut refused = self.refused.lock().unwrap_or_else(|p| p.into_inner());
        keep(&mut refused, refusal);
    }
}

/// Adds `item` unless the list is full.
pub(crate) fn keep<T>(list: &mut Vec<T>, item: T) {
    if list.len() < MAX_RECORDS {
        list.push(item);
    }
}
