//! Work that does not depend on the student, kept on disk for a batch: the reference render of a
//! scene and the render of each known mistake on it depend only on the tool's version, the adapter,
//! the shader and the scene — never on the submission — so a class computes each once and every worker
//! after the first reads it back (a read is ~1 ms; a render with its pipeline, ~20 ms). An entry is
//! ~1 MiB (256² RGBA f32), so the cache lives for one batch, not across runs.
//!
//! Each entry is one file named by a SHA-256 of everything its content depends on, the tool's version
//! first, so another version or driver never reads it. Format `SCF2`: width, height (u32 LE), the
//! alternatives' count (u32 LE), an FNV-1a 64 checksum of the rest (u64 LE), then width × height × 4
//! f32 LE, and for a reference render its mask (one byte per pixel) and alternatives (20 bytes each:
//! pixel index u32 LE, RGBA f32 LE). Written atomically (temp + rename), so concurrent workers see a
//! whole entry or none; an entry that is short, long or fails its checksum is rendered again and
//! rewritten, never trusted.

use std::path::{Path, PathBuf};

use framebuffer::Image;
use sha2::{Digest, Sha256};

const MAGIC: &[u8; 4] = b"SCF2";
const HEADER: usize = 24;

/// The file of one entry in `dir`: `label` (for a reader of the folder) and a hash of the tool's
/// version and everything the content depends on.
pub fn path(dir: &Path, adapter: &str, source: &str, frame_hash: &str, label: &str) -> PathBuf {
    let mut h = Sha256::new();
    for part in [env!("CARGO_PKG_VERSION"), adapter, source, frame_hash, label] {
        h.update((part.len() as u64).to_le_bytes());
        h.update(part.as_bytes());
    }
    let digest: String = h.finalize()[..16].iter().map(|b| format!("{b:02x}")).collect();
    let label: String =
        label.chars().map(|c| if c.is_ascii_alphanumeric() || "-.".contains(c) { c } else { '_' }).take(120).collect();
    dir.join(format!("{label}-{digest}.scf"))
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

fn encode(image: &Image, mask: Option<&[u8]>, alternatives: &[(u32, [f32; 4])]) -> Vec<u8> {
    let mut body = Vec::with_capacity(image.pixels.len() * 17 + alternatives.len() * 20);
    for p in &image.pixels {
        for c in p {
            body.extend_from_slice(&c.to_le_bytes());
        }
    }
    body.extend_from_slice(mask.unwrap_or(&[]));
    for (i, rgba) in alternatives {
        body.extend_from_slice(&i.to_le_bytes());
        for c in rgba {
            body.extend_from_slice(&c.to_le_bytes());
        }
    }
    let mut bytes = Vec::with_capacity(HEADER + body.len());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&image.width.to_le_bytes());
    bytes.extend_from_slice(&image.height.to_le_bytes());
    bytes.extend_from_slice(&(alternatives.len() as u32).to_le_bytes());
    bytes.extend_from_slice(&fnv1a(&body).to_le_bytes());
    bytes.extend_from_slice(&body);
    bytes
}

/// The image, the mask's flags (`with_mask`) and the alternatives of the entry at `path`, if it reads
/// back whole and checks out.
#[allow(clippy::type_complexity)]
fn decode(path: &Path, with_mask: bool) -> Option<(Image, Vec<u8>, Vec<(u32, [f32; 4])>)> {
    let bytes = std::fs::read(path).ok()?;
    let (head, body) = bytes.split_at_checked(HEADER)?;
    let word = |b: &[u8]| [b[0], b[1], b[2], b[3]];
    if &head[..4] != MAGIC {
        return None;
    }
    let width = u32::from_le_bytes(word(&head[4..]));
    let height = u32::from_le_bytes(word(&head[8..]));
    let count = u64::from(u32::from_le_bytes(word(&head[12..])));
    let checksum = u64::from_le_bytes(head[16..24].try_into().ok()?);
    let pixels = u64::from(width) * u64::from(height);
    let expected = pixels * 16 + if with_mask { pixels } else { 0 } + count * 20;
    if body.len() as u64 != expected || fnv1a(body) != checksum {
        return None;
    }
    let (colour, rest) = body.split_at(pixels as usize * 16);
    let (mask, alternatives) = rest.split_at(if with_mask { pixels as usize } else { 0 });
    let pixels =
        colour.chunks_exact(16).map(|p| std::array::from_fn(|c| f32::from_le_bytes(word(&p[4 * c..])))).collect();
    let alternatives = alternatives
        .chunks_exact(20)
        .map(|a| (u32::from_le_bytes(word(a)), std::array::from_fn(|c| f32::from_le_bytes(word(&a[4 + 4 * c..])))))
        .collect();
    Some((Image { width, height, pixels }, mask.to_vec(), alternatives))
}

/// The image stored at `path`, if it reads back whole.
pub fn load(path: &Path) -> Option<Image> {
    decode(path, false).map(|(image, _, _)| image)
}

/// Stores `image` at `path` (best effort: a cache that cannot be written only costs time).
pub fn store(path: &Path, image: &Image) {
    let _ = files::write_atomic(path, &encode(image, None, &[]));
}

/// The reference render (image, mask and alternatives) stored at `path`, if it reads back whole.
pub fn load_render(path: &Path) -> Option<reference::Render> {
    let (image, flags, alternatives) = decode(path, true)?;
    let mask = framebuffer::Mask { width: image.width, height: image.height, flags };
    Some(reference::Render { image, mask, stats: Default::default(), alternatives })
}

/// Stores a reference render at `path` (best effort, like [`store`]): one file, so a reader finds the
/// image, its mask and its alternatives together or not at all.
pub fn store_render(path: &Path, render: &reference::Render) {
    let _ = files::write_atomic(path, &encode(&render.image, Some(&render.mask.flags), &render.alternatives));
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
        let mut flipped = bytes.clone();
        flipped[HEADER + 5] ^= 0x10;
        std::fs::write(&p, &flipped).unwrap();
        assert!(load(&p).is_none(), "a flipped bit fails the checksum");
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
}
