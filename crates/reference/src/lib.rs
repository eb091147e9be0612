//! The CPU reference renderer: what a conforming GPU draws for a [`scene::Frame`] under the student
//! contract (`shaders/contract.wgsl`), up to float rounding, plus a [`framebuffer::Mask`] of the pixels
//! where a conforming GPU may legitimately decide otherwise.
//!
//! The rasterizer knows coverage, depth and interpolation; colour is the `lighting` crate's one
//! `shade()` function, called per vertex (Gouraud) or per pixel (Phong), as in dEQP's ShaderRenderCase.
//!
//! # Stages
//! | stage | file | input | output |
//! |---|---|---|---|
//! | vertex | `vertex.rs` | f32 positions/normals, uniforms | per vertex: window position (f64), 1/w, snapped position; varyings |
//! | setup | `setup.rs` | three vertices | a `Triangle`: integer edge functions with the top-left rule, culling, depth plane, float edges |
//! | edge sharing | `mask.rs` | drawn triangles' vertices (identified by position and normal bits) | which edges are discontinuous |
//! | binning | `visibility.rs` | triangle bounding boxes | per band of [`BAND_ROWS`] rows: triangles in draw order |
//! | visibility | `visibility.rs` | a band's triangles | per pixel: winning triangle and depth; lists of competing and near-edge fragments |
//! | shading | `shade_pass.rs` | the winner, varyings | RGBA for the pixel (one `shade()` per pixel at most) |
//! | mask | `mask.rs` | the visibility record | exemption flags |
//!
//! `pipeline.rs` runs them in order; `uniforms.rs` converts the f32 uniform blocks to `lighting`'s types.
//! Beside the pipeline, `conditioning.rs` estimates from a frame alone whether f32 evaluation on a GPU
//! legitimately loses more accuracy than a tolerance allows ([`conditioning`]).
//!
//! Bands run in parallel on rayon; each band draws its triangles in index order, so the image and mask
//! do not depend on the thread count.
//!
//! # Conventions
//! - Vertex stage in f64 from the f32 inputs: p_eye = M·(pos, 1), clip = P·p_eye (matrices column-major,
//!   `m[c][r]`). Window space is wgpu's framebuffer space: x = (x/w · ½ + ½) W, y = (½ − y/w · ½) H
//!   (y down), z = z/w; the centre of pixel (px, py) is (px + ½, py + ½).
//! - Coverage: exact integer edge tests on positions snapped to 1/256 pixel, top-left fill rule (a
//!   centre exactly on an edge is covered only for a top edge — horizontal, triangle below — or a left
//!   edge). Front faces are counter-clockwise in NDC (wgpu `FrontFace::Ccw`, cull `Back`), decided by the
//!   sign of the snapped area; zero area is not drawn.
//! - Depth: linear in screen space from the unsnapped positions, rounded to f32, `Less` against a
//!   buffer cleared to 1.0; at equal depth the earlier triangle keeps the pixel.
//! - Varyings: perspective-correct from the unsnapped positions (λ_k / w_k, renormalized).
//! - Output: alpha 1 where a fragment was written, (0, 0, 0, 0) elsewhere; colour not clamped.
//!
//! # Mask
//! - [`framebuffer::Exemption::Coverage`]: the centre lies within [`COVERAGE_MARGIN_SUBPIXELS`] of an edge
//!   across which the image is discontinuous (one not shared, by the same two vertices — bit-identical
//!   position and normal, whatever the index — by two drawn triangles: boundaries, silhouettes, creases),
//!   of a fragment not behind the winner; or in a
//!   triangle whose facing a one-subpixel change could flip.
//! - [`framebuffer::Exemption::Depth`]: the winner's f32 depth and a competitor's (a losing covering
//!   fragment, or the clear value) are within [`DEPTH_MARGIN_ULPS`].
//!
//! # Non-goals
//! No clipping (a vertex outside 0 ≤ z ≤ w, or w ≤ 0, is an error; x and y need no clipping within
//! the guard band), no MSAA, no blending, no texture sampling, no derivatives, one draw per frame.

mod conditioning;
mod error;
mod mask;
mod options;
mod output;
mod pipeline;
mod pool;
mod setup;
mod shade_pass;
mod uniforms;
mod vertex;
mod visibility;

use glam::{DVec3, Vec3};
use scene::Frame;

pub use conditioning::{
    conditioning, conditioning_in, Cause, Conditioning, CONDITIONING_SAFETY, COVERAGE_MARGIN_PIXELS,
};
pub use error::RenderError;
pub use mask::DEPTH_MARGIN_ULPS;
pub use options::{readings, Options, PhongNormal, Precision};
pub use output::{Render, Stats};
pub use setup::COVERAGE_MARGIN_SUBPIXELS;
pub use visibility::BAND_ROWS;

/// The revision of the reference's rules (rasterization, interpolation, shading, masks). Goldens record
/// it; bump it whenever a change alters any rendered bit, then re-bless (`cargo run --release -- bless`).
pub const VERSION: u32 = 1;

/// The largest image side accepted: 16384, the largest `max_texture_dimension_2d` wgpu adapters
/// commonly offer. It also bounds the edge-function arithmetic (see [`GUARD_BAND_PIXELS`]).
pub const MAX_DIMENSION: u32 = 16384;

/// Window positions are accepted within ±2²¹ pixels of the origin (2²⁹ subpixels): beyond it the
/// integer edge functions could overflow i64. A vertex outside is a [`RenderError::OutsideGuardBand`].
pub const GUARD_BAND_PIXELS: f64 = (setup::GUARD_BAND_SUBPIXELS / setup::SUBPIXELS) as f64;

/// Renders `frame` as a conforming GPU would, with `options`' shading model, Phong reading, precision
/// and thread count.
///
/// The colour of a fragment at eye-space point p with unit normal n is the contract's
/// `colour = C_a ⊙ I_a + Σ_{j < count} att_j (diffuse_j + specular_j)` (see `lighting::shade`):
/// - Gouraud: evaluated per vertex with n = normalize(K·normal), then interpolated.
/// - Phong: p and the normal ([`PhongNormal`]) interpolated, n = normalize(interpolated), evaluated per pixel.
///
/// Errors (never panics): a malformed mesh (normal count, index count, index out of range), a used
/// vertex outside the depth range, non-finite or beyond the guard band, more than 4 lights, a uniform
/// that is not finite ([`RenderError::NonFiniteUniform`]), an image larger than [`MAX_DIMENSION`], or a
/// thread pool that cannot be built. A NaN or infinite *normal* is not an error: it normalizes to zero,
/// so the vertex gets the ambient term only (`lighting::normalize_or_zero`).
pub fn render(frame: &Frame, options: &Options) -> Result<Render, RenderError> {
    let (width, height) = (frame.width, frame.height);
    if width > MAX_DIMENSION || height > MAX_DIMENSION {
        return Err(RenderError::ImageTooLarge { width, height, limit: MAX_DIMENSION });
    }
    let go = || match options.precision {
        Precision::F64 => pipeline::run::<DVec3>(frame, options),
        Precision::F32 => pipeline::run::<Vec3>(frame, options),
    };
    match options.threads {
        Some(threads) => pool::pool(threads)?.install(go),
        None => go(),
    }
}
