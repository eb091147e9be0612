//! Work that does not depend on the student, kept on disk across runs: the reference render of a scene
//! and its other readings, its conditioning estimate, and the render of each known
//! mistake on it depend only on the tool's build, the adapter, the shader and the scene — never on the
//! submission. So the first run computes each once and every later run, and every worker of a class,
//! reads it back (`SHADECHECK_TRACE=1`, a failing Phong submission's hint over 18 candidates on 3
//! scenes: 0.50 s rendering them, 0.14 s reading them back).
//!
//! Where: `$SHADECHECK_CACHE_DIR`, else `$XDG_CACHE_HOME/shadecheck`, else `~/.cache/shadecheck`
//! ([`default_root`]); entries live in one folder per build of the tool ([`build_dir`]: its version
//! and the executable's size and modification time), so another build never reads them, and a folder
//! no build has used for [`STALE_DAYS`] is removed ([`prune`]). `shadecheck cache clear` removes all.
//!
//! Each entry is one file named by a SHA-256 of everything its content depends on. Format `SCF3`: the
//! magic, the payload's kind (u32 LE), its length (u64 LE) and a checksum of the compressed bytes (u64
//! LE: FNV-1a's step over 8-byte words, the tail zero-padded), then the payload LZ4-compressed (a
//! block). An image payload: width, height, the alternatives' count, whether a mask follows (u32 LE
//! each), then width × height × 4 f32 LE, the mask (one byte per pixel) and the alternatives (20 bytes
//! each: pixel index u32 LE, RGBA f32 LE). A conditioning payload: its TOML. Compressed, a 256² render
//! is ~0.2 MiB instead of 1 MiB (`shadecheck cache info`); deflated (~0.1 MiB) the same hint read its
//! candidates in 0.25 s, not 0.14 s. Written atomically (temp + rename), so
//! concurrent runs see a whole entry or none; an entry that is short, long, of another kind or fails
//! its checksum is computed again and rewritten, never trusted.

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use framebuffer::Image;
use sha2::{Digest, Sha256};

const MAGIC: &[u8; 4] = b"SCF3";
const HEADER: usize = 24;
/// The largest payload inflated: a 4096² render with its mask (far above the catalog's 256²).
const MAX_PAYLOAD: usize = 4096 * 4096 * 17;
/// A build folder untouched this long is removed by [`prune`].
pub const STALE_DAYS: u64 = 30;

/// What an entry holds.
#[derive(Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
enum Kind {
    Image = 1,
    Render = 2,
    Conditioning = 3,
}

/// The cache's root folder: `$SHADECHECK_CACHE_DIR`, else `$XDG_CACHE_HOME/shadecheck`, else
/// `$HOME/.cache/shadecheck`; `None` when none of them is set (then nothing is cached).
pub fn default_root() -> Option<PathBuf> {
    let var = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    var("SHADECHECK_CACHE_DIR")
        .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("shadecheck")))
        .or_else(|| var("HOME").map(|d| d.join(".cache").join("shadecheck")))
}

/// The folder of this build's entries under `root`: named by the tool's version and a hash of the
/// executable's size and modification time, so a rebuilt tool (whose renders may differ) starts afresh.
pub fn build_dir(root: &Path, exe: &Path) -> PathBuf {
    let identity = std::fs::metadata(exe)
        .map(|m| {
            let modified = m.modified().ok().and_then(|t| t.duration_since(SystemTime::UNIX_EPOCH).ok());
            format!("{} {}", m.len(), modified.map_or(0, |d| d.as_nanos()))
        })
        .unwrap_or_default();
    let digest = Sha256::digest(format!("{} {identity}", exe.display()).as_bytes());
    let hex: String = digest[..6].iter().map(|b| format!("{b:02x}")).collect();
    root.join(format!("v{}-{hex}", env!("CARGO_PKG_VERSION")))
}

/// Removes the build folders under `root` other than `keep` that no run has touched for
/// [`STALE_DAYS`] (best effort: another build's running process keeps its folder fresh).
pub fn prune(root: &Path, keep: &Path) {
    let Ok(entries) = std::fs::read_dir(root) else { return };
    let stale = Duration::from_secs(STALE_DAYS * 24 * 3600);
    for e in entries.flatten() {
        let path = e.path();
        let is_build = e.file_name().to_str().is_some_and(|n| n.starts_with('v'));
        let old = e.metadata().ok().and_then(|m| m.modified().ok()).and_then(|t| t.elapsed().ok()) > Some(stale);
        if path != keep && is_build && old && e.file_type().is_ok_and(|t| t.is_dir()) {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
}

/// The number of entries and their bytes under `root`, every build's.
pub fn usage(root: &Path) -> (u64, u64) {
    let mut total = (0, 0);
    let Ok(builds) = std::fs::read_dir(root) else { return total };
    for build in builds.flatten().filter(|e| e.file_type().is_ok_and(|t| t.is_dir())) {
        for e in std::fs::read_dir(build.path()).into_iter().flatten().flatten() {
            if e.path().extension().is_some_and(|x| x == "scf") {
                total.0 += 1;
                total.1 += e.metadata().map_or(0, |m| m.len());
            }
        }
    }
    total
}

/// Removes every build folder under `root` and the entries in them (nothing else: a file the cache
/// did not write is left alone). Returns the number of entries removed.
pub fn clear(root: &Path) -> std::io::Result<u64> {
    let mut removed = 0;
    let builds = match std::fs::read_dir(root) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(0),
        Err(e) => return Err(e),
    };
    for build in builds.flatten() {
        let named = build.file_name().to_str().is_some_and(|n| n.starts_with('v'));
        if !named || !build.file_type().is_ok_and(|t| t.is_dir()) {
            continue;
        }
        for e in std::fs::read_dir(build.path())?.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let ours =
                name.ends_with(".scf") || (name.starts_with('.') && name.contains(".scf.") && name.ends_with(".tmp"));
            if ours && e.file_type().is_ok_and(|t| t.is_file()) {
                std::fs::remove_file(e.path())?;
                removed += 1;
            }
        }
        // Only an emptied folder goes; one holding something else stays.
        let _ = std::fs::remove_dir(build.path());
    }
    Ok(removed)
}

/// The file of one entry in `dir`: `label` (for a reader of the folder) and a hash of everything the
/// content depends on.
pub fn path(dir: &Path, adapter: &str, source: &str, frame_hash: &str, label: &str) -> PathBuf {
    let mut h = Sha256::new();
    for part in [adapter, source, frame_hash, label] {
        h.update((part.len() as u64).to_le_bytes());
        h.update(part.as_bytes());
    }
    let digest: String = h.finalize()[..16].iter().map(|b| format!("{b:02x}")).collect();
    let label: String =
        label.chars().map(|c| if c.is_ascii_alphanumeric() || "-.".contains(c) { c } else { '_' }).take(120).collect();
    dir.join(format!("{label}-{digest}.scf"))
}

/// FNV-1a's step over 8-byte little-endian words (the last zero-padded), the length folded in: a
/// byte-wise FNV costs as much as the decompression here.
fn checksum(bytes: &[u8]) -> u64 {
    let step = |h: u64, w: u64| (h ^ w).wrapping_mul(0x0100_0000_01b3);
    let mut words = bytes.chunks_exact(8);
    let mut h = words
        .by_ref()
        .fold(0xcbf2_9ce4_8422_2325, |h, w| step(h, u64::from_le_bytes(w.try_into().unwrap_or_default())));
    let mut tail = [0u8; 8];
    tail[..words.remainder().len()].copy_from_slice(words.remainder());
    h = step(h, u64::from_le_bytes(tail));
    step(h, bytes.len() as u64)
}

fn word(b: &[u8]) -> u32 {
    u32::from_le_bytes([b[0], b[1], b[2], b[3]])
}

/// An entry of `kind` holding `payload`.
fn seal(kind: Kind, payload: &[u8]) -> Vec<u8> {
    let compressed = lz4_flex::block::compress(payload);
    let mut bytes = Vec::with_capacity(HEADER + compressed.len());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&(kind as u32).to_le_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&checksum(&compressed).to_le_bytes());
    bytes.extend_from_slice(&compressed);
    bytes
}

/// The payload of the entry at `path`, if it is of `kind` and every check passes.
fn open(path: &Path, kind: Kind) -> Option<Vec<u8>> {
    let bytes = std::fs::read(path).ok()?;
    let (head, compressed) = bytes.split_at_checked(HEADER)?;
    if &head[..4] != MAGIC || word(&head[4..]) != kind as u32 {
        return None;
    }
    let length = usize::try_from(u64::from_le_bytes(head[8..16].try_into().ok()?)).ok()?;
    let sum = u64::from_le_bytes(head[16..24].try_into().ok()?);
    if length > MAX_PAYLOAD || checksum(compressed) != sum {
        return None;
    }
    let payload = lz4_flex::block::decompress(compressed, length).ok()?;
    (payload.len() == length).then_some(payload)
}

fn encode(image: &Image, mask: Option<&[u8]>, alternatives: &[(u32, [f32; 4])]) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(16 + image.pixels.len() * 17 + alternatives.len() * 20);
    for n in [image.width, image.height, alternatives.len() as u32, u32::from(mask.is_some())] {
        bytes.extend_from_slice(&n.to_le_bytes());
    }
    for p in &image.pixels {
        for c in p {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    bytes.extend_from_slice(mask.unwrap_or(&[]));
    for (i, rgba) in alternatives {
        bytes.extend_from_slice(&i.to_le_bytes());
        for c in rgba {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    bytes
}

/// The image, the mask's flags (if the payload has a mask) and the alternatives of a payload whose
/// every length agrees with its header.
#[allow(clippy::type_complexity)]
fn decode(payload: &[u8]) -> Option<(Image, Option<Vec<u8>>, Vec<(u32, [f32; 4])>)> {
    let (head, body) = payload.split_at_checked(16)?;
    let (width, height, count, with_mask) = (word(head), word(&head[4..]), word(&head[8..]), word(&head[12..]));
    let pixels = usize::try_from(u64::from(width) * u64::from(height)).ok()?;
    let mask_len = match with_mask {
        0 => 0,
        1 => pixels,
        _ => return None,
    };
    if body.len() != pixels.checked_mul(16)? + mask_len + count as usize * 20 {
        return None;
    }
    let (colour, rest) = body.split_at(pixels * 16);
    let (mask, alternatives) = rest.split_at(mask_len);
    let f = |b: &[u8]| f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
    let pixels = colour.chunks_exact(16).map(|p| std::array::from_fn(|c| f(&p[4 * c..]))).collect();
    let alternatives =
        alternatives.chunks_exact(20).map(|a| (word(a), std::array::from_fn(|c| f(&a[4 + 4 * c..])))).collect();
    Some((Image { width, height, pixels }, (with_mask == 1).then(|| mask.to_vec()), alternatives))
}

/// What a long-lived worker keeps of what it read, by entry: the decoded image or render.
#[derive(Default)]
struct Memory {
    on: bool,
    bytes: usize,
    order: std::collections::VecDeque<PathBuf>,
    images: std::collections::HashMap<PathBuf, Image>,
    renders: std::collections::HashMap<PathBuf, reference::Render>,
}

/// At most this much is kept in memory: the catalog's references and readings and the renders of the
/// mistakes a class's hints compare, most of them.
const MEMORY_BYTES: usize = 192 << 20;

fn memory() -> std::sync::MutexGuard<'static, Memory> {
    static MEMORY: std::sync::OnceLock<std::sync::Mutex<Memory>> = std::sync::OnceLock::new();
    MEMORY.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner())
}

/// Whether what is read is also kept in this process's memory, so a second read of an entry costs a
/// copy instead of a decompression: for a worker that grades many submissions
/// ([`super::pool::serve_many`]). Entries are immutable once written (their name is a hash of
/// everything they depend on), so a kept copy is never stale.
pub fn keep_in_memory(on: bool) {
    let mut m = memory();
    m.on = on;
    if !on {
        *m = Memory::default();
    }
}

/// Keeps `bytes` more in memory under `path`, forgetting the oldest entries past [`MEMORY_BYTES`].
fn remember(m: &mut Memory, path: &Path, bytes: usize) {
    m.order.push_back(path.to_path_buf());
    m.bytes += bytes;
    while m.bytes > MEMORY_BYTES {
        let Some(old) = m.order.pop_front() else { break };
        let freed = m.images.remove(&old).map(|i| i.pixels.len() * 16).unwrap_or(0)
            + m.renders.remove(&old).map(|r| r.image.pixels.len() * 17).unwrap_or(0);
        m.bytes = m.bytes.saturating_sub(freed);
    }
}

/// The image stored at `path`, if it reads back whole.
pub fn load(path: &Path) -> Option<Image> {
    if let Some(image) = memory().images.get(path) {
        return Some(image.clone());
    }
    let image = match decode(&open(path, Kind::Image)?)? {
        (image, None, alternatives) if alternatives.is_empty() => image,
        _ => return None,
    };
    let mut m = memory();
    if m.on && !m.images.contains_key(path) {
        remember(&mut m, path, image.pixels.len() * 16);
        m.images.insert(path.to_path_buf(), image.clone());
    }
    Some(image)
}

/// Stores `image` at `path` (best effort: a cache that cannot be written only costs time).
pub fn store(path: &Path, image: &Image) {
    let _ = files::write_atomic_unsynced(path, &seal(Kind::Image, &encode(image, None, &[])));
}

/// The reference render (image, mask and alternatives) stored at `path`, if it reads back whole.
pub fn load_render(path: &Path) -> Option<reference::Render> {
    if let Some(render) = memory().renders.get(path) {
        return Some(render.clone());
    }
    let (image, flags, alternatives) = decode(&open(path, Kind::Render)?)?;
    let mask = framebuffer::Mask { width: image.width, height: image.height, flags: flags? };
    let render = reference::Render { image, mask, stats: Default::default(), alternatives };
    let mut m = memory();
    if m.on && !m.renders.contains_key(path) {
        remember(&mut m, path, render.image.pixels.len() * 17);
        m.renders.insert(path.to_path_buf(), render.clone());
    }
    Some(render)
}

/// Stores a reference render at `path` (best effort, like [`store`]): one file, so a reader finds the
/// image, its mask and its alternatives together or not at all.
pub fn store_render(path: &Path, render: &reference::Render) {
    let payload = encode(&render.image, Some(&render.mask.flags), &render.alternatives);
    let _ = files::write_atomic_unsynced(path, &seal(Kind::Render, &payload));
}

/// The conditioning estimate stored at `path`, if it reads back whole.
pub fn load_conditioning(path: &Path) -> Option<reference::Conditioning> {
    toml::from_str(std::str::from_utf8(&open(path, Kind::Conditioning)?).ok()?).ok()
}

/// Stores a conditioning estimate at `path` (best effort, like [`store`]).
pub fn store_conditioning(path: &Path, conditioning: &reference::Conditioning) {
    if let Ok(text) = toml::to_string(conditioning) {
        let _ = files::write_atomic_unsynced(path, &seal(Kind::Conditioning, text.as_bytes()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        std::env::temp_dir().join(format!("shadecheck-cache-{name}-{}", std::process::id()))
    }

    #[test]
    fn an_image_survives_the_cache_bit_for_bit_and_a_damaged_file_is_ignored() {
        let dir = scratch("image");
        let mut image = Image::new(3, 2, [0.25, 0.5, 0.75, 1.0]);
        image.set(1, 1, [f32::NAN, -0.0, f32::INFINITY, 1e-30]);
        let p = path(&dir, "vulkan/x", "source", "hash", "m");
        store(&p, &image);
        let back = load(&p).unwrap();
        let bits = |i: &Image| i.pixels.iter().flat_map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
        assert_eq!(bits(&back), bits(&image));
        let bytes = std::fs::read(&p).unwrap();
        std::fs::write(&p, &bytes[..bytes.len() - 1]).unwrap();
        assert!(load(&p).is_none(), "a torn file");
        for at in [2, 5, 9, 17, HEADER + 3] {
            let mut flipped = bytes.clone();
            flipped[at] ^= 0x10;
            std::fs::write(&p, &flipped).unwrap();
            assert!(load(&p).is_none(), "a flipped bit at byte {at} is caught");
        }
        std::fs::write(&p, b"").unwrap();
        assert!(load(&p).is_none(), "an empty file");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_reference_render_survives_with_its_mask_and_alternatives() {
        let dir = scratch("render");
        let image = Image::new(3, 2, [0.25, 0.5, 0.75, 1.0]);
        let mut mask = framebuffer::Mask::none(3, 2);
        mask.exempt(2, 1, framebuffer::Exemption::Coverage);
        let alternatives = vec![(5, [0.125, 0.0, 1.5, 1.0]), (5, [0.0, 0.25, 0.5, 1.0])];
        let render = reference::Render { image, mask, stats: Default::default(), alternatives };
        let p = path(&dir, "vulkan/x", "source", "hash", "r");
        store_render(&p, &render);
        let back = load_render(&p).unwrap();
        assert_eq!((&back.image, &back.mask, &back.alternatives), (&render.image, &render.mask, &render.alternatives));
        assert!(load(&p).is_none(), "a render is not read as a bare image");
        assert!(load_conditioning(&p).is_none(), "nor as a conditioning estimate");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_256_square_render_is_stored_in_a_fraction_of_its_size() {
        let dir = scratch("size");
        let mut image = Image::new(256, 256, [0.0, 0.0, 0.0, 1.0]);
        for y in 64..192 {
            for x in 64..192 {
                let v = ((x * y) as f32 / 37.0).sin() * 0.5 + 0.5;
                image.set(x, y, [v, v * 0.5, 1.0 - v, 1.0]);
            }
        }
        let p = path(&dir, "a", "s", "h", "big");
        store(&p, &image);
        let size = std::fs::metadata(&p).unwrap().len();
        assert!(size < 1 << 19, "{size} bytes for a 1 MiB image");
        assert_eq!(load(&p).as_ref(), Some(&image));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_conditioning_estimate_survives_with_an_infinite_estimate() {
        use reference::{Cause, Conditioning};
        let dir = scratch("conditioning");
        let c = Conditioning {
            ill_conditioned: true,
            causes: vec![
                Cause::PositionRounding {
                    eye_distance: 0.1 + 0.2,
                    nearest_light: Some((1, f64::INFINITY)),
                    colour_error: 1e-310,
                },
                Cause::PositionRounding { eye_distance: 3.0, nearest_light: None, colour_error: -0.0 },
                Cause::Unrenderable { reason: "a \"quoted\" reason\nover lines".into() },
                Cause::Shininess { shininess: 128.0, colour_error: 2.5e-3 },
            ],
            estimated_colour_error: f64::INFINITY,
            estimated_position_error_px: std::f64::consts::PI,
        };
        let p = path(&dir, "a", "", "h", "conditioning");
        store_conditioning(&p, &c);
        let back = load_conditioning(&p).unwrap();
        assert_eq!(format!("{back:?}"), format!("{c:?}"), "bit for bit, the sign of zero included");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_entry_is_named_by_everything_it_depends_on() {
        let dir = Path::new("/c");
        let p = path(dir, "vulkan/llvmpipe", "source", "hash", "reflection-sign.cube.phong");
        assert!(p.file_name().unwrap().to_str().unwrap().starts_with("reflection-sign.cube.phong-"));
        assert_eq!(p, path(dir, "vulkan/llvmpipe", "source", "hash", "reflection-sign.cube.phong"), "stable");
        for other in [
            path(dir, "gl/llvmpipe", "source", "hash", "reflection-sign.cube.phong"),
            path(dir, "vulkan/llvmpipe", "source2", "hash", "reflection-sign.cube.phong"),
            path(dir, "vulkan/llvmpipe", "source", "hash2", "reflection-sign.cube.phong"),
            path(dir, "vulkan/llvmpipe", "sourceh", "ash", "reflection-sign.cube.phong"),
        ] {
            assert_ne!(p, other);
        }
        let odd = path(dir, "a", "b", "c", "../x y");
        assert_eq!(odd.parent(), Some(dir), "a label never leaves the folder: {odd:?}");
    }

    #[test]
    fn each_build_has_its_own_folder_and_clearing_removes_only_entries() {
        let root = scratch("builds");
        let exe = root.join("tool");
        std::fs::create_dir_all(&root).unwrap();
        std::fs::write(&exe, b"one").unwrap();
        let first = build_dir(&root, &exe);
        assert_eq!(first, build_dir(&root, &exe), "stable for one build");
        std::fs::write(&exe, b"a rebuilt tool").unwrap();
        let second = build_dir(&root, &exe);
        assert_ne!(first, second, "a rebuilt executable starts afresh");
        store(&path(&first, "a", "", "h", "x"), &Image::new(1, 1, [0.0; 4]));
        store(&path(&second, "a", "", "h", "y"), &Image::new(1, 1, [0.0; 4]));
        std::fs::write(second.join("notes.txt"), b"not the cache's").unwrap();
        assert_eq!(usage(&root).0, 2);
        assert_eq!(clear(&root).unwrap(), 2);
        assert_eq!(usage(&root), (0, 0));
        assert!(!first.exists() && second.join("notes.txt").exists(), "a file the cache did not write stays");
        assert!(exe.exists());
        let _ = std::fs::remove_dir_all(&root);
    }
}
