//! Whether a failing scene is ill-conditioned for f32 (`reference::conditioning`), asked once per frame
//! and tolerance per process.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use reference::Conditioning;
use scene::Frame;

/// At most this many estimates are kept: a catalog's scenes on two adapters, many times over.
const KEPT: usize = 512;

/// `reference::conditioning_in(frame, max_abs, reflection)`, computed once per process for each frame
/// (by content hash), tolerance and reflection model: it costs a pass over the frame (tens of
/// milliseconds at 256²), and a batch or a conformance run asks it of the same scenes for every
/// failing submission or mistake.
pub fn conditioning(frame: &Frame, max_abs: f32, reflection: scene::ReflectionModel) -> Conditioning {
    /// (frame content hash, tolerance bits, reflection model).
    type Key = (String, u32, scene::ReflectionModel);
    static KNOWN: OnceLock<Mutex<HashMap<Key, Conditioning>>> = OnceLock::new();
    let known = KNOWN.get_or_init(Mutex::default);
    let key = (frame.content_hash(), max_abs.to_bits(), reflection);
    if let Some(c) = known.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
        return c.clone();
    }
    let c = reference::conditioning_in(frame, max_abs, reflection);
    let mut known = known.lock().unwrap_or_else(|p| p.into_inner());
    if known.len() >= KEPT {
        known.clear();
    }
    known.insert(key, c.clone());
    c
}
