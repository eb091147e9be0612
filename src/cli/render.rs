//! `render`: one scene or the whole catalog, with the CPU reference or on a GPU adapter.

use grade::Exit;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use scene::{Scene, ShadingModel};

use super::first_gpu;

/// A shader the user hands `conform` or `render --gpu`, read and checked as a student's submission is
/// before any pipeline is built: a regular file within the size limit, valid WGSL, the lint (loops with
/// a bound, private memory, overrides with a value) and the contract. `Err(Exit::Rejected)` once its
/// problems are printed, each at its line: a shader that would hang or crash a GPU never reaches one.
pub(crate) fn read_shader(path: &Path, model: ShadingModel) -> Result<std::result::Result<(String, String), Exit>> {
    let lang = grade::Lang::from_env();
    let problems = match intake::read_submission(path, intake::DEFAULT_MAX_BYTES, model.name(), lang) {
        Ok(file) => match intake::check(&file.file, &file.source, lang) {
            Ok(_) => return Ok(Ok((file.file, file.source))),
            Err(problems) => problems,
        },
        Err(problem) => vec![*problem],
    };
    for problem in &problems {
        eprintln!("{}", report::printable(&problem.message.text));
        if let Some(detail) = &problem.detail {
            eprintln!("{}", report::printable(detail));
        }
    }
    Ok(Err(Exit::Rejected))
}

/// The wall-clock bound of `render --gpu --shader`: one scene, where a correct shader takes well under
/// a second (three times the sandbox's per-submission limit).
const RENDER_SHADER_WALL: std::time::Duration = std::time::Duration::from_secs(30);

pub(crate) fn render_one(
    scene_path: &Path,
    model: ShadingModel,
    on_gpu: bool,
    shader: Option<&Path>,
    out: &Path,
) -> Result<Exit> {
    // A shader of the user's renders in a child under a student submission's limits.
    if on_gpu && shader.is_some() {
        if let Some(outcome) = super::supervised::supervised(RENDER_SHADER_WALL) {
            return outcome;
        }
    }
    // A path that cannot be written, or names an input, is found before anything is read or rendered.
    let mut inputs = vec![scene_path];
    inputs.extend(shader);
    files::check_outputs(&inputs, &[("--out", out)])?;
    files::check_writable(out)?;
    let frame = Scene::load(scene_path)?.frame()?;
    let started = Instant::now();
    let image = if on_gpu {
        let gpu = first_gpu()?;
        let (path, source) = match shader {
            Some(p) => match read_shader(p, model)? {
                Ok(shader) => shader,
                Err(rejected) => return Ok(rejected),
            },
            None => {
                let (p, s) = shaders::model_answer(model);
                (p.to_string(), s.to_string())
            }
        };
        let render = gpu.render(&frame, &source, &path, Some(frame.specialisation()))?;
        println!(
            "rendered {} ({model}) with {path} on {} into {}",
            scene_path.display(),
            render.adapter,
            render.format
        );
        render.image
    } else {
        let render = reference::render(&frame, &reference::Options::new(model))
            .with_context(|| format!("{}: the CPU reference cannot render it", scene_path.display()))?;
        println!(
            "rendered {} ({model}) with the CPU reference: {} triangles drawn, {} pixels covered, {} exempt",
            scene_path.display(),
            render.stats.front,
            render.stats.pixels,
            render.mask.count()
        );
        render.image
    };
    framebuffer::write_rgba16_png(out, &image)?;
    println!("wrote {} ({:.1} ms)", out.display(), started.elapsed().as_secs_f64() * 1e3);
    Ok(Exit::Passed)
}

pub(crate) fn models(only: Option<ShadingModel>) -> Vec<ShadingModel> {
    only.map_or(ShadingModel::ALL.to_vec(), |m| vec![m])
}

/// Renders the catalog into `out_dir`, all or nothing: every scene is loaded and resolved, every output
/// path checked, and every image rendered and encoded before the first file is written, so a scene that
/// fails leaves no partial set behind.
pub(crate) fn render_all(
    scenes_dir: Option<&Path>,
    model: Option<ShadingModel>,
    on_gpu: bool,
    out_dir: &Path,
) -> Result<Exit> {
    let cases: Vec<golden::Case> = match scenes_dir {
        Some(d) => golden::catalog_cases(d)?,
        None => golden::builtin_cases()?,
    }
    .into_iter()
    .filter(|c| models(model).contains(&c.model))
    .collect();
    // A folder of someone else's files (`--out-dir ~`) is refused before any work; it is claimed (marked
    // as the project's) only once every render succeeded, so a failure still writes nothing.
    files::check_claimable(out_dir, compare::Artifacts::MARKER)?;
    let outs: Vec<PathBuf> = cases.iter().map(|case| out_dir.join(format!("{}.png", case.stem()))).collect();
    for out in &outs {
        files::check_writable(out)?;
    }
    let gpu = if on_gpu { Some(first_gpu()?) } else { None };
    match &gpu {
        Some(g) => println!("rendering {} cases on {} ({})", cases.len(), g.adapter(), g.format()),
        None => println!("rendering {} cases with the CPU reference", cases.len()),
    }
    let started = Instant::now();
    let mut encoded = Vec::with_capacity(cases.len());
    for (case, out) in cases.iter().zip(&outs) {
        let t = Instant::now();
        let image: Result<framebuffer::Image> = match &gpu {
            Some(g) => {
                let (path, source) = shaders::model_answer(case.model);
                g.render(&case.frame, source, path, Some(case.frame.specialisation()))
                    .map(|r| r.image)
                    .map_err(Into::into)
            }
            None => reference::render(&case.frame, &reference::Options::new(case.model))
                .map(|r| r.image)
                .map_err(Into::into),
        };
        let image = image.with_context(|| {
            format!("{} ({}): cannot render it, so nothing was written", case.scene_path.display(), case.model)
        })?;
        // Only the encoded PNG is held until every case has rendered: a fraction of the float image.
        encoded.push(framebuffer::encode_rgba16_png(out, &image)?);
        println!("  {:<34} {:>7.1} ms", case.stem(), t.elapsed().as_secs_f64() * 1e3);
    }
    compare::Artifacts::claim(out_dir)?;
    for (out, png) in outs.iter().zip(&encoded) {
        files::write_atomic(out, png)?;
    }
    println!("{} renders in {:.2} s into {}", cases.len(), started.elapsed().as_secs_f64(), out_dir.display());
    Ok(Exit::Passed)
}
