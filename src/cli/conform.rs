//! `conform`: the project's (or given) shaders over the catalog on every adapter.

use std::process::ExitCode;
use std::time::Instant;

use anyhow::Result;
use scene::ShadingModel;

use super::render::{models, read_shader};
use super::{filter_note, ConformArgs};

pub(crate) fn conform(args: ConformArgs) -> Result<ExitCode> {
    let adapters = gpu::adapters();
    if adapters.is_empty() {
        println!("no GPU adapter found{}: nothing to conform", filter_note());
        return Ok(ExitCode::FAILURE);
    }
    let ConformArgs { scenes, golden, gouraud, phong, model, json, artifacts, flip, timeout } = args;
    // Without --golden, the working directory's `golden/` (a checkout's), else no goldens at all.
    let golden = golden.or_else(|| Some(std::path::PathBuf::from("golden")).filter(|g| g.is_dir()));
    if golden.is_none() {
        println!("no golden/ folder here and no --golden: renders are held to the CPU reference only");
    }
    let (golden_dir, artifacts) = (golden.as_deref(), artifacts.as_path());
    if !(timeout.is_finite() && timeout > 0.0) {
        anyhow::bail!("--timeout must be a positive number of seconds, not {timeout}");
    }
    // Found before the run, not after it: an unwritable --json, an artifacts folder that is not ours.
    if let Some(path) = json.as_deref() {
        framebuffer::check_writable(path)?;
    }
    compare::Artifacts::claim(artifacts)?;
    if let Some(dir) = scenes.as_deref() {
        for skipped in scene::catalog_with_skipped(dir)?.skipped {
            println!("skipped {}: {}", skipped.path.display(), skipped.reason);
        }
    }
    let model: Option<ShadingModel> = model.map(Into::into);
    let perceptual = if flip { grade::Perceptual::Always } else { grade::Perceptual::OnFailure };
    // The project's GLSL ES model answers run beside the WGSL ones (not when shaders were given).
    let glsl = if gouraud.is_none() && phong.is_none() { glsl_answers()? } else { Vec::new() };
    let mut shaders = grade::ShaderPair::project();
    if let Some(p) = gouraud {
        shaders.gouraud = read_shader(&p)?;
        shaders.specialise = false;
    }
    if let Some(p) = phong {
        shaders.phong = read_shader(&p)?;
        shaders.specialise = false;
    }
    let cases: Vec<golden::Case> = match scenes.as_deref() {
        Some(d) => golden::catalog_cases(d)?,
        None => golden::builtin_cases()?,
    }
    .into_iter()
    .filter(|c| models(model).contains(&c.model))
    .collect();
    // Each adapter's device once; one that cannot be opened still gets a row (an error) per case.
    let devices: Vec<(gpu::AdapterDescription, Result<std::sync::Arc<gpu::Gpu>, String>)> = adapters
        .iter()
        .map(|a| {
            let device = gpu::Gpu::open(a).map_err(|e| e.to_string());
            if let Ok(g) = &device {
                g.set_draw_timeout(std::time::Duration::from_secs_f64(timeout));
            }
            (a.clone(), device)
        })
        .collect();
    let started = Instant::now();
    let mut report = grade::Report::default();
    // One case at a time, on every adapter: peak memory is one scene's renders, whatever the catalog.
    for case in cases {
        let expected = grade::Expected::prepare(vec![case], golden_dir)?;
        let through: Vec<&grade::ShaderPair> = std::iter::once(&shaders)
            .chain(glsl.iter().filter(|(p, _)| p.expresses(&expected[0].case.frame).is_ok()).map(|(_, s)| s))
            .collect();
        for pair in through {
            for (adapter, device) in &devices {
                match device {
                    Ok(g) => report.results.extend(grade::conform(&expected, g, pair, Some(artifacts), perceptual)),
                    Err(e) => report.results.extend(grade::unopened(&expected, &adapter.to_string(), e)),
                }
            }
        }
    }
    println!("{} cases in {:.2} s", report.results.len(), started.elapsed().as_secs_f64());
    print!("{}", report.table());
    if let Some(path) = json.as_deref() {
        let text = serde_json::to_string_pretty(&report)?;
        framebuffer::write_atomic(path, text.as_bytes())?;
        println!("wrote {}", path.display());
    }
    Ok(if report.passed() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}

/// The GLSL ES model answers of each profile, translated into the contract's WGSL.
fn glsl_answers() -> Result<Vec<(glsl::Profile, grade::ShaderPair)>> {
    [glsl::Profile::Book, glsl::Profile::Lights]
        .into_iter()
        .map(|p| Ok((p, grade::ShaderPair::glsl(p).map_err(anyhow::Error::msg)?)))
        .collect()
}
