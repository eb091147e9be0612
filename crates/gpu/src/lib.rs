//! Offscreen rendering of a resolved [`scene::Frame`] with wgpu, read back as a [`framebuffer::Image`].
//! This is the only crate of the workspace that links wgpu.
//!
//! Data flow: [`adapters`] lists what the process's one `wgpu::Instance` sees → [`Gpu::open`] makes one
//! device for an adapter → [`Gpu::render`] validates the WGSL (with the `shaders` crate), or
//! [`Gpu::render_validated`] takes a module validated once, builds or reuses a pipeline (from naga IR:
//! linted, specialised, canonicalised), draws under a time limit, and reads the colour target back
//! into f32.
//!
//! Render state (the same for every draw, and the same the CPU reference implements): triangle list,
//! counter-clockwise front faces, back faces culled, `Depth32Float` depth test `Less` cleared to 1.0,
//! one sample, colour cleared to (0, 0, 0, 0), no blending. The colour target is the most precise
//! renderable float format the adapter offers ([`TargetFormat`]).
//!
//! Nothing here panics on user input: a bad shader, a bad frame or a failing device is a [`GpuError`].

mod adapter;
mod draw;
mod error;
mod half;
mod pipeline;
mod render;
mod watchdog;

pub use adapter::{adapters, AdapterDescription};
pub use error::GpuError;
pub use framebuffer::TargetFormat;
pub use half::f16_to_f32;
pub use render::{Gpu, GpuRender, DRAW_TIMEOUT};

/// The wgpu format of a colour target.
pub(crate) fn wgpu_format(format: TargetFormat) -> wgpu::TextureFormat {
    match format {
        TargetFormat::Rgba32Float => wgpu::TextureFormat::Rgba32Float,
        TargetFormat::Rgba16Float => wgpu::TextureFormat::Rgba16Float,
    }
}
