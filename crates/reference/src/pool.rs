//! Thread pools of a requested size, built once and kept for the process (building one spawns its
//! threads, which would otherwise cost more than a small render).

use std::sync::{Arc, Mutex};

use rayon::{ThreadPool, ThreadPoolBuilder};

use crate::RenderError;

static POOLS: Mutex<Vec<(usize, Arc<ThreadPool>)>> = Mutex::new(Vec::new());

/// The shared pool of `threads` threads.
pub(crate) fn pool(threads: usize) -> Result<Arc<ThreadPool>, RenderError> {
    let mut pools = POOLS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, p)) = pools.iter().find(|(n, _)| *n == threads) {
        return Ok(p.clone());
    }
    let p = Arc::new(
        ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("reference-{i}"))
            .build()
            .map_err(|source| RenderError::ThreadPool { threads, source })?,
    );
    pools.push((threads, p.clone()));
    Ok(p)
}
