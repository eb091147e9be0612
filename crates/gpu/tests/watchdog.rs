//! The draw time limit: a draw that runs past it returns `GpuError::Timeout`, not before the limit (on the GL
//! backend too, where the submission itself blocks until the draw ends), the device then refuses to
//! draw (`GpuError::Busy`) instead of queueing behind the runaway draw, and draws again once
//! that draw has ended. The slow draw is calibrated to about 3 s on each adapter, so the test costs
//! seconds, not minutes. On every adapter present; its own test binary, because it makes the shared
//! device busy for a while.
//!
//! Without an adapter the test prints why it was skipped and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use std::time::{Duration, Instant};

use gpu::{Gpu, GpuError, DRAW_TIMEOUT};
use scene::{Frame, Light, Lighting, Material, MeshData, Transforms, Uniforms};
use shadecheck_gpu as gpu;

const IDENTITY: [[f32; 4]; 4] =
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// How long the runaway draw is made to take, and the limit it is held to.
const RUNAWAY: Duration = Duration::from_secs(3);
const LIMIT: Duration = Duration::from_millis(500);

/// A `side`×`side` frame covered by one triangle; `material.shininess` is the slow shader's work (loop
/// iterations per fragment), read at run time so no compiler can fold the loop away.
fn frame(side: u32, work: f32) -> Frame {
    // Depth 0.5 in clip space (the projection is the identity), counter-clockwise.
    let positions = vec![[-1.0, -1.0, 0.5], [3.0, -1.0, 0.5], [-1.0, 3.0, 0.5]];
    let mesh = MeshData { normals: vec![[0.0, 0.0, 1.0]; 3], positions, indices: vec![0, 1, 2], convex: false };
    let light =
        Light { position: [0.0, 0.0, 1.0, 0.0], diffuse: [0.5; 3], specular: [0.0; 3], attenuation: [1.0, 0.0, 0.0] };
    let uniforms = Uniforms {
        transforms: Transforms {
            model_view: IDENTITY,
            projection: IDENTITY,
            normal_matrix: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        },
        lighting: Lighting { ambient: [0.2; 3], count: 1, lights: [light; 4] },
        material: Material { ambient: [0.5; 3], diffuse: [0.5; 3], specular: [0.0; 3], shininess: work },
    };
    Frame { width: side, height: side, mesh, uniforms }
}

/// `sin`s per loop iteration, written out: llvmpipe and lavapipe stop any loop after 65535 iterations
/// in all, so the work of one iteration must be large.
const SINS_PER_ITERATION: usize = 64;

/// The Phong model answer whose fragment shader loops `material.shininess` times (at most the lint's
/// `LOOP_ITERATION_BUDGET`, so the lint lets it through), and returns the iterations it ran / 65536 in
/// green (a driver that cuts loops short shows there).
fn slow_shader() -> String {
    let body = "    return vec4<f32>(shade(in.eye_position, normalize(in.normal)), 1.0);  // lighting per fragment";
    assert_eq!(shaders::PHONG_WGSL.matches(body).count(), 1);
    let sins = "        x = sin(x) * 0.999 + 0.5;\n".repeat(SINS_PER_ITERATION);
    shaders::PHONG_WGSL.replace(
        body,
        &format!(
            "    var x = in.eye_position.x;\n    var count = 0.0;\n    let n = min(u32(material.shininess), {budget}u);\n    \
             for (var i = 0u; i < n; i++) {{\n{sins}        count += 1.0;\n    }}\n    \
             return vec4<f32>(x, count / 65536.0, 0.0, 1.0);",
            budget = shaders::LOOP_ITERATION_BUDGET
        ),
    )
}

fn timed(gpu: &Gpu, source: &str, side: u32, work: f32) -> (Duration, Result<gpu::GpuRender, GpuError>) {
    let t = Instant::now();
    let result = gpu.render(&frame(side, work), source, "slow.wgsl", None);
    (t.elapsed(), result)
}

/// A frame side and a work that take about [`RUNAWAY`] on this adapter: more iterations where the
/// driver runs them all, more fragments where it cuts loops short.
fn calibrate(gpu: &Gpu, slow: &str) -> Result<(u32, f32), String> {
    let (mut side, mut work) = (8u32, 16.0f32);
    loop {
        let (took, result) = timed(gpu, slow, side, work);
        let render = result.map_err(|e| format!("calibration at {side}², {work}: {e}"))?;
        let ran = render.image.get(0, side - 1)[1] * 65536.0;
        let cut_short = ran < 0.9 * work;
        if took >= Duration::from_millis(200) {
            // Iterations up to what the shader runs at most, fragments for the rest of the factor.
            let scale = RUNAWAY.as_secs_f64() / took.as_secs_f64();
            let iterations = (f64::from(work) * scale).min(if cut_short { f64::from(work) } else { DRIVER_LOOP_CUT });
            let more_fragments = f64::from(work) * scale / iterations;
            let side = ((f64::from(side) * more_fragments.sqrt()).ceil() as u32).min(MAX_SIDE);
            return Ok((side, iterations as f32));
        }
        if cut_short || work >= 1e9 {
            if side >= MAX_SIDE {
                return Err(format!("no draw of {side}² fragments × {work} iterations takes 200 ms"));
            }
            side *= 2;
        } else {
            work *= 2.0;
        }
    }
}

/// The largest frame side the calibration uses.
const MAX_SIDE: u32 = 2048;

/// The loop iterations the slow shader runs at most: llvmpipe and lavapipe cut a loop short after
/// 65535, and the lint allows no more than `LOOP_ITERATION_BUDGET` in the first place.
const DRIVER_LOOP_CUT: f64 = shaders::LOOP_ITERATION_BUDGET as f64;

fn check(gpu: &Gpu) -> Result<(), String> {
    let name = gpu.adapter().to_string();
    let slow = slow_shader();
    timed(gpu, &slow, 8, 1.0).1.map_err(|e| format!("warm-up: {e}"))?;
    let (side, runaway_work) = calibrate(gpu, &slow)?;
    println!("[{name}] the runaway draw: {side}x{side} fragments, {runaway_work:.0} iterations of {SINS_PER_ITERATION} sin each");

    gpu.set_draw_timeout(LIMIT);
    assert_eq!(gpu.draw_timeout(), LIMIT);
    let started = Instant::now();
    let (took, result) = timed(gpu, &slow, side, runaway_work);
    match result {
        // The error is the watchdog's: the draw itself would take ~RUNAWAY. How soon after LIMIT it fires
        // depends on the machine's load, so only the lower bound is asserted (benches time the rest).
        Err(GpuError::Timeout { seconds: 1, .. }) if took >= LIMIT => {
            println!("[{name}] the runaway draw timed out after {:.2} s", took.as_secs_f64())
        }
        Err(e) => return Err(format!("after {:.2} s: expected a timeout at {LIMIT:?}, got: {e}", took.as_secs_f64())),
        Ok(_) => return Err(format!("the runaway draw finished in {:.2} s, within {LIMIT:?}", took.as_secs_f64())),
    }
    // Busy, with the shader to blame, rather than queued behind the runaway draw.
    let t = Instant::now();
    match gpu.render(&frame(8, 1.0), shaders::PHONG_WGSL, shaders::PHONG_PATH, None) {
        Err(e @ GpuError::Busy { .. }) if e.to_string().contains("slow.wgsl") => {
            println!("[{name}] the next draw fails at once:\n{e}")
        }
        other => return Err(format!("the next draw gave {:?} after {:?}", other.map(|r| r.format), t.elapsed())),
    }
    // Usable again once the runaway draw has ended.
    while let Err(e) = gpu.check_usable() {
        if started.elapsed() > RUNAWAY * 10 {
            return Err(format!("still unusable {:.0} s later: {e}", started.elapsed().as_secs_f64()));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    println!("[{name}] usable again {:.2} s after the runaway draw started", started.elapsed().as_secs_f64());
    gpu.set_draw_timeout(DRAW_TIMEOUT);
    let (_, result) = timed(gpu, &slow, 8, 1.0);
    result.map(|_| ()).map_err(|e| format!("drawing after the runaway draw ended: {e}"))
}

#[test]
fn a_draw_over_its_time_limit_times_out_and_the_device_recovers_on_every_adapter() {
    let adapters = gpu::adapters();
    if !testkit::present(testkit::Need::Gpu, !adapters.is_empty(), "no wgpu adapter found") {
        return;
    }
    let mut failures = Vec::new();
    for adapter in &adapters {
        let result = Gpu::open(adapter).map_err(|e| e.to_string()).and_then(|gpu| check(&gpu));
        if let Err(e) = result {
            println!("FAIL [{adapter}] {e}");
            failures.push(format!("[{adapter}] {e}"));
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
