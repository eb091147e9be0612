//! What the root tests share: the repository, the binary, and the adapters (the skip rule is
//! `testkit::present`'s).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository's root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `path` inside the repository, as a string for an argument list.
pub fn repo(path: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path).display().to_string()
}

/// The `shadecheck` binary under test, with `LC_ALL=C` (the assertions read English) and the tests'
/// own cache folder ([`cache_dir`]).
pub fn command() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_shadecheck"));
    command.env("LC_ALL", "C").env("SHADECHECK_CACHE_DIR", cache_dir());
    command
}

/// Where the binary under test keeps its cache: inside `target/`, never the user's home. Every test
/// sharing it exercises the cache both ways, since whichever runs first fills it.
pub fn cache_dir() -> PathBuf {
    root().join("target").join("shadecheck").join("test-cache")
}

/// `shadecheck ARGS…` run to completion.
pub fn shadecheck(args: &[&str]) -> Output {
    command().args(args).output().expect("the binary runs")
}

/// stdout then stderr.
pub fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

/// The adapters to test on, or `None` when there is none (after `testkit::present`'s line, or its
/// panic under `SHADECHECK_REQUIRE_GPU=1`).
pub fn adapters() -> Option<Vec<gpu::AdapterDescription>> {
    let list = gpu::adapters();
    testkit::present(testkit::Need::Gpu, !list.is_empty(), "no wgpu adapter found").then_some(list)
}

/// Whether there is an adapter to run the GPU part of a test on (see [`adapters`]).
pub fn have_gpu() -> bool {
    adapters().is_some()
}

/// The Phong model answer made slow but legal: per fragment, 1,000 iterations (within the lint's
/// `LOOP_ITERATION_BUDGET`) of 64 dependent `sin`s, ~64,000 in all, which keeps a software rasterizer
/// on one scene for far longer than any time limit a test sets, so the limit, not the lint, stops it.
pub fn slow_phong() -> String {
    let lit = "    return vec4<f32>(shade(in.eye_position, normalize(in.normal)), 1.0);  // lighting per fragment";
    assert!(shaders::PHONG_WGSL.contains(lit), "shaders/phong.wgsl changed: update slow_phong");
    const { assert!(1000 <= shaders::LOOP_ITERATION_BUDGET, "the slow loop must stay within the lint's budget") };
    let step = "c = sin(c) + 1e-7; ".repeat(64);
    shaders::PHONG_WGSL.replace(
        lit,
        &format!(
            "    var c = in.eye_position.x;\n    for (var i = 0u; i < 1000u; i++) {{ {step}}}\n    return vec4<f32>(shade(in.eye_position, normalize(in.normal)) + c * 1e-9, 1.0);"
        ),
    )
}

/// `graded` as JSON without the fields named `keys`, at any depth: what may differ between two
/// gradings of one file (`seconds`; in a class also `student`, `file`, `images`).
pub fn json_without(graded: &grade::Graded, keys: &[&str]) -> serde_json::Value {
    fn strip(v: &mut serde_json::Value, keys: &[&str]) {
        match v {
            serde_json::Value::Object(map) => {
                for key in keys {
                    map.remove(*key);
                }
                map.values_mut().for_each(|v| strip(v, keys));
            }
            serde_json::Value::Array(list) => list.iter_mut().for_each(|v| strip(v, keys)),
            _ => {}
        }
    }
    let mut v = serde_json::to_value(graded).expect("a Graded serializes");
    strip(&mut v, keys);
    v
}
