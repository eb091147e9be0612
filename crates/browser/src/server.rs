//! The page's origin: a static file server on 127.0.0.1 serving one folder read-only. GET and HEAD
//! only; a path is percent-decoded and must name a regular file inside the folder once symlinks are
//! resolved. Every request it does not serve is recorded, and it stops (all its threads joined) when
//! dropped.

use std::ffi::OsStr;
use std::io::{self, Read, Write};
use std::net::{Ipv4Addr, TcpListener, TcpStream};
use std::os::unix::ffi::OsStrExt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Duration;

use crate::Refused;

/// The requests refused so far, shared by the server and the DevTools side of the run.
pub(crate) type Refusals = Arc<Mutex<Vec<Refused>>>;

/// The largest file served: far above any page's models and textures, low enough that a page cannot
/// make the server hold gigabytes.
const MAX_FILE: u64 = 64 << 20;
/// The largest request head read: a browser's GET is a few hundred bytes.
const MAX_HEAD: usize = 16 << 10;
/// How long a connection may sit idle: Chromium opens sockets speculatively and may never use them.
const IDLE: Duration = Duration::from_secs(5);

/// A running server; dropping it stops it.
pub(crate) struct Server {
    port: u16,
    stop: Arc<AtomicBool>,
    acceptor: Option<JoinHandle<()>>,
}

impl Server {
    /// Serves `folder` (canonical) on a free port of 127.0.0.1, recording refusals into `refused`.
    pub(crate) fn start(folder: PathBuf, refused: Refusals) -> io::Result<Server> {
        let listener = TcpListener::bind((Ipv4Addr::LOCALHOST, 0))?;
        let port = listener.local_addr()?.port();
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        let acceptor = std::thread::Builder::new()
            .name("page-server".into())
            .spawn(move || accept(&listener, &folder, port, &refused, &flag))?;
        Ok(Server { port, stop, acceptor: Some(acceptor) })
    }

    /// The origin with its trailing slash: `http://127.0.0.1:PORT/`.
    pub(crate) fn origin(&self) -> String {
        format!("http://127.0.0.1:{}/", self.port)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        // A connection of our own wakes the blocking accept, which then sees the flag.
        let _ = TcpStream::connect_timeout(&(Ipv4Addr::LOCALHOST, self.port).into(), Duration::from_secs(1));
        if let Some(acceptor) = self.acceptor.take() {
            let _ = acceptor.join();
        }
    }
}

/// The accept loop: a thread per connection (a page opens a handful), all joined before it returns.
fn accept(listener: &TcpListener, folder: &Path, port: u16, refused: &Refusals, stop: &AtomicBool) {
    let mut connections: Vec<JoinHandle<()>> = Vec::new();
    for stream in listener.incoming() {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let Ok(stream) = stream else { continue };
        connections.retain(|c| !c.is_finished());
        let (folder, refused) = (folder.to_path_buf(), Arc::clone(refused));
        let spawned = std::thread::Builder::new().name("page-connection".into()).spawn(move || {
            let _ = serve(stream, &folder, port, &refused);
        });
        connections.extend(spawned.ok());
    }
    for connection in connections {
        let _ = connection.join();
    }
}

/// Answers one request (then closes: `Connection: close` keeps the server this small).
fn serve(mut stream: TcpStream, folder: &Path, port: u16, refused: &Refusals) -> io::Result<()> {
    stream.set_read_timeout(Some(IDLE))?;
    stream.set_write_timeout(Some(IDLE))?;
    let Some(head) = read_head(&mut stream)? else { return Ok(()) };
    let mut words = head.split(' ');
    let (method, target) = (words.next().unwrap_or(""), words.next().unwrap_or(""));
    let url = format!("http://127.0.0.1:{port}{target}");
    let found = if method == "GET" || method == "HEAD" { resolve(folder, target) } else { Err((405, "not GET")) };
    match found {
        Ok((path, len)) => {
            let mut file = std::fs::File::open(&path)?;
            let head = format!(
                "HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {len}\r\n{COMMON}\r\n",
                content_type(&path)
            );
            stream.write_all(head.as_bytes())?;
            if method == "GET" {
                io::copy(&mut (&mut file).take(len), &mut stream)?;
            }
        }
        // Chromium asks for the icon on its own; that is not the page's doing.
        Err((404, _)) if target == "/favicon.ico" => {
            stream.write_all(format!("HTTP/1.1 204 No Content\r\n{COMMON}\r\n").as_bytes())?;
        }
        Err((status, reason)) => {
            crate::session::keep(
                &mut refused.lock().unwrap_or_else(|p| p.into_inner()),
                Refused { url, reason: reason.into() },
            );
            let body = format!("{status} {reason}\n");
            let head = format!(
                "HTTP/1.1 {status} {}\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: {}\r\n{COMMON}\r\n",
                status_text(status),
                body.len()
            );
            stream.write_all(head.as_bytes())?;
            if method != "HEAD" {
                stream.write_all(body.as_bytes())?;
            }
        }
    }
    stream.flush()
}

/// The headers every answer carries: nothing cached between runs, one request per connection, and a
/// Content-Security-Policy that stops WebSockets to anywhere but here (HTTP requests are left to the
/// `Fetch` interception, which lists them; WebSockets it does not see, and 127.0.0.1's other ports
/// resolve). Documents and workers all come from here, and what they make (data:, blob:, about:blank
/// frames and workers) inherits it.
const COMMON: &str = "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\
                      Content-Security-Policy: connect-src 'self' http: https: data: blob:\r\n";

/// The request line of the head, or `None` when the connection closed or idled without one.
fn read_head(stream: &mut TcpStream) -> io::Result<Option<String>> {
    let mut head = Vec::new();
    let mut chunk = [0; 4096];
    while !head.windows(4).any(|w| w == b"\r\n\r\n") {
        let n = match stream.read(&mut chunk) {
            Ok(0) => return Ok(None),
            Ok(n) => n,
            Err(e) if matches!(e.kind(), io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut) => return Ok(None),
            Err(e) => return Err(e),
        };
        head.extend_from_slice(&chunk[..n]);
        if head.len() > MAX_HEAD {
            return Ok(None);
        }
    }
    let line = head.split(|&b| b == b'\r').next().unwrap_or_default();
    Ok(Some(String::from_utf8_lossy(line).into_owned()))
}

/// The file a request target names and its length, or the status and reason it is refused with.
fn resolve(folder: &Path, target: &str) -> Result<(PathBuf, u64), (u16, &'static str)> {
    let path = target.split(['?', '#']).next().unwrap_or_default();
    if !path.starts_with('/') {
        return Err((400, "not a path"));
    }
    let bytes = percent_decode(path).ok_or((400, "bad percent-encoding"))?;
    let mut relative = PathBuf::new();
    for part in bytes.split(|&b| b == b'/') {
        match part {
            b"" | b"." => {}
            // Browsers remove dot segments before sending; one that arrives is an attempt to climb.
            b".." => return Err((403, "outside the page's folder")),
            _ if part.contains(&0) => return Err((400, "not a path")),
            _ => relative.push(OsStr::from_bytes(part)),
        }
    }
    let full = folder.join(relative).canonicalize().map_err(|_| (404, "not found"))?;
    // After canonicalization: a symlink inside the folder that points out of it is refused here.
    if !full.starts_with(folder) {
        return Err((403, "outside the page's folder"));
    }
    let meta = full.metadata().map_err(|_| (404, "not found"))?;
    if !meta.is_file() {
        return Err((404, "not a file"));
    }
    if meta.len() > MAX_FILE {
        return Err((403, "larger than 64 MiB"));
    }
    Ok((full, meta.len()))
}

/// `%XX` decoded; `None` for a `%` not followed by two hex digits.
pub(crate) fn percent_decode(text: &str) -> Option<Vec<u8>> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(out)
}

/// By extension; shader sources and OBJ models are text.
fn content_type(path: &Path) -> &'static str {
    let extension = path.extension().and_then(OsStr::to_str).unwrap_or_default().to_ascii_lowercase();
    match extension.as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "json" => "application/json",
        "css" => "text/css; charset=utf-8",
        "glsl" | "vert" | "frag" | "vs" | "fs" | "txt" | "obj" | "mtl" => "text/plain; charset=utf-8",
        "png" => "image/png",
        "jpg" | "jpeg" => "image/jpeg",
        "gif" => "image/gif",
        "webp" => "image/webp",
        "svg" => "image/svg+xml",
        "wasm" => "application/wasm",
        _ => "application/octet-stream",
    }
}

fn status_text(status: u16) -> &'static str {
    match status {
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        _ => "Method Not Allowed",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_resolve_inside_the_folder_only() {
        let dir = std::env::temp_dir().join(format!("shadecheck-browser-server-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("sub dir")).unwrap();
        std::fs::write(dir.join("sub dir/a.js"), "1").unwrap();
        std::os::unix::fs::symlink("/etc/hostname", dir.join("out")).unwrap();
        let dir = dir.canonicalize().unwrap();
        assert_eq!(resolve(&dir, "/sub%20dir/a.js?x=1").unwrap(), (dir.join("sub dir/a.js"), 1));
        assert_eq!(resolve(&dir, "/sub%20dir/../sub%20dir/a.js"), Err((403, "outside the page's folder")));
        assert_eq!(resolve(&dir, "/out"), Err((403, "outside the page's folder")));
        assert_eq!(resolve(&dir, "/sub%20dir"), Err((404, "not a file")));
        assert_eq!(resolve(&dir, "/missing"), Err((404, "not found")));
        assert_eq!(resolve(&dir, "/a%00"), Err((400, "not a path")));
        assert_eq!(resolve(&dir, "/%zz"), Err((400, "bad percent-encoding")));
        assert_eq!(resolve(&dir, "http://x/"), Err((400, "not a path")));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
