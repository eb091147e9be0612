//! Rendering from a module validated once (`Gpu::render_validated`): a shader that wgpu 30 would refuse
//! for a reason outside the student's control (`@interpolate(perspective)` on one side of the stage
//! interface, WGSL's default on the other: "Input sampling doesn't match") renders exactly as the
//! project's Phong shader; WGSL and naga-IR entry points share the pipeline cache; and a shader that
//! would hang or crash the driver is refused before the driver sees it. On every adapter present.
//!
//! Without an adapter the test prints why it was skipped and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use gpu::{Gpu, GpuError};
use scene::{Frame, Light, Lighting, Material, MeshData, Specialisation, Transforms, Uniforms};
use shadecheck_gpu as gpu;

const IDENTITY: [[f32; 4]; 4] =
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// A perspective projection (45° field of view, near 0.5, far 10): perspective-correct interpolation
/// differs from screen-space interpolation here, so an interpolation mistake would show.
fn perspective() -> [[f32; 4]; 4] {
    let (near, far, f) = (0.5f32, 10.0f32, 1.0 / (22.5f32.to_radians()).tan());
    [
        [f, 0.0, 0.0, 0.0],
        [0.0, f, 0.0, 0.0],
        [0.0, 0.0, far / (near - far), -1.0],
        [0.0, 0.0, near * far / (near - far), 0.0],
    ]
}

/// A quad receding in depth (z from -1.5 to -4), lit by a positional light with a highlight.
fn lit_frame() -> Frame {
    let positions = vec![[-1.0, -1.0, -1.5], [1.0, -1.0, -1.5], [1.0, 1.0, -4.0], [-1.0, 1.0, -4.0]];
    let normals = vec![[0.0, 0.3, 1.0], [0.3, 0.3, 1.0], [0.3, 0.0, 1.0], [0.0, 0.0, 1.0]];
    let mesh = MeshData { positions, normals, indices: vec![0, 1, 2, 0, 2, 3], convex: false };
    let identity3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let unused =
        Light { position: [0.0, 0.0, 1.0, 1.0], diffuse: [1.0; 3], specular: [1.0; 3], attenuation: [1.0, 0.0, 0.0] };
    let mut lights = [unused; 4];
    lights[0] = Light {
        position: [0.5, 0.5, -1.0, 1.0],
        diffuse: [0.8, 0.7, 0.6],
        specular: [1.0; 3],
        attenuation: [1.0, 0.1, 0.05],
    };
    let uniforms = Uniforms {
        transforms: Transforms { model_view: IDENTITY, projection: perspective(), normal_matrix: identity3 },
        lighting: Lighting { ambient: [0.1; 3], count: 1, lights },
        material: Material { ambient: [0.3; 3], diffuse: [0.6, 0.5, 0.4], specular: [0.7; 3], shininess: 16.0 },
    };
    Frame { width: 64, height: 48, mesh, uniforms }
}

/// The Phong model answer with `@interpolate(perspective)` written on the vertex side only: the
/// fragment shader reads the varyings as plain `@location` arguments, which WGSL defines as the same.
fn mismatched_interpolation() -> String {
    let replace = |source: &str, from: &str, to: &str| {
        assert_eq!(source.matches(from).count(), 1, "`{from}` must occur once in phong.wgsl");
        source.replace(from, to)
    };
    let s = replace(
        shaders::PHONG_WGSL,
        "    @location(0) eye_position: vec3<f32>,",
        "    @location(0) @interpolate(perspective) eye_position: vec3<f32>,",
    );
    let s = replace(
        &s,
        "    @location(1) normal: vec3<f32>,        // K",
        "    @location(1) @interpolate(perspective) normal: vec3<f32>,        // K",
    );
    let s = replace(
        &s,
        "fn fs_main(in: Varyings)",
        "fn fs_main(@location(0) eye_position: vec3<f32>, @location(1) normal: vec3<f32>)",
    );
    replace(&s, "shade(in.eye_position, normalize(in.normal))", "shade(eye_position, normalize(normal))")
}

fn check(gpu: &Gpu, failures: &mut Vec<String>) {
    let name = gpu.adapter().to_string();
    let mut fail = |line: String| {
        println!("FAIL [{name}] {line}");
        failures.push(format!("[{name}] {line}"));
    };
    let frame = lit_frame();
    let spec = Some(frame.specialisation());
    let phong = shaders::validate(shaders::PHONG_WGSL, shaders::PHONG_PATH).unwrap();
    let reference = match gpu.render_validated(&frame, &phong, spec) {
        Ok(r) => r.image,
        Err(e) => return fail(format!("phong: {e}")),
    };
    let lit = reference.pixels.iter().filter(|p| p[3] == 1.0).count();
    if lit < 500 {
        return fail(format!("the quad covers only {lit} pixels"));
    }

    let source = mismatched_interpolation();
    let mismatched = shaders::validate(&source, "mismatched.wgsl").unwrap_or_else(|e| panic!("{e}"));
    for (how, result) in [
        ("render_validated", gpu.render_validated(&frame, &mismatched, spec)),
        ("render (WGSL)", gpu.render(&frame, &source, "mismatched.wgsl", spec)),
    ] {
        match result {
            Ok(r) if r.image.pixels == reference.pixels => {
                println!("[{name}] {how}: mismatched interpolation renders bit-identically to phong ({lit} pixels)")
            }
            Ok(r) => {
                let differ = r.image.pixels.iter().zip(&reference.pixels).filter(|(a, b)| a != b).count();
                fail(format!("{how}: mismatched interpolation differs from phong in {differ} pixels"));
            }
            Err(e) => fail(format!("{how}: the mismatched interpolation was refused: {e}")),
        }
    }

    // Both entry points share one cache: the same source and specialisation build nothing new.
    let before = gpu.pipelines_created();
    let again = gpu.render(&frame, shaders::PHONG_WGSL, shaders::PHONG_PATH, spec).map(|r| r.image.pixels);
    match (again, gpu.pipelines_created() - before) {
        (Ok(pixels), 0) if pixels == reference.pixels => println!("[{name}] render after render_validated: cache hit"),
        (Ok(_), n) => fail(format!("render after render_validated created {n} pipelines or drew other pixels")),
        (Err(e), _) => fail(format!("render after render_validated: {e}")),
    }

    // Refused before the driver sees it: a loop that never ends, and an array that crashed lavapipe.
    let forever =
        shaders::PHONG_WGSL.replace("    // Interpolation shortens", "    loop {}\n    // Interpolation shortens");
    let huge = shaders::PHONG_WGSL
        .replace("    let e = normalize(-p);", "    var big: array<f32, 100000000>;\n    let e = normalize(-p);");
    for (what, source, id) in
        [("loop {}", forever, "loop-never-ends"), ("a 400 MB array", huge, "function-memory-too-large")]
    {
        let validated = shaders::validate(&source, "hostile.wgsl").unwrap_or_else(|e| panic!("{e}"));
        match gpu.render_validated(&frame, &validated, spec) {
            Err(e @ GpuError::Refused { .. }) => {
                let GpuError::Refused { problems, .. } = &e else { unreachable!() };
                if problems.iter().any(|p| p.id() == id) && e.to_string().contains("hostile.wgsl:") {
                    println!("[{name}] {what} is refused:\n{e}");
                } else {
                    fail(format!("{what}: refused for another reason: {e}"));
                }
            }
            other => fail(format!("{what}: expected a refusal, got {:?}", other.map(|r| r.format))),
        }
    }

    // The device still draws afterwards.
    match gpu.render_validated(&frame, &phong, None) {
        Ok(r) if r.image.pixels == reference.pixels => {}
        Ok(_) => fail("phong without specialisation differs from phong specialised".into()),
        Err(e) => fail(format!("phong after refusals: {e}")),
    }
    let _ = Specialisation::FULL;
}

#[test]
fn validated_modules_render_and_hostile_ones_are_refused_on_every_adapter() {
    let _devices = crate::devices();
    let adapters = gpu::adapters();
    if !testkit::present(testkit::Need::Gpu, !adapters.is_empty(), "no wgpu adapter found") {
        return;
    }
    let mut failures = Vec::new();
    for adapter in &adapters {
        match Gpu::open(adapter) {
            Ok(gpu) => check(&gpu, &mut failures),
            Err(e) => failures.push(format!("[{adapter}] could not open: {e}")),
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
