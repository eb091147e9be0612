//! The benchmarks page's section on the scene-needs analysis: each skip, where it applies, and what it
//! saves on the CPU and on each adapter.

use std::fmt::Write;

use crate::Measurement;

/// Appends the section to `w` (nothing when the report has no skip timings).
pub(crate) fn section(w: &mut String, report: &Measurement) {
    if report.skips.is_empty() {
        return;
    }
    let _ = writeln!(w, "## Skipping what a scene doesn't need\n");
    let _ = writeln!(
        w,
        "`scene::Specialisation` says, per frame, which work it needs: no light → no normals (no K·n, no \
         normalization); no specular colour → no reflection vector and no pow; no attenuated positional light → \
         no distance and no attenuation; a convex generated mesh (sphere, cube, plane), back faces culled → no \
         depth buffer; a rigid model-view → K = M₃ instead of an inverse. The CPU reference and the project's \
         shaders (pipeline constants and pipeline state) specialise from it; a student's shader is never \
         specialised, since the skips assume a shader that follows the contract. Equivalence is tested: \
         bit-identical images, masks and alternatives on the CPU, over the catalog in both precisions and over \
         generated scenes (`crates/reference/tests/it/specialisation.rs`), and the same pixels within tolerance on \
         every adapter (`tests/it/specialisation_gpu.rs`). K = M₃ rounds to the inverse's f32s up to the sign of \
         zero entries, and 1 ulp apart in 1 of 2000 random rigid frames; no catalog render changes.\n"
    );
    let _ = writeln!(
        w,
        "Each row: the catalog scenes the skip applies to, rendered with every skip they allow and again with \
         that one undone — both models, the medians of {} runs of each, taken in alternation after one untimed run of each, summed over the scenes; GPU \
         pipelines warm, upload and readback included. *all*: every skip against none, on the scenes with any. \
         The GPU has no `no-inverse` row: K arrives as a uniform, and no shader inverts anything.\n",
        report.skip_repeats
    );
    let _ = writeln!(w, "| skip | scenes | side | with the skip (ms) | undone (ms) | speed-up |");
    let _ = writeln!(w, "|---|---:|---|---:|---:|---:|");
    for m in &report.skips {
        for (i, side) in m.sides.iter().enumerate() {
            let (name, count) = if i == 0 {
                (format!("`{}`", m.skip), m.scenes.len().to_string())
            } else {
                (String::new(), String::new())
            };
            let _ = writeln!(
                w,
                "| {name} | {count} | {} | {:.3} | {:.3} | {:.2}× |",
                side.side,
                side.with_skip * 1e3,
                side.without_skip * 1e3,
                side.speedup()
            );
        }
    }
    let _ = writeln!(w, "\nWhere each applies:\n");
    for m in &report.skips {
        let scenes = if m.scenes.is_empty() { "no catalog scene".to_string() } else { m.scenes.join(", ") };
        let _ = writeln!(w, "- `{}`: {scenes}", m.skip);
    }
    let _ = writeln!(w);
}
