//! What can go wrong when comparing, and the shape checks every entry point shares.

use framebuffer::{Image, Mask};

/// Why two images could not be compared, or the artifacts not written. Each message names the figures
/// involved and what to do next.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// The two images have different dimensions.
    #[error(
        "image sizes differ: expected {}x{}, actual {}x{}; render the actual image at the scene's size",
        .expected.0, .expected.1, .actual.0, .actual.1
    )]
    SizeMismatch { expected: (u32, u32), actual: (u32, u32) },
    /// The mask was made for an image of another size.
    #[error(
        "mask is {}x{} but the images are {}x{}; build the mask from the same render as the expected image",
        .mask.0, .mask.1, .image.0, .image.1
    )]
    MaskSizeMismatch { mask: (u32, u32), image: (u32, u32) },
    /// An image or mask whose buffer length disagrees with its stated dimensions (its fields are public,
    /// so nothing else stops this).
    #[error("the {which} claims {width}x{height} but holds {len} entries; it was built inconsistently")]
    Malformed { which: &'static str, width: u32, height: u32, len: usize },
    /// A tolerance that is negative or not finite would make every comparison pass (NaN compares false).
    #[error("tolerance {name:?} has max_abs {max_abs}, which must be finite and >= 0")]
    InvalidTolerance { name: String, max_abs: f32 },
    /// Writing an artifact failed.
    #[error("writing failure artifacts: {0}")]
    Io(#[from] framebuffer::PngError),
    /// Writing an artifact's folder or file failed.
    #[error("writing failure artifacts: {0}")]
    File(#[from] files::FileError),
}

fn pixel_count(width: u32, height: u32) -> usize {
    width as usize * height as usize
}

/// Checks that both images and the mask are well formed and of one size.
pub(crate) fn check_shapes(expected: &Image, actual: &Image, mask: &Mask) -> Result<(), CompareError> {
    for (which, image) in [("expected image", expected), ("actual image", actual)] {
        if image.pixels.len() != pixel_count(image.width, image.height) {
            return Err(CompareError::Malformed {
                which,
                width: image.width,
                height: image.height,
                len: image.pixels.len(),
            });
        }
    }
    if mask.flags.len() != pixel_count(mask.width, mask.height) {
        return Err(CompareError::Malformed {
            which: "mask",
            width: mask.width,
            height: mask.height,
            len: mask.flags.len(),
        });
    }
    let size = (expected.width, expected.height);
    if (actual.width, actual.height) != size {
        return Err(CompareError::SizeMismatch { expected: size, actual: (actual.width, actual.height) });
    }
    if (mask.width, mask.height) != size {
        return Err(CompareError::MaskSizeMismatch { mask: (mask.width, mask.height), image: size });
    }
    Ok(())
}
