//! The data a render hands to a comparison: a linear-float RGBA [`Image`] and a [`Mask`] of the pixels
//! whose value a conforming GPU may legitimately choose differently.
//!
//! Conventions: row 0 is the top row of the framebuffer (wgpu's framebuffer coordinates, y down);
//! values are linear (no sRGB encoding), unclamped, alpha 1 where a fragment was written and 0 where the
//! clear colour (0, 0, 0, 0) remains.
//!
//! Every PNG is written by `files::write_atomic` (temporary + rename), which replaces only regular files.
//!
//! This crate knows nothing of who made an image: the CPU reference and the GPU renderer both produce it.

mod error;
mod format;
mod image;
mod mask;
mod png;

pub use crate::error::PngError;
pub use crate::format::TargetFormat;
pub use crate::image::{canvas_channel, Image};
pub use crate::mask::{Exemption, Mask};
pub use crate::png::{encode_rgba16_png, read_mask_png, read_rgba16_png, write_mask_png, write_rgba16_png};
