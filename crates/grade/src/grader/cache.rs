//! Renders of the known mistakes, kept on disk for a batch: the image of mistake X on scene S depends
//! only on the adapter, the model answer, the mistake and the scene — never on the student — so a class
//! renders each once and every worker after the first reads it back (a read is ~1 ms; a render with
//! its pipeline, ~20 ms).
//!
//! Format: `SCF1`, width and height (u32 LE), then width × height × 4 f32 LE. Written atomically; a
//! file that does not read back whole is ignored and rendered again.

use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

use framebuffer::Image;

const MAGIC: &[u8; 4] = b"SCF1";

/// The file of one render in `dir`: named by a hash of everything the image depends on.
pub fn path(dir: &Path, adapter: &str, source: &str, frame_hash: &str, label: &str) -> PathBuf {
    let mut h = DefaultHasher::new();
    (adapter, source, frame_hash).hash(&mut h);
    dir.join(format!("{label}-{:016x}.f32", h.finish()))
}

/// The image stored at `path`, if it reads back whole.
pub fn load(path: &Path) -> Option<Image> {
    let bytes = std::fs::read(path).ok()?;
    let (head, rest) = bytes.split_at_checked(12)?;
    if &head[..4] != MAGIC {
        return None;
    }
    let width = u32::from_le_bytes(head[4..8].try_into().ok()?);
    let height = u32::from_le_bytes(head[8..12].try_into().ok()?);
    if rest.len() as u64 != u64::from(width) * u64::from(height) * 16 {
        return None;
    }
    let pixels = rest
        .chunks_exact(16)
        .map(|p| std::array::from_fn(|c| f32::from_le_bytes([p[4 * c], p[4 * c + 1], p[4 * c + 2], p[4 * c + 3]])))
        .collect();
    Some(Image { width, height, pixels })
}

/// Stores `image` at `path` (best effort: a cache that cannot be written only costs time).
pub fn store(path: &Path, image: &Image) {
    let mut bytes = Vec::with_capacity(12 + image.pixels.len() * 16);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&image.width.to_le_bytes());
    bytes.extend_from_slice(&image.height.to_le_bytes());
    for p in &image.pixels {
        for c in p {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    let _ = files::write_atomic(path, &bytes);
}

/// The reference render (image, mask and alternatives) stored at `path`, if it reads back whole. The
/// mask's flags follow the image, one byte per pixel; the alternatives, 20 bytes each (pixel index u32
/// LE, then RGBA f32 LE).
pub fn load_render(path: &Path) -> Option<reference::Render> {
    let image = load(path)?;
    let flags = std::fs::read(path.with_extension("mask")).ok()?;
    if flags.len() != image.pixels.len() {
        return None;
    }
    let bytes = std::fs::read(path.with_extension("alt")).ok()?;
    if bytes.len() % 20 != 0 {
        return None;
    }
    let word = |b: &[u8]| [b[0], b[1], b[2], b[3]];
    let alternatives = bytes
        .chunks_exact(20)
        .map(|a| (u32::from_le_bytes(word(a)), std::array::from_fn(|c| f32::from_le_bytes(word(&a[4 + 4 * c..])))))
        .collect();
    let mask = framebuffer::Mask { width: image.width, height: image.height, flags };
    Some(reference::Render { image, mask, stats: Default::default(), alternatives })
}

/// Stores a reference render at `path` (best effort, like [`store`]). The mask and the alternatives go
/// first, so a reader that finds the image finds them.
pub fn store_render(path: &Path, render: &reference::Render) {
    let _ = files::write_atomic(&path.with_extension("mask"), &render.mask.flags);
    let mut alternatives = Vec::with_capacity(render.alternatives.len() * 20);
    for (i, rgba) in &render.alternatives {
        alternatives.extend_from_slice(&i.to_le_bytes());
        for c in rgba {
            alternatives.extend_from_slice(&c.to_le_bytes());
        }
    }
    let _ = files::write_atomic(&path.with_extension("alt"), &alternatives);
    store(path, &render.image);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_image_survives_the_cache_bit_for_bit_and_a_torn_file_is_ignored() {
        let dir = std::env::temp_dir().join(format!("shadecheck-cache-{}", std::process::id()));
        let mut image = Image::new(3, 2, [0.25, 0.5, 0.75, 1.0]);
        image.set(1, 1, [f32::NAN, -0.0, f32::INFINITY, 1e-30]);
        let p = path(&dir, "vulkan/x", "source", "hash", "m");
        store(&p, &image);
        let back = load(&p).unwrap();
        let bits = |i: &Image| i.pixels.iter().flat_map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
        assert_eq!(bits(&back), bits(&image));
        let bytes = std::fs::read(&p).unwrap();
        std::fs::write(&p, &bytes[..bytes.len() - 1]).unwrap();
        assert!(load(&p).is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_reference_render_survives_with_its_mask_and_alternatives() {
        let dir = std::env::temp_dir().join(format!("shadecheck-cache-render-{}", std::process::id()));
        let image = Image::new(3, 2, [0.25, 0.5, 0.75, 1.0]);
        let mut mask = framebuffer::Mask::none(3, 2);
        mask.exempt(2, 1, framebuffer::Exemption::Coverage);
        let alternatives = vec![(5, [0.125, 0.0, 1.5, 1.0]), (5, [0.0, 0.25, 0.5, 1.0])];
        let render = reference::Render { image, mask, stats: Default::default(), alternatives };
        let p = path(&dir, "vulkan/x", "source", "hash", "r");
        store_render(&p, &render);
        let back = load_render(&p).unwrap();
        assert_eq!((&back.image, &back.mask, &back.alternatives), (&render.image, &render.mask, &render.alternatives));
        std::fs::remove_file(p.with_extension("alt")).unwrap();
        assert!(load_render(&p).is_none(), "a render without its alternatives is rendered again");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
