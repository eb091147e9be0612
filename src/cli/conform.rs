//! `conform`: the project's (or given) shaders over the catalog on every adapter.

use std::time::Instant;

use anyhow::Result;
use grade::plan::Plan;
use grade::Exit;
use scene::ShadingModel;

use super::render::{models, read_shader};
use super::{filter_note, ConformArgs};

/// The wall-clock bound of a `conform` run given the user's shaders: every stage, on every adapter.
const CONFORM_SHADER_WALL: std::time::Duration = std::time::Duration::from_secs(120);

pub(crate) fn conform(args: ConformArgs) -> Result<Exit> {
    let ConformArgs { scenes, golden, gouraud, phong, model, reflection, json, artifacts, flip, timeout } = args;
    // At most a day: beyond it the seconds are no longer a time (Duration would overflow).
    if !(timeout.is_finite() && timeout > 0.0 && timeout <= 86_400.0) {
        anyhow::bail!("--timeout must be a number of seconds above 0 and at most 86400, not {timeout}");
    }
    // The user's shaders run in a child under the limits of a student's submission (a whole catalog
    // on every adapter takes ~20 s on 2 cores: two minutes is the run's bound, not a tolerance).
    if gouraud.is_some() || phong.is_some() {
        if let Some(outcome) = super::supervised::supervised(CONFORM_SHADER_WALL) {
            return outcome;
        }
    }
    let adapters = gpu::adapters();
    if adapters.is_empty() {
        anyhow::bail!("no GPU adapter found{}: nothing to conform", filter_note());
    }
    // Without --golden, the working directory's `golden/` (a checkout's), else no goldens at all.
    let golden = golden.or_else(|| Some(std::path::PathBuf::from("golden")).filter(|g| g.is_dir()));
    if golden.is_none() {
        println!("no golden/ folder here and no --golden: renders are held to the CPU reference only");
    }
    let artifacts = artifacts.as_path();
    // Found before the run, not after it: an unwritable --json, an artifacts folder that is not ours.
    if let Some(path) = json.as_deref() {
        files::check_writable(path)?;
    }
    compare::Artifacts::claim(artifacts)?;
    if let Some(dir) = scenes.as_deref() {
        for skipped in scene::catalog_with_skipped(dir)?.skipped {
            println!("skipped {}: {}", skipped.path.display(), skipped.reason);
        }
    }
    let model: Option<ShadingModel> = model.map(Into::into);
    let cases: Vec<golden::Case> = match scenes.as_deref() {
        Some(d) => golden::catalog_cases(d)?,
        None => golden::builtin_cases()?,
    }
    .into_iter()
    .filter(|c| models(model).contains(&c.model))
    .collect();
    let mut plan = Plan::project_in(cases, golden, reflection.into()).map_err(anyhow::Error::msg)?;
    plan.artifacts = Some(artifacts.to_path_buf());
    plan.perceptual = if flip { grade::FlipPolicy::Always } else { grade::FlipPolicy::OnFailure };
    plan.draw_timeout = std::time::Duration::from_secs_f64(timeout);
    // The project's GLSL ES model answers run beside the WGSL ones, not when shaders were given.
    if gouraud.is_some() || phong.is_some() {
        plan.glsl.clear();
        plan.shaders.specialise = false;
    }
    for (given, model) in [(&gouraud, ShadingModel::Gouraud), (&phong, ShadingModel::Phong)] {
        let Some(path) = given else { continue };
        let shader = match read_shader(path, model)? {
            Ok(shader) => shader,
            Err(rejected) => return Ok(rejected),
        };
        match model {
            ShadingModel::Gouraud => plan.shaders.gouraud = shader,
            ShadingModel::Phong => plan.shaders.phong = shader,
        }
    }
    let started = Instant::now();
    let report = plan.run(&adapters)?;
    println!("{} cases in {:.2} s", report.results.len(), started.elapsed().as_secs_f64());
    print!("{}", report.table());
    if let Some(path) = json.as_deref() {
        let text = serde_json::to_string_pretty(&report)?;
        files::write_atomic(path, text.as_bytes())?;
        println!("wrote {}", path.display());
    }
    Ok(if report.passed() { Exit::Passed } else { Exit::Failed })
}
