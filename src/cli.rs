//! The command line: one subcommand per job, each a few calls into the libraries.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use scene::{Scene, ShadingModel};

/// The repository's own catalog and goldens: the defaults when no directory is given.
const REPO: &str = env!("CARGO_MANIFEST_DIR");

#[derive(Parser)]
#[command(
    name = "shadecheck",
    version,
    about = "Conformance suite for classic lighting shaders (Gouraud, Phong) in WGSL"
)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Model {
    Gouraud,
    Phong,
}

impl From<Model> for ShadingModel {
    fn from(m: Model) -> Self {
        match m {
            Model::Gouraud => ShadingModel::Gouraud,
            Model::Phong => ShadingModel::Phong,
        }
    }
}

#[derive(clap::Args)]
struct ConformArgs {
    /// The scene catalog: every *.toml in it, with both models.
    #[arg(long, default_value_os_t = Path::new(REPO).join("scenes"))]
    scenes: PathBuf,
    /// The goldens each render is also held to.
    #[arg(long, default_value_os_t = Path::new(REPO).join("golden"))]
    golden: PathBuf,
    /// The Gouraud shader to judge (default: shaders/gouraud.wgsl).
    #[arg(long)]
    gouraud: Option<PathBuf>,
    /// The Phong shader to judge (default: shaders/phong.wgsl).
    #[arg(long)]
    phong: Option<PathBuf>,
    /// Only the given shading model.
    #[arg(long, value_enum)]
    model: Option<Model>,
    /// Also write the results as JSON to this file.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Where failures leave their expected/actual/diff images.
    #[arg(long, default_value = "target/shadecheck")]
    artifacts: PathBuf,
    /// Compute the FLIP perceptual score for every case, not only for failures (~0.25 s per case).
    #[arg(long)]
    flip: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Render one scene (or the whole catalog) with the CPU reference, or with `--gpu` on an adapter.
    Render {
        /// The scene file (TOML); omit with --all.
        scene: Option<PathBuf>,
        /// Render every scene of the catalog with both models (or --model) into --out-dir.
        #[arg(long, conflicts_with = "scene")]
        all: bool,
        /// The shading model; default phong (with --all: both).
        #[arg(long, value_enum)]
        model: Option<Model>,
        /// Render on a GPU adapter (WGPU_BACKEND / WGPU_ADAPTER_NAME select it; default: the first listed).
        #[arg(long)]
        gpu: bool,
        /// The WGSL to render with --gpu (default: the project's shader for the model).
        #[arg(long, requires = "gpu")]
        shader: Option<PathBuf>,
        /// The output PNG (16-bit RGBA, linear values) for a single scene.
        #[arg(long, conflicts_with = "all")]
        out: Option<PathBuf>,
        /// The output directory for --all.
        #[arg(long, default_value = "target/shadecheck/renders")]
        out_dir: PathBuf,
        /// The catalog directory for --all.
        #[arg(long, default_value_os_t = Path::new(REPO).join("scenes"))]
        scenes: PathBuf,
    },
    /// Regenerate the golden images that are not current (rewrites only what changed, atomically).
    Bless {
        /// The scene catalog: every *.toml in it, with both models.
        #[arg(long, default_value_os_t = Path::new(REPO).join("scenes"))]
        scenes: PathBuf,
        /// The golden directory (PNGs, masks, manifest.toml).
        #[arg(long, default_value_os_t = Path::new(REPO).join("golden"))]
        golden: PathBuf,
        /// Only report what is not current; write nothing (implied when CI is set).
        #[arg(long)]
        check: bool,
    },
    /// Run the project's shaders (or --gouraud/--phong) over the catalog on every adapter and judge them.
    Conform(ConformArgs),
    /// List the adapters wgpu sees (after WGPU_BACKEND / WGPU_ADAPTER_NAME filtering).
    Adapters,
}

pub fn run(args: Args) -> Result<ExitCode> {
    match args.command {
        Command::Render { scene, all, model, gpu, shader, out, out_dir, scenes } => {
            if all {
                render_all(&scenes, model.map(Into::into), gpu, &out_dir)
            } else {
                let Some(scene) = scene else {
                    bail!("name a scene file (e.g. scenes/directional.toml), or pass --all")
                };
                let out = out.unwrap_or_else(|| PathBuf::from(format!("{}.png", file_stem(&scene))));
                render_one(&scene, model.map_or(ShadingModel::Phong, Into::into), gpu, shader.as_deref(), &out)
            }
        }
        Command::Bless { scenes, golden, check } => bless(&scenes, &golden, check),
        Command::Conform(args) => conform(args),
        Command::Adapters => {
            let list = gpu::adapters();
            if list.is_empty() {
                println!("no adapter found{}", filter_note());
                return Ok(ExitCode::FAILURE);
            }
            for a in list {
                println!("{a} ({})", a.device_type);
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn file_stem(path: &Path) -> String {
    path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "render".into())
}

fn filter_note() -> String {
    let filters: Vec<String> = ["WGPU_BACKEND", "WGPU_ADAPTER_NAME"]
        .iter()
        .filter_map(|v| std::env::var(v).ok().map(|val| format!("{v}={val}")))
        .collect();
    if filters.is_empty() {
        "; on Debian, `apt-get install mesa-vulkan-drivers` provides Vulkan lavapipe".into()
    } else {
        format!(" matching {}", filters.join(", "))
    }
}

/// Opens the first adapter the environment selects.
fn first_gpu() -> Result<std::sync::Arc<gpu::Gpu>> {
    let Some(adapter) = gpu::adapters().into_iter().next() else { bail!("no GPU adapter found{}", filter_note()) };
    Ok(gpu::Gpu::open(&adapter)?)
}

fn read_shader(path: &Path) -> Result<(String, String)> {
    let source =
        std::fs::read_to_string(path).with_context(|| format!("{}: cannot read the shader", path.display()))?;
    Ok((path.display().to_string(), source))
}

fn render_one(
    scene_path: &Path,
    model: ShadingModel,
    on_gpu: bool,
    shader: Option<&Path>,
    out: &Path,
) -> Result<ExitCode> {
    let frame = Scene::load(scene_path)?.frame()?;
    let started = Instant::now();
    let image = if on_gpu {
        let gpu = first_gpu()?;
        let (path, source) = match shader {
            Some(p) => read_shader(p)?,
            None => {
                let (p, s) = shaders::reference(model);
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
        let render = reference::render(&frame, &reference::Options::new(model))?;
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
    Ok(ExitCode::SUCCESS)
}

fn models(only: Option<ShadingModel>) -> Vec<ShadingModel> {
    only.map_or(ShadingModel::ALL.to_vec(), |m| vec![m])
}

fn render_all(scenes_dir: &Path, model: Option<ShadingModel>, on_gpu: bool, out_dir: &Path) -> Result<ExitCode> {
    let cases: Vec<golden::Case> =
        golden::catalog_cases(scenes_dir)?.into_iter().filter(|c| models(model).contains(&c.model)).collect();
    let gpu = if on_gpu { Some(first_gpu()?) } else { None };
    match &gpu {
        Some(g) => println!("rendering {} cases on {} ({})", cases.len(), g.adapter(), g.format()),
        None => println!("rendering {} cases with the CPU reference", cases.len()),
    }
    let started = Instant::now();
    for case in &cases {
        let t = Instant::now();
        let image = match &gpu {
            Some(g) => {
                let (path, source) = shaders::reference(case.model);
                g.render(&case.frame, source, path, Some(case.frame.specialisation()))?.image
            }
            None => reference::render(&case.frame, &reference::Options::new(case.model))?.image,
        };
        let out = out_dir.join(format!("{}.png", case.stem()));
        framebuffer::write_rgba16_png(&out, &image)?;
        println!("  {:<34} {:>7.1} ms  {}", case.stem(), t.elapsed().as_secs_f64() * 1e3, out.display());
    }
    println!("{} renders in {:.2} s", cases.len(), started.elapsed().as_secs_f64());
    Ok(ExitCode::SUCCESS)
}

fn bless(scenes: &Path, golden_dir: &Path, check_only: bool) -> Result<ExitCode> {
    let cases = golden::catalog_cases(scenes)?;
    let policy = if check_only { golden::Policy::CheckOnly } else { golden::Policy::for_bless() };
    if policy == golden::Policy::CheckOnly {
        let problems = golden::check(golden_dir, &cases)?;
        for p in &problems {
            println!("{p}");
        }
        println!("{} of {} goldens current", cases.len() - problems.len().min(cases.len()), cases.len());
        return Ok(if problems.is_empty() { ExitCode::SUCCESS } else { ExitCode::FAILURE });
    }
    let report = golden::bless(golden_dir, &cases, policy)?;
    for (stem, why) in &report.written {
        println!("wrote {stem} (was {why:?})");
    }
    for stem in &report.removed {
        println!("removed orphan {stem}");
    }
    println!(
        "{} written, {} unchanged, {} removed in {}",
        report.written.len(),
        report.unchanged.len(),
        report.removed.len(),
        golden_dir.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn conform(args: ConformArgs) -> Result<ExitCode> {
    let adapters = gpu::adapters();
    if adapters.is_empty() {
        println!("no GPU adapter found{}: nothing to conform", filter_note());
        return Ok(ExitCode::FAILURE);
    }
    let ConformArgs { scenes, golden, gouraud, phong, model, json, artifacts, flip } = args;
    let (scenes, golden_dir, artifacts) = (scenes.as_path(), golden.as_path(), artifacts.as_path());
    let model: Option<ShadingModel> = model.map(Into::into);
    let perceptual = if flip { grade::Perceptual::Always } else { grade::Perceptual::OnFailure };
    let mut shaders = grade::ShaderPair::project();
    if let Some(p) = gouraud {
        shaders.gouraud = read_shader(&p)?;
    }
    if let Some(p) = phong {
        shaders.phong = read_shader(&p)?;
    }
    let cases = golden::catalog_cases(scenes)?.into_iter().filter(|c| models(model).contains(&c.model)).collect();
    let started = Instant::now();
    let expected = grade::Expected::prepare(cases, Some(golden_dir))?;
    println!("reference renders: {} cases in {:.2} s", expected.len(), started.elapsed().as_secs_f64());
    let mut report = grade::Report::default();
    for adapter in &adapters {
        let t = Instant::now();
        match gpu::Gpu::open(adapter) {
            Ok(g) => report.results.extend(grade::conform(&expected, &g, &shaders, artifacts, perceptual)),
            Err(e) => println!("{adapter}: could not open: {e}"),
        }
        println!("{adapter}: {:.2} s", t.elapsed().as_secs_f64());
    }
    print!("{}", report.table());
    if let Some(path) = json.as_deref() {
        let text = serde_json::to_string_pretty(&report)?;
        framebuffer::write_atomic(path, text.as_bytes())?;
        println!("wrote {}", path.display());
    }
    Ok(if report.passed() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}
