//! The scene images as browsers show them: 8-bit sRGB PNGs, and `data:` URIs of them.
//!
//! The grader writes the reference and the submission as 16-bit RGBA PNGs of *linear* values; shown as
//! they are, a browser would read them as sRGB and draw them far too dark. [`display_png`] encodes them
//! to sRGB (composited over black, the clear colour, and opaque). The diff heat map is a colour code, not
//! light, so its values pass through unchanged (8-bit or 16-bit alike).

use std::path::Path;

use base64::Engine as _;
use image::ImageEncoder as _;

use crate::ReportError;

/// What a PNG holds, which decides how it is converted for display.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageKind {
    /// Linear colour (16-bit RGBA): the reference or the submission's render. Encoded to sRGB.
    Linear,
    /// A false-colour heat map (8- or 16-bit): its values are display colours and are kept.
    HeatMap,
}

/// A PNG ready for a browser: 8-bit RGBA, sRGB.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DisplayImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The encoded PNG file.
    pub png: Vec<u8>,
}

impl DisplayImage {
    /// The PNG as a `data:image/png;base64,…` URI, for `<img src>` and the platforms' image fields.
    pub fn data_uri(&self) -> String {
        data_uri(&self.png)
    }
}

/// `png` as a `data:image/png;base64,…` URI.
pub fn data_uri(png: &[u8]) -> String {
    format!("data:image/png;base64,{}", base64::engine::general_purpose::STANDARD.encode(png))
}

/// Reads the PNG at `path` and converts it for display as `kind` says (see the module docs).
///
/// Errors: the file cannot be read, is not a PNG, or (for [`ImageKind::Linear`]) is not 16-bit RGBA.
pub fn display_png(path: &Path, kind: ImageKind) -> Result<DisplayImage, ReportError> {
    let (width, height, rgba) = match kind {
        ImageKind::Linear => {
            let (w, h, codes) = framebuffer::read_rgba16_png(path)
                .map_err(|e| ReportError::Image { path: path.to_path_buf(), what: e.to_string() })?;
            (w, h, codes.iter().flat_map(|p| linear_to_display(*p)).collect::<Vec<u8>>())
        }
        ImageKind::HeatMap => {
            let bytes = std::fs::read(path).map_err(|source| ReportError::Read { path: path.to_path_buf(), source })?;
            let decoded = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png).map_err(|e| {
                ReportError::Image { path: path.to_path_buf(), what: format!("not a readable PNG ({e})") }
            })?;
            let rgba = decoded.to_rgba8();
            let (w, h) = rgba.dimensions();
            // Opaque over black, as the renders are shown.
            let pixels = rgba.pixels().flat_map(|p| {
                let a = u32::from(p[3]);
                let over = |c: u8| ((u32::from(c) * a + 127) / 255) as u8;
                [over(p[0]), over(p[1]), over(p[2]), 255]
            });
            (w, h, pixels.collect())
        }
    };
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&rgba, width, height, image::ExtendedColorType::Rgba8)
        .map_err(|e| ReportError::Image {
            path: path.to_path_buf(),
            what: format!("cannot encode for display ({e})"),
        })?;
    Ok(DisplayImage { width, height, png })
}

/// One linear 16-bit RGBA pixel as opaque 8-bit sRGB, composited over black.
fn linear_to_display(p: [u16; 4]) -> [u8; 4] {
    let alpha = f64::from(p[3]) / 65535.0;
    let channel = |c: u16| srgb8(f64::from(c) / 65535.0 * alpha);
    [channel(p[0]), channel(p[1]), channel(p[2]), 255]
}

/// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1], as an 8-bit code.
pub(crate) fn srgb8(linear: f64) -> u8 {
    let v = linear.clamp(0.0, 1.0);
    let encoded = if v <= 0.003_130_8 { 12.92 * v } else { 1.055 * v.powf(1.0 / 2.4) - 0.055 };
    (encoded * 255.0).round() as u8
}

#[cfg(test)]
mod tests {
    use super::*;
    use framebuffer::{write_rgba16_png, Image};

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("report-png-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn decode(png: &[u8]) -> image::RgbaImage {
        image::load_from_memory_with_format(png, image::ImageFormat::Png).unwrap().to_rgba8()
    }

    #[test]
    fn the_transfer_function_matches_known_codes() {
        assert_eq!(srgb8(0.0), 0);
        assert_eq!(srgb8(1.0), 255);
        assert_eq!(srgb8(0.5), 188);
        assert_eq!(srgb8(0.05), 63);
        assert_eq!(srgb8(0.002), 7); // the linear segment: 12.92 * 0.002 * 255 = 6.6
        assert_eq!(srgb8(f64::NAN.max(0.0)), 0);
        assert_eq!(srgb8(7.0), 255);
    }

    #[test]
    fn a_linear_render_becomes_opaque_srgb_over_black() {
        let dir = scratch("linear");
        let mut img = Image::new(2, 1, [0.5, 0.05, 1.0, 1.0]);
        img.set(1, 0, [1.0, 1.0, 1.0, 0.0]);
        let path = dir.join("ref.png");
        write_rgba16_png(&path, &img).unwrap();
        let shown = display_png(&path, ImageKind::Linear).unwrap();
        assert_eq!((shown.width, shown.height), (2, 1));
        let px = decode(&shown.png);
        assert_eq!(px.get_pixel(0, 0).0, [188, 63, 255, 255]);
        assert_eq!(px.get_pixel(1, 0).0, [0, 0, 0, 255], "nothing drawn shows as the black clear colour");
        assert!(shown.data_uri().starts_with("data:image/png;base64,iVBORw0KGgo"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_heat_map_keeps_its_colours_whether_8_or_16_bit() {
        let dir = scratch("heat");
        let p8 = dir.join("diff8.png");
        image::RgbaImage::from_pixel(3, 2, image::Rgba([240, 120, 0, 255])).save(&p8).unwrap();
        assert_eq!(decode(&display_png(&p8, ImageKind::HeatMap).unwrap().png).get_pixel(2, 1).0, [240, 120, 0, 255]);
        let p16 = dir.join("diff16.png");
        write_rgba16_png(&p16, &Image::new(1, 1, [1.0, 0.0, 0.25, 1.0])).unwrap();
        assert_eq!(decode(&display_png(&p16, ImageKind::HeatMap).unwrap().png).get_pixel(0, 0).0, [255, 0, 64, 255]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn missing_or_wrong_files_are_errors_naming_the_file() {
        let dir = scratch("bad");
        let missing = dir.join("missing.png");
        let err = display_png(&missing, ImageKind::Linear).unwrap_err().to_string();
        assert!(err.contains("missing.png"), "{err}");
        let junk = dir.join("junk.png");
        std::fs::write(&junk, b"not a png").unwrap();
        assert!(display_png(&junk, ImageKind::HeatMap).unwrap_err().to_string().contains("junk.png"));
        let eight = dir.join("eight.png");
        image::RgbaImage::from_pixel(1, 1, image::Rgba([1, 2, 3, 255])).save(&eight).unwrap();
        let err = display_png(&eight, ImageKind::Linear).unwrap_err().to_string();
        assert!(err.contains("16-bit"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
