//! Chromium started for one page: a fresh profile in a temporary folder of its own, the DevTools pipe
//! on fds 3 and 4, its own process group (so the whole tree — zygotes, renderers, the GPU process,
//! crashpad — dies with one signal), and its stderr in a file there, whose end is kept for messages.

use std::io::{self, Read, Seek, SeekFrom};
use std::os::fd::{AsRawFd, OwnedFd};
use std::os::unix::fs::DirBuilderExt;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use crate::{pipe, BrowserError};

/// Chromium's flags, besides the profile, window size and heap (each tried on Chromium 156; Chromium
/// ignores a flag it does not know, so "works" means its effect was seen):
/// - `--headless` is the new headless mode (the old one is no longer in the `chromium` binary);
/// - WebGL on SwiftShader: `--use-angle=swiftshader-webgl`, not `--use-angle=swiftshader`, which
///   gives the same renderer ("ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)…") but makes
///   the first WebGL context take 0.8–1.5 s instead of 10–40 ms. `--enable-unsafe-swiftshader`,
///   `--ignore-gpu-blocklist` and `--enable-webgl` change nothing on a machine without a GPU (WebGL
///   works without each); they are kept for a machine whose GPU is blocklisted, where Chromium 137 on
///   would otherwise refuse the SwiftShader fallback;
/// - `--block-new-web-contents`: `window.open` returns null and no target appears (the attempt is
///   reported as `Page.windowOpen`);
/// - `--host-resolver-rules`: every name, and every IP literal but 127.0.0.1 (seen: 8.8.8.8,
///   127.0.0.2, 0.0.0.0, [::1]), fails to resolve, so nothing leaves the machine even where the
///   DevTools `Fetch` interception does not reach; WebRTC's UDP to an IP literal is not covered
///   (`--force-webrtc-ip-handling-policy` had no effect: it is a policy now, not a switch);
/// - the rest keep Chromium from its own network traffic, first-run work and sound.
const FLAGS: &[&str] = &[
    "--headless",
    "--remote-debugging-pipe",
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader-webgl",
    "--enable-webgl",
    "--ignore-gpu-blocklist",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-extensions",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-default-apps",
    "--mute-audio",
    "--block-new-web-contents",
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
];

/// The end of stderr kept, in bytes.
const LOG_TAIL: usize = 4096;
/// How much of the end of stderr is read to find those lines among the noise.
const LOG_READ: u64 = 64 << 10;
/// How long the processes of the group may take to die once killed.
const REAP_LIMIT: Duration = Duration::from_secs(2);

/// A running Chromium; dropping it kills its process group and removes its folder.
pub(crate) struct Browser {
    child: Child,
    home: PathBuf,
    reaped: bool,
}

/// A started browser and our ends of its DevTools pipe.
pub(crate) struct Launched {
    /// The process.
    pub browser: Browser,
    /// What we write commands to (its fd 3).
    pub to_browser: OwnedFd,
    /// What we read messages from (its fd 4).
    pub from_browser: OwnedFd,
}

/// Starts `chromium` on `about:blank` with a `window` (width, height) and a JavaScript heap of `heap_mb`.
pub(crate) fn launch(chromium: &Path, window: (u32, u32), heap_mb: u32) -> Result<Launched, BrowserError> {
    let setup = |what: &'static str| move |source| BrowserError::Setup { what: what.into(), source };
    let home = temp_home().map_err(setup("a temporary folder for Chromium's profile"))?;
    let pipes = || -> io::Result<_> {
        let (commands_read, to_browser) = pipe::pipe()?;
        let (from_browser, events_write) = pipe::pipe()?;
        let stderr = std::fs::File::create(home.join("stderr.log"))?;
        Ok((
            pipe::renumbered(commands_read, 10)?,
            to_browser,
            from_browser,
            pipe::renumbered(events_write, 10)?,
            stderr,
        ))
    };
    let (commands_read, to_browser, from_browser, events_write, stderr) = match pipes() {
        Ok(pipes) => pipes,
        Err(source) => {
            let _ = std::fs::remove_dir_all(&home);
            return Err(BrowserError::Setup { what: "the DevTools pipe".into(), source });
        }
    };
    let (read_fd, write_fd) = (commands_read.as_raw_fd(), events_write.as_raw_fd());

    let mut command = Command::new(chromium);
    command
        .args(FLAGS)
        .arg(format!("--user-data-dir={}", home.join("profile").display()))
        .arg(format!("--window-size={},{}", window.0, window.1))
        .arg(format!("--js-flags=--max-old-space-size={heap_mb}"))
        // Chromium's sandbox refuses to start as root.
        .args(is_root().then_some("--no-sandbox"))
        .arg("about:blank")
        // NSS's database, the crash reports and caches go to the temporary folder too, not the user's home.
        .env("HOME", &home)
        .env("XDG_CONFIG_HOME", home.join("config"))
        .env("XDG_CACHE_HOME", home.join("cache"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .process_group(0);
    // SAFETY: only dup2, which is async-signal-safe, between fork and exec. Both sources are ≥ 10, so
    // neither is overwritten by the other's move; dup2 leaves the copies without close-on-exec.
    unsafe {
        command.pre_exec(move || {
            if libc::dup2(read_fd, 3) < 0 || libc::dup2(write_fd, 4) < 0 {
                return Err(io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let spawned = command.spawn();
    // Our copies of the child's ends go, so that its exit closes the pipe.
    drop((commands_read, events_write));
    match spawned {
        Ok(child) => Ok(Launched { browser: Browser { child, home, reaped: false }, to_browser, from_browser }),
        Err(source) => {
            let _ = std::fs::remove_dir_all(&home);
            Err(BrowserError::Spawn { path: chromium.to_path_buf(), source })
        }
    }
}

impl Browser {
    /// Kills the process group, reaps the browser, and waits (boundedly) until every other process of
    /// the group has died too. Those become zombies of init, which reaps them in its own time (this
    /// machine's init takes a second or two), so zombies are not waited for.
    pub(crate) fn kill(&mut self) {
        let group = self.child.id() as libc::pid_t;
        let until = Instant::now() + REAP_LIMIT;
        while !self.reaped {
            // SAFETY: a signal to our child's process group. The group keeps its id while any member
            // lives (zombies included), and we stop once none is left, so it names no one else's.
            unsafe { libc::killpg(group, libc::SIGKILL) };
            let _ = self.child.wait();
            self.reaped = !group_alive(group) || Instant::now() > until;
            std::thread::sleep(Duration::from_millis(if self.reaped { 0 } else { 5 }));
        }
    }

    /// The end of Chromium's stderr so far, without the lines of its D-Bus client: on a machine
    /// without a D-Bus (a container, CI) it logs dozens of failed connections per launch.
    pub(crate) fn log(&self) -> String {
        let mut tail = Vec::new();
        if let Ok(mut file) = std::fs::File::open(self.home.join("stderr.log")) {
            let start = file.seek(SeekFrom::End(0)).unwrap_or(0).saturating_sub(LOG_READ);
            let _ = file.seek(SeekFrom::Start(start)).and_then(|_| file.take(LOG_READ).read_to_end(&mut tail));
        }
        let text = String::from_utf8_lossy(&tail);
        let kept: Vec<&str> = text.lines().filter(|line| !line.contains(":dbus/")).collect();
        let mut log = kept.join("\n");
        if log.len() > LOG_TAIL {
            let mut cut = log.len() - LOG_TAIL;
            while !log.is_char_boundary(cut) {
                cut += 1;
            }
            log.drain(..cut);
        }
        log
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        self.kill();
        let _ = std::fs::remove_dir_all(&self.home);
    }
}

/// Whether a process of `group` is still running (not a zombie), from /proc.
fn group_alive(group: libc::pid_t) -> bool {
    let Ok(processes) = std::fs::read_dir("/proc") else { return false };
    processes.filter_map(Result::ok).any(|entry| {
        let stat = std::fs::read_to_string(entry.path().join("stat")).unwrap_or_default();
        // "pid (comm) state ppid pgrp …": comm may hold spaces and parentheses, so count from the last ')'.
        let mut fields = stat.rsplit_once(')').map(|(_, rest)| rest).unwrap_or_default().split_whitespace();
        let state = fields.next().unwrap_or("Z");
        let pgrp = fields.nth(1).and_then(|g| g.parse::<libc::pid_t>().ok());
        pgrp == Some(group) && state != "Z" && state != "X"
    })
}

/// A new folder of ours under the temporary folder (mode 0700: the profile holds the page's storage).
fn temp_home() -> io::Result<PathBuf> {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    loop {
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let home = std::env::temp_dir().join(format!("shadecheck-chromium-{}-{n}", std::process::id()));
        match std::fs::DirBuilder::new().mode(0o700).create(&home) {
            Ok(()) => return Ok(home),
            // Left by an earlier process that had our id: take the next name.
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

fn is_root() -> bool {
    // SAFETY: geteuid has no preconditions.
    unsafe { libc::geteuid() == 0 }
}
