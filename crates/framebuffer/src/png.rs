//! PNG encoding and decoding of images (16-bit RGBA) and masks (8-bit grayscale).

use std::path::Path;

use crate::{Image, Mask, PngError};
use files::write_atomic;

fn encode_png(
    path: &Path,
    width: u32,
    height: u32,
    raw: &[u8],
    color: image::ExtendedColorType,
) -> Result<Vec<u8>, PngError> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    use image::ImageEncoder;
    let mut out = Vec::new();
    // Fast deflate: renders and failure images are written by the dozen per submission, and the
    // default level was most of a failing grading's time; the files are ~1.5x larger.
    PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Adaptive)
        .write_image(raw, width, height, color)
        .map_err(|source| PngError::Encode { path: path.to_path_buf(), source })?;
    Ok(out)
}

fn decode_png(path: &Path) -> Result<image::DynamicImage, PngError> {
    let bytes = std::fs::read(path).map_err(|source| PngError::Read { path: path.to_path_buf(), source })?;
    image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .map_err(|source| PngError::Decode { path: path.to_path_buf(), source })
}

/// The bytes of `image` as a 16-bit RGBA PNG (values quantized by [`Image::to_unorm16`]), without
/// writing them: a caller that must produce several files all-or-nothing encodes every one first.
/// `path` is only the file the bytes are meant for, named in errors.
pub fn encode_rgba16_png(path: &Path, image: &Image) -> Result<Vec<u8>, PngError> {
    let raw: Vec<u8> = image.to_unorm16().iter().flat_map(|p| p.iter().flat_map(|c| c.to_ne_bytes())).collect();
    encode_png(path, image.width, image.height, &raw, image::ExtendedColorType::Rgba16)
}

/// Writes `image` as a 16-bit RGBA PNG (values quantized by [`Image::to_unorm16`]), atomically.
pub fn write_rgba16_png(path: &Path, image: &Image) -> Result<(), PngError> {
    Ok(write_atomic(path, &encode_rgba16_png(path, image)?)?)
}

/// Reads a 16-bit RGBA PNG written by [`write_rgba16_png`]; returns its raw 16-bit codes and dimensions.
pub fn read_rgba16_png(path: &Path) -> Result<(u32, u32, Vec<[u16; 4]>), PngError> {
    match decode_png(path)? {
        image::DynamicImage::ImageRgba16(buf) => {
            let (w, h) = buf.dimensions();
            let data = buf.as_raw().chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect();
            Ok((w, h, data))
        }
        other => Err(PngError::Format { path: path.to_path_buf(), expected: "16-bit RGBA", found: other.color() }),
    }
}

/// Writes `mask` as an 8-bit grayscale PNG: each pixel's value is its flag bits × 85
/// (0 = compared, 85 = coverage, 170 = depth, 255 = both), so it is readable in any viewer.
pub fn write_mask_png(path: &Path, mask: &Mask) -> Result<(), PngError> {
    let raw: Vec<u8> = mask.flags.iter().map(|f| f * 85).collect();
    let png = encode_png(path, mask.width, mask.height, &raw, image::ExtendedColorType::L8)?;
    Ok(write_atomic(path, &png)?)
}

/// Reads a mask written by [`write_mask_png`].
pub fn read_mask_png(path: &Path) -> Result<Mask, PngError> {
    match decode_png(path)? {
        image::DynamicImage::ImageLuma8(buf) => {
            let (width, height) = buf.dimensions();
            Ok(Mask { width, height, flags: buf.as_raw().iter().map(|v| v / 85).collect() })
        }
        other => Err(PngError::Format { path: path.to_path_buf(), expected: "8-bit grayscale", found: other.color() }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Exemption;

    #[test]
    fn png16_and_mask_round_trip() {
        let dir = std::env::temp_dir().join(format!("framebuffer-io-{}", std::process::id()));
        let mut img = Image::new(3, 2, [0.0, 0.0, 0.0, 0.0]);
        img.set(2, 1, [0.25, 0.5, 1.0, 1.0]);
        img.set(0, 0, [1.0 / 65535.0, 0.0, 0.0, 1.0]);
        let p = dir.join("a.png");
        write_rgba16_png(&p, &img).unwrap();
        let (w, h, data) = read_rgba16_png(&p).unwrap();
        assert_eq!((w, h), (3, 2));
        assert_eq!(data, img.to_unorm16());
        assert_eq!(data[0], [1, 0, 0, 65535]);
        assert_eq!(std::fs::read(&p).unwrap(), encode_rgba16_png(&p, &img).unwrap());

        let mut mask = Mask::none(3, 2);
        mask.exempt(1, 0, Exemption::Coverage);
        mask.exempt(1, 1, Exemption::Depth);
        mask.exempt(1, 1, Exemption::Coverage);
        let m = dir.join("a.mask.png");
        write_mask_png(&m, &mask).unwrap();
        assert_eq!(read_mask_png(&m).unwrap(), mask);
        assert_eq!(mask.count(), 2);
        assert_eq!(mask.count_of(Exemption::Depth), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
