//! The colour target's format, and what it means for the precision of a render. Plain data: the GPU
//! crate maps it onto its API's format, and the tolerance policy reads its precision, without a GPU.

/// The colour target's format: the most precise float format the adapter can render to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TargetFormat {
    /// 32-bit float channels: the shader's f32 output is stored exactly (Vulkan, Metal, DX12).
    Rgba32Float,
    /// 16-bit float channels, where the adapter cannot render to Rgba32Float (GL on llvmpipe).
    Rgba16Float,
}

impl TargetFormat {
    /// Bytes per pixel in the target (and in a readback buffer).
    pub fn bytes_per_pixel(self) -> u32 {
        match self {
            TargetFormat::Rgba32Float => 16,
            TargetFormat::Rgba16Float => 8,
        }
    }

    /// The largest relative error storing an f32 in this format may add: half an ulp for the
    /// round-to-nearest conversion, doubled because the spec also allows round-toward-zero.
    /// f32: 2^-23 (no conversion at all in practice); f16: 10 mantissa bits, 2^-10.
    pub fn relative_precision(self) -> f32 {
        match self {
            TargetFormat::Rgba32Float => f32::EPSILON,
            TargetFormat::Rgba16Float => 1.0 / 1024.0,
        }
    }

    /// `rgba32float` / `rgba16float`, as WebGPU names them.
    pub fn name(self) -> &'static str {
        match self {
            TargetFormat::Rgba32Float => "rgba32float",
            TargetFormat::Rgba16Float => "rgba16float",
        }
    }
}

impl std::fmt::Display for TargetFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
