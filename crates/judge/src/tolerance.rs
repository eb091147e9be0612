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

/// Largest per-channel |canvas − reference| accepted for a WebGL page's canvas (8-bit codes / 255),
/// drawn by Chromium's SwiftShader and compared with the reference of the same draws clamped and
/// rounded as a canvas stores them: what `page-canvas` is held to.
///
/// What bounds it: both sides are rounded to 8-bit codes, so a value within f32 noise of a code's
/// boundary rounds apart by one code (1/255); SwiftShader's shading arithmetic is f32 and its
/// interpolation of varyings differs from the reference's perspective-correct f64 by far less than a
/// code away from edges (which the canvas check exempts and holds to their neighbours' colours).
/// Measured on Chromium 156's SwiftShader with antialiasing off: over the catalog's 10 scenes the
/// book interface draws, in both shading models, written as pages of the scenes' own buffers and
/// uniforms (`cargo run --release -- measure --canvas --out docs`, docs/canvas-tolerance.md), at most
/// 0.54 codes; the smooth example pages (`tests/it/pages.rs` prints each figure) 0.5; the faceted one
/// (`normals-not-merged`: flat facets whose creases fall within a code of a pixel centre) 1.5; a shader
/// mistake (Blinn's half vector) 92. 2 codes sits above the first three and far below the last.
pub const CANVAS_SWIFTSHADER_MAX_ABS: f32 = 2.0 / 255.0;

/// The tolerance a page's canvas is held to ([`CANVAS_SWIFTSHADER_MAX_ABS`]).
pub fn canvas_tolerance() -> Tolerance {
    Tolerance::new(
        "canvas-swiftshader",
        CANVAS_SWIFTSHADER_MAX_ABS,
        "both sides rounded to 8-bit codes (one code apart at a boundary) + SwiftShader's f32 shading",
    )
}
