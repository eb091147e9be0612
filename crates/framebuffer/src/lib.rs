//! The data a render hands to a comparison: a linear-float RGBA [`Image`] and a [`Mask`] of the pixels
//! whose value a conforming GPU may legitimately choose differently.
//!
//! Conventions: row 0 is the top row of the framebuffer (wgpu's framebuffer coordinates, y down);
//! values are linear (no sRGB encoding), unclamped, alpha 1 where a fragment was written and 0 where the
//! clear colour (0, 0, 0, 0) remains.
//!
//! Every file is written by [`write_atomic`] (temporary + rename), which replaces only regular files;
//! [`claim_dir`] keeps many-file outputs inside a folder the project owns.
//!
//! This crate knows nothing of who made an image: the CPU reference and the GPU renderer both produce it.

mod atomic;
mod error;
mod format;
mod image;
mod mask;
mod owned_dir;
mod png;
mod temporary;

pub use crate::atomic::{check_outputs, check_writable, write_atomic};
pub use crate::error::IoError;
pub use crate::format::TargetFormat;
pub use crate::image::Image;
pub use crate::mask::{Exemption, Mask};
pub use crate::owned_dir::{check_claimable, claim_dir, claim_dir_locked, Claim, DirLock};
pub use crate::png::{encode_rgba16_png, read_mask_png, read_rgba16_png, write_mask_png, write_rgba16_png};
pub use crate::temporary::{stale_temporaries, Temporary};
