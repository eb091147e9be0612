//! GPU smoke test: on every adapter present, the reference shaders draw an ambient-only triangle with
//! exactly C_a * I_a, leave the background cleared, cull a back face, reuse their pipelines, and a
//! broken shader comes back as an error value. Every line printed and every failure names the adapter.
//!
//! Without an adapter the test prints why it was skipped and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use std::time::Instant;

use gpu::{AdapterDescription, Gpu, GpuError, TargetFormat};
use scene::{Frame, Light, Lighting, Material, MeshData, Specialisation, Transforms, Uniforms};
use shadecheck_gpu as gpu;

const IDENTITY: [[f32; 4]; 4] =
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// Orthographic: clip = (x, y, -z, 1), so eye-space z in [-1, 0] maps to depth [0, 1].
const ORTHOGRAPHIC: [[f32; 4]; 4] =
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// The front triangle's corners in NDC (y up): a right angle at (-0.9, -0.9), counter-clockwise.
const FRONT: [[f32; 3]; 3] = [[-0.9, -0.9, -0.5], [0.9, -0.9, -0.5], [-0.9, 0.9, -0.5]];

/// C_a and I_a: chosen so that their products are not round numbers (they exercise every mantissa bit).
const MATERIAL_AMBIENT: [f32; 3] = [0.3, 0.7, 0.11];
const AMBIENT_LIGHT: [f32; 3] = [0.9, 0.5, 0.33];

/// Pixels whose centre is within this many pixels of an edge are not checked: a conforming rasterizer
/// may decide them either way. Two pixels is far more than any snapping rule moves an edge.
const EDGE_MARGIN_PX: f32 = 2.0;

/// f32 target: the shader computes C_a * I_a with one f32 multiplication, as this test does; a GPU may
/// evaluate it fused or in another order, which stays within a few ulps of 1.0 (≈1e-7 each).
const F32_TOLERANCE: f32 = 1e-6;

fn decoy_light() -> Light {
    // Slots beyond `count` hold lights a conforming shader never reads: bright, so reading one shows.
    Light { position: [0.0, 0.0, 1.0, 1.0], diffuse: [1.0; 3], specular: [1.0; 3], attenuation: [1.0, 0.0, 0.0] }
}

fn ambient_frame(width: u32, height: u32) -> Frame {
    // A back-facing (clockwise) triangle in the upper-right corner: it must be culled.
    let back = [[0.2, 0.2, -0.5], [0.2, 0.9, -0.5], [0.9, 0.2, -0.5]];
    let positions: Vec<[f32; 3]> = FRONT.iter().chain(back.iter()).copied().collect();
    let mesh = MeshData {
        normals: vec![[0.0, 0.0, 1.0]; positions.len()],
        positions,
        indices: (0..6).collect(),
        convex: false,
    };
    let identity3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let uniforms = Uniforms {
        transforms: Transforms { model_view: IDENTITY, projection: ORTHOGRAPHIC, normal_matrix: identity3 },
        lighting: Lighting { ambient: AMBIENT_LIGHT, count: 0, lights: [decoy_light(); 4] },
        material: Material { ambient: MATERIAL_AMBIENT, diffuse: [0.5; 3], specular: [0.5; 3], shininess: 8.0 },
    };
    Frame { width, height, mesh, uniforms }
}

/// Whether the pixel centre (x, y) is inside the front triangle (`Some(true)`), outside (`Some(false)`),
/// or too close to an edge to tell (`None`).
fn coverage(x: u32, y: u32, width: u32, height: u32) -> Option<bool> {
    let (sx, sy) = (width as f32 / 2.0, height as f32 / 2.0); // pixels per NDC unit
    let nx = (x as f32 + 0.5) / sx - 1.0;
    let ny = 1.0 - (y as f32 + 0.5) / sy;
    // Signed distances in pixels (positive inside) to the edges x = -0.9, y = -0.9 and x + y = 0.
    let diagonal = -(nx + ny) / (1.0 / (sx * sx) + 1.0 / (sy * sy)).sqrt();
    let d = [(nx + 0.9) * sx, (ny + 0.9) * sy, diagonal];
    if d.iter().all(|&d| d > EDGE_MARGIN_PX) {
        Some(true)
    } else if d.iter().any(|&d| d < -EDGE_MARGIN_PX) {
        Some(false)
    } else {
        None
    }
}

/// What the covered pixels must hold: C_a * I_a, alpha 1.
fn expected_colour() -> [f32; 4] {
    let c: [f32; 3] = std::array::from_fn(|i| MATERIAL_AMBIENT[i] * AMBIENT_LIGHT[i]);
    [c[0], c[1], c[2], 1.0]
}

/// The tolerance for one channel of value `v` stored in `format`.
fn tolerance(format: TargetFormat, v: f32) -> f32 {
    match format {
        TargetFormat::Rgba32Float => F32_TOLERANCE,
        // f16: the conversion from the shader's f32 may add up to one ulp of `v` (2^-10 relative).
        TargetFormat::Rgba16Float => F32_TOLERANCE + v.abs() * format.relative_precision(),
    }
}

struct Report<'a> {
    adapter: &'a AdapterDescription,
    failures: Vec<String>,
}

impl Report<'_> {
    fn say(&self, line: impl std::fmt::Display) {
        println!("[{}] {line}", self.adapter);
    }
    fn fail(&mut self, line: impl std::fmt::Display) {
        let line = format!("[{}] {line}", self.adapter);
        println!("FAIL {line}");
        self.failures.push(line);
    }
}

/// Checks one render of the ambient frame; returns false (after reporting) on any wrong pixel.
fn check_ambient_image(report: &mut Report, what: &str, render: &gpu::GpuRender) {
    let image = &render.image;
    let want = expected_colour();
    let (mut inside, mut outside, mut bad) = (0, 0, 0);
    for y in 0..image.height {
        for x in 0..image.width {
            let got = image.get(x, y);
            let ok = match coverage(x, y, image.width, image.height) {
                Some(true) => {
                    inside += 1;
                    (0..4).all(|i| (got[i] - want[i]).abs() <= tolerance(render.format, want[i]))
                }
                Some(false) => {
                    outside += 1;
                    got == [0.0; 4]
                }
                None => true,
            };
            if !ok {
                bad += 1;
                if bad <= 5 {
                    let expect = if coverage(x, y, image.width, image.height) == Some(true) { want } else { [0.0; 4] };
                    report.fail(format!(
                        "{what}: pixel ({x}, {y}): expected {expect:?}, actual {got:?} ({})",
                        render.format
                    ));
                }
            }
        }
    }
    if bad == 0 {
        report.say(format!(
            "{what}: {inside} covered pixels = C_a*I_a, {outside} uncovered = (0,0,0,0) [{}]",
            render.format
        ));
    } else {
        report.fail(format!("{what}: {bad} wrong pixels of {inside} covered and {outside} uncovered"));
    }
}

fn smoke(report: &mut Report) {
    let t = Instant::now();
    let gpu = match Gpu::open(report.adapter) {
        Ok(gpu) => gpu,
        Err(e) => return report.fail(format!("could not open: {e}")),
    };
    report.say(format!("device created in {:.1} ms, colour target {}", ms(t), gpu.format()));

    let frame = ambient_frame(64, 48);
    for (path, source) in [(shaders::GOURAUD_PATH, shaders::GOURAUD_WGSL), (shaders::PHONG_PATH, shaders::PHONG_WGSL)] {
        for spec in [None, Some(frame.specialisation()), Some(Specialisation::FULL)] {
            match gpu.render(&frame, source, path, spec) {
                Ok(render) => check_ambient_image(report, &format!("{path} specialisation {spec:?}"), &render),
                Err(e) => report.fail(format!("{path} specialisation {spec:?}: {e}")),
            }
        }
    }

    // The cache: the same shader, specialisation and format again builds nothing new.
    let before = gpu.pipelines_created();
    let again = gpu.render(&frame, shaders::PHONG_WGSL, shaders::PHONG_PATH, Some(frame.specialisation()));
    if let Err(e) = again {
        report.fail(format!("cached render: {e}"));
    }
    match gpu.pipelines_created() - before {
        0 => report.say(format!("pipeline cache: a repeated render created no pipeline ({before} in all)")),
        n => report.fail(format!("pipeline cache: a repeated render created {n} new pipelines")),
    }

    // Timings for a 256x256 frame: the first draw of a new pipeline, then a warm draw.
    let big = ambient_frame(256, 256);
    let spec = Some(Specialisation { light_count: 1, specular: false, attenuation: false, ..Specialisation::FULL });
    let t = Instant::now();
    let first = gpu.render(&big, shaders::PHONG_WGSL, shaders::PHONG_PATH, spec);
    let first_ms = ms(t);
    let t = Instant::now();
    let warm = gpu.render(&big, shaders::PHONG_WGSL, shaders::PHONG_PATH, spec);
    let warm_ms = ms(t);
    match (first, warm) {
        (Ok(_), Ok(render)) => {
            check_ambient_image(report, "256x256 warm", &render);
            report.say(format!("256x256: first draw (new pipeline) {first_ms:.1} ms, warm draw {warm_ms:.1} ms"));
        }
        (Err(e), _) | (_, Err(e)) => report.fail(format!("256x256: {e}")),
    }

    // Broken shaders come back as error values, never panics.
    let syntax = "@vertex fn vs_main( -> @builtin(position) vec4<f32> { return vec4<f32>(0.0); }";
    match gpu.render(&frame, syntax, "broken.wgsl", None) {
        Err(GpuError::Shader(e)) if e.to_string().contains("broken.wgsl:1:") => {
            report.say(format!("a syntax error is a shader error with its location:\n{e}"))
        }
        other => report.fail(format!("a syntax error gave {:?}", other.map(|r| r.format))),
    }
    let extra_binding = shaders::PHONG_WGSL.replace(
        "@group(0) @binding(2) var<uniform> material: Material;",
        "@group(0) @binding(2) var<uniform> material: Material;\n@group(0) @binding(3) var<uniform> extra: vec4<f32>;",
    )
    .replace("return vec4<f32>(shade(", "return extra + vec4<f32>(shade(");
    match gpu.render(&frame, &extra_binding, "extra_binding.wgsl", None) {
        // Refused before any pipeline is built, in the contract's words (no wgpu text first).
        Err(e @ GpuError::Contract { .. }) => {
            let text = e.to_string();
            if text.contains("@binding(3)") && !text.contains("Validation Error") {
                report
                    .say(format!("a shader outside the contract's bindings is refused by the contract check:\n{text}"));
            } else {
                report.fail(format!("the contract error does not name @binding(3), or quotes wgpu:\n{text}"));
            }
        }
        other => report.fail(format!("an extra binding gave {:?}", other.map(|r| r.format))),
    }
    check_specialisation_is_invisible(report, &gpu);

    // The device still works after the errors.
    match gpu.render(&frame, shaders::GOURAUD_WGSL, shaders::GOURAUD_PATH, None) {
        Ok(render) => check_ambient_image(report, "after errors", &render),
        Err(e) => report.fail(format!("after errors: {e}")),
    }
}

/// A lit frame: a directional light with a specular term and an unattenuated positional light.
fn lit_frame(material_specular: [f32; 3]) -> Frame {
    let mut frame = ambient_frame(64, 48);
    let lighting = &mut frame.uniforms.lighting;
    lighting.count = 2;
    lighting.lights[0] = Light {
        position: [0.3, -0.2, -1.0, 0.0],
        diffuse: [0.8, 0.7, 0.6],
        specular: [1.0; 3],
        attenuation: [0.5, 2.0, 3.0],
    };
    lighting.lights[1] = Light {
        position: [0.5, 0.5, 1.0, 1.0],
        diffuse: [0.2, 0.3, 0.4],
        specular: [0.5; 3],
        attenuation: [1.0, 0.0, 0.0],
    };
    frame.uniforms.material.specular = material_specular;
    frame
}

/// A specialised pipeline computes the same colour equation as the full shader, but the compiler may
/// fuse or reorder the arithmetic differently once the constants are folded: a few f32 ulps of the
/// colour (values ≤ 2 here), far below any comparison tolerance.
const SPECIALISED_TOLERANCE: f32 = 1e-5;

fn check_specialisation_is_invisible(report: &mut Report, gpu: &Gpu) {
    for material_specular in [[0.4, 0.5, 0.6], [0.0; 3]] {
        let frame = lit_frame(material_specular);
        let spec = frame.specialisation();
        for (path, source) in
            [(shaders::GOURAUD_PATH, shaders::GOURAUD_WGSL), (shaders::PHONG_PATH, shaders::PHONG_WGSL)]
        {
            let (full, special) =
                match (gpu.render(&frame, source, path, None), gpu.render(&frame, source, path, Some(spec))) {
                    (Ok(a), Ok(b)) => (a.image, b.image),
                    (Err(e), _) | (_, Err(e)) => return report.fail(format!("{path} lit: {e}")),
                };
            let worst = full
                .pixels
                .iter()
                .zip(&special.pixels)
                .flat_map(|(a, b)| (0..4).map(move |i| (a[i] - b[i]).abs()))
                .fold(0.0, f32::max);
            let lit = full.pixels.iter().filter(|p| p[3] == 1.0 && p[0] > expected_colour()[0] + 0.01).count();
            if worst <= SPECIALISED_TOLERANCE && lit > 0 {
                report.say(format!(
                    "{path} {spec:?}: specialised = full shader (max difference {worst:e}, {lit} lit pixels)"
                ));
            } else {
                report.fail(format!("{path} {spec:?}: specialised differs from full by {worst:e} (tolerance {SPECIALISED_TOLERANCE:e}), {lit} lit pixels"));
            }
        }
    }
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

#[test]
fn reference_shaders_render_ambient_on_every_adapter() {
    let _devices = crate::devices();
    let adapters = gpu::adapters();
    if !testkit::present(testkit::Need::Gpu, !adapters.is_empty(), "no wgpu adapter found") {
        return;
    }
    let mut failures = Vec::new();
    for adapter in &adapters {
        let mut report = Report { adapter, failures: Vec::new() };
        report.say(format!("adapter #{}: device type {}", adapter.index, adapter.device_type));
        smoke(&mut report);
        failures.extend(report.failures);
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
