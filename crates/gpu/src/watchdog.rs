//! Submitting a frame and waiting for it under a time limit, and what a device is after a draw that
//! did not finish in time.
//!
//! The wait happens on a thread of its own because a backend may block in the submission itself: on
//! the GL backend (llvmpipe), the copy of the image into the readback buffer is a `glReadPixels` inside
//! `queue.submit`, which returns only when the draw has ended, so no poll timeout can fire. The
//! caller waits on a channel instead and gives up at the deadline; the thread keeps the draw's
//! resources and the device's attention until the draw ends (if ever). Meanwhile the device is marked
//! busy, so later draws fail at once instead of queueing behind the runaway one; when it ends the
//! device draws again. Nothing in-process can stop a draw that never ends: only ending the process can.

use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::draw::Resources;
use crate::render::Gpu;
use crate::GpuError;

/// A draw that outlived its time limit and has not ended yet.
#[derive(Clone, Debug)]
pub(crate) struct Runaway {
    /// The shader that drew it.
    pub path: String,
    /// The limit it exceeded, in whole seconds (rounded up).
    pub seconds: u64,
}

/// How long the waiting thread blocks in one poll; it polls again until the draw ends. (wgpu's GL
/// backend waits at most 2.1 s per poll whatever the timeout asked, so one long poll would not do.)
const POLL_SLICE: Duration = Duration::from_secs(1);

/// What the waiting thread tells the caller.
enum Step {
    Submitted,
    Ended(Result<(), String>),
}

/// Whole seconds of `d`, rounded up, for messages.
pub(crate) fn whole_seconds(d: Duration) -> u64 {
    d.as_millis().div_ceil(1000) as u64
}

impl Gpu {
    /// `Err` if a runaway draw still occupies the device.
    pub(crate) fn check_not_busy(&self) -> Result<(), GpuError> {
        match self.runaway.lock().unwrap_or_else(|p| p.into_inner()).clone() {
            Some(Runaway { path, seconds }) => Err(GpuError::Busy { adapter: self.adapter.to_string(), path, seconds }),
            None => Ok(()),
        }
    }

    /// Submits `commands` and waits until the draw has ended or `deadline` passed; `resources` and
    /// `readback` (a clone of the caller's) stay alive until it ends. On time, the readback buffer can
    /// be mapped; at the deadline the device is marked busy and the error is [`GpuError::Timeout`].
    pub(crate) fn submit_and_wait(
        &self,
        commands: wgpu::CommandBuffer,
        resources: Resources,
        readback: wgpu::Buffer,
        path: &str,
        deadline: Instant,
    ) -> Result<(), GpuError> {
        let (sender, receiver) = mpsc::channel();
        let (device, queue) = (self.device.clone(), self.queue.clone());
        let ended = Arc::new(Mutex::new(false));
        let (ended_there, runaway) = (Arc::clone(&ended), Arc::clone(&self.runaway));
        let waiter = std::thread::Builder::new().name("shadecheck-draw".into()).spawn(move || {
            // Dropped here, after the draw: freeing them earlier would wait on the draw (GL) anyway.
            let _kept = (resources, readback);
            queue.submit([commands]);
            let _ = sender.send(Step::Submitted);
            let result = loop {
                match device.poll(wgpu::PollType::Wait { submission_index: None, timeout: Some(POLL_SLICE) }) {
                    Ok(_) => break Ok(()),
                    Err(wgpu::PollError::Timeout) => continue,
                    Err(e) => break Err(e.to_string()),
                }
            };
            // In this order on both threads (`ended`, then `runaway`), so a caller that gives up
            // just as the draw ends either sees it ended or leaves a mark that is cleared here.
            let mut ended = ended_there.lock().unwrap_or_else(|p| p.into_inner());
            *ended = true;
            runaway.lock().unwrap_or_else(|p| p.into_inner()).take();
            drop(ended);
            let _ = sender.send(Step::Ended(result));
        });
        let draw_error =
            |message: String| GpuError::Draw { adapter: self.adapter.to_string(), path: path.to_string(), message };
        if let Err(e) = waiter {
            return Err(draw_error(format!("could not start the thread that waits for the draw: {e}")));
        }
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match receiver.recv_timeout(left) {
                Ok(Step::Submitted) => continue,
                Ok(Step::Ended(Ok(()))) => return Ok(()),
                Ok(Step::Ended(Err(message))) => return Err(draw_error(message)),
                Err(RecvTimeoutError::Disconnected) => return Err(draw_error("the draw's thread ended early".into())),
                Err(RecvTimeoutError::Timeout) => {
                    let ended = ended.lock().unwrap_or_else(|p| p.into_inner());
                    if *ended {
                        continue; // it ended just now: its message is in the channel
                    }
                    let seconds = whole_seconds(self.draw_timeout());
                    *self.runaway.lock().unwrap_or_else(|p| p.into_inner()) =
                        Some(Runaway { path: path.to_string(), seconds });
                    return Err(GpuError::Timeout {
                        adapter: self.adapter.to_string(),
                        path: path.to_string(),
                        seconds,
                    });
                }
            }
        }
    }
}
