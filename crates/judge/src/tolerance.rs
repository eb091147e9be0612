//! The tolerances a GPU render is held to, each bounded by a measurement and by the arithmetic allowed.

use compare::Tolerance;
use framebuffer::TargetFormat;

/// Largest per-channel |GPU − reference| accepted on an f32 colour target (Vulkan lavapipe, real GPUs).
///
/// What bounds it: the reference shades in f64 from the very f32 inputs the GPU gets, so the difference
/// is the GPU's f32 arithmetic alone: ~1e-6 for ambient + diffuse, plus WGSL's accuracy rules for the
/// builtins — `normalize`/`inverseSqrt` 2 ulp, and `pow(x, n) = exp2(n log2 x)` whose log2 may be off by
/// 2⁻²¹ absolute near x = 1, so a shininess-200 highlight may carry a relative error of
/// 200 · 2⁻²¹ · ln 2 ≈ 6.6e-5 by the spec (real drivers do far better). Measured on lavapipe over the
/// whole catalog: see README (worst observed 2.1e-5 in the first prototype). 1e-4 sits above both and is
/// still 20× tighter than Amber's default (0.002) and 100× tighter than piglit's (0.01).
pub const F32_TARGET_MAX_ABS: f32 = 1e-4;

/// Largest per-channel |GPU − reference| accepted on an f16 colour target (the GL backend, whose
/// downlevel rules forbid rendering to Rgba32Float).
///
/// What bounds it: the f32 result is stored in a half float with 10 mantissa bits; llvmpipe truncates
/// rather than rounds, so a value in [0.5, 1) may lose up to one full step, 2⁻¹¹ ≈ 4.9e-4. Add the f32
/// arithmetic above (≤ 1e-4) and the bound is ~5.9e-4; 1e-3 leaves a factor ~1.7 over that and is still
/// 10× tighter than piglit's 0.01.
pub const F16_TARGET_MAX_ABS: f32 = 1e-3;

/// The tolerance for a GPU render into `format`, compared with the CPU reference.
pub fn tolerance_for(format: TargetFormat) -> Tolerance {
    match format {
        TargetFormat::Rgba32Float => Tolerance::new(
            "f32-target",
            F32_TARGET_MAX_ABS,
            "f32 shader arithmetic + WGSL builtin accuracy (pow ≤ 6.6e-5 at n = 200); lavapipe measured ≤ 2.1e-5",
        ),
        TargetFormat::Rgba16Float => Tolerance::new(
            "f16-target",
            F16_TARGET_MAX_ABS,
            "one f16 step in [0.5, 1) (2^-11, llvmpipe truncates) + f32 arithmetic ≤ 1e-4",
        ),
    }
}

/// The tolerance against a committed golden: [`tolerance_for`] plus the golden's own quantization to
/// 16-bit codes, at most half a code (1 / 131070).
pub fn golden_tolerance(format: TargetFormat) -> Tolerance {
    let base = tolerance_for(format);
    Tolerance::new(
        format!("{}+unorm16", base.name),
        base.max_abs + 0.5 / 65535.0 + f32::EPSILON,
        format!("{}; plus half a 16-bit code for the golden PNG's quantization", base.why),
    )
}
