//! The command line: one subcommand per job, each a few calls into the libraries (one file each).

mod bless;
mod cache;
mod conform;
mod grade;
mod measure;
mod platform;
mod render;
mod supervised;

use ::grade::Exit;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::{Parser, Subcommand, ValueEnum};
use scene::ShadingModel;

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
pub(crate) enum Model {
    Gouraud,
    Phong,
}

/// The reflection model on the command line: which terms the colour equation sums.
#[derive(Clone, Copy, ValueEnum, Default)]
pub(crate) enum Reflection {
    /// Ambient + Lambert diffuse, no specular.
    Lambert,
    /// Ambient + diffuse + Phong's specular: the contract's equation.
    #[default]
    Phong,
    /// Ambient + diffuse + Blinn's half-vector specular.
    BlinnPhong,
}

impl From<Reflection> for scene::ReflectionModel {
    fn from(r: Reflection) -> Self {
        match r {
            Reflection::Lambert => scene::ReflectionModel::Lambert,
            Reflection::Phong => scene::ReflectionModel::Phong,
            Reflection::BlinnPhong => scene::ReflectionModel::BlinnPhong,
        }
    }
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
pub(crate) struct ConformArgs {
    /// The scene catalog: every *.toml in it, with both models (default: the catalog built into the binary).
    #[arg(long)]
    pub(crate) scenes: Option<PathBuf>,
    /// The goldens each render is also held to (default: `golden/` of the working directory, if there is one).
    #[arg(long)]
    pub(crate) golden: Option<PathBuf>,
    /// The Gouraud shader to judge (default: shaders/gouraud.wgsl).
    #[arg(long)]
    pub(crate) gouraud: Option<PathBuf>,
    /// The Phong shader to judge (default: shaders/phong.wgsl).
    #[arg(long)]
    pub(crate) phong: Option<PathBuf>,
    /// Only the given shading model.
    #[arg(long, value_enum)]
    pub(crate) model: Option<Model>,
    /// The reflection model the shaders implement and are judged in (the goldens hold `phong`, so
    /// another is held to the live CPU reference only).
    #[arg(long, value_enum, default_value = "phong")]
    pub(crate) reflection: Reflection,
    /// Also write the results as JSON to this file.
    #[arg(long)]
    pub(crate) json: Option<PathBuf>,
    /// Where failures leave their expected/actual/diff images (a folder of shadecheck's own).
    #[arg(long, default_value = "target/shadecheck/conform")]
    pub(crate) artifacts: PathBuf,
    /// Compute the FLIP perceptual score for every case, not only for failures (~0.25 s per case).
    #[arg(long)]
    pub(crate) flip: bool,
    /// How long one draw may take, in seconds, before its case is an error (the run goes on).
    #[arg(long, default_value_t = 20.0)]
    pub(crate) timeout: f64,
}

/// `shadecheck assignment …`.
#[derive(Subcommand)]
enum AssignmentCommand {
    /// Write a commented assignment file from a preset (omit --preset to list them).
    Init {
        /// `wgsl-phong`, `wgsl-gouraud`, `book-lambert`, `book-point` or `webgl-fundamentals`.
        #[arg(long)]
        preset: Option<String>,
        /// The file to write (refused if it exists); omitted: stdout.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Read an assignment file and say what it grades, or the first thing wrong in it (exit 3).
    Check {
        /// The assignment file.
        file: PathBuf,
    },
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
        /// The catalog directory for --all (default: the catalog built into the binary).
        #[arg(long)]
        scenes: Option<PathBuf>,
    },
    /// Regenerate the golden images that are not current (rewrites only what changed, atomically).
    Bless {
        /// The scene catalog: every *.toml in it, with both models (run bless from the repository's root).
        #[arg(long, default_value = "scenes")]
        scenes: PathBuf,
        /// The golden directory (PNGs, masks, manifest.toml).
        #[arg(long, default_value = "golden")]
        golden: PathBuf,
        /// Only report what is not current; write nothing (implied when CI is set).
        #[arg(long)]
        check: bool,
        /// Also remove the goldens of scenes not in --scenes (without it they are listed and kept).
        #[arg(long)]
        prune: bool,
    },
    /// Run the project's shaders (or --gouraud/--phong) over the catalog on every adapter and judge them.
    Conform(ConformArgs),
    /// Grade a student's shader (or a folder of them) over the catalog: verdicts, hints, reports.
    Grade(Box<grade::GradeArgs>),
    /// Print a student template (or the contract) on stdout: `template phong > my_phong.wgsl`.
    Template {
        /// `phong`, `gouraud`, `contract`, or `glsl-contract` (the GLSL ES interfaces, in the WebGL
        /// Beginner's Guide's names).
        which: String,
        /// `en` or `pt-BR` (the templates' comments and TODOs).
        #[arg(long, default_value = "en")]
        lang: String,
    },
    /// Measure time against error (image size × tessellation × model × f32/f64 reference × adapter), the
    /// mutation matrix and the quick subset; write docs/benchmarks.md and its plot.
    Measure(measure::MeasureArgs),
    /// Write an assignment file to start from: `assignment init --preset book-lambert --out lab3.toml`
    /// (`grade --assignment lab3.toml` then grades by it).
    #[command(subcommand)]
    Assignment(AssignmentCommand),
    /// Join the gradebooks of `grade DIR --shard I/N` runs into one folder.
    Merge {
        /// The folder to write the joined gradebook, class page and reports into.
        #[arg(long)]
        out: PathBuf,
        /// The shards' report folders (or their gradebook.json files).
        #[arg(required = true)]
        shards: Vec<PathBuf>,
    },
    /// Grade the one submission a course platform put in its folder and write the platform's result
    /// there (what a kit's scripts run): gradescope, prairielearn, moodle-vpl or classroom50.
    Autograde(platform::AutogradeArgs),
    /// Write everything to upload to a course platform for one assignment: Gradescope's
    /// autograder.zip, PrairieLearn's grader image and question, Moodle VPL's scripts, Classroom 50's
    /// autograder; each with a README.
    Kit(platform::KitArgs),
    /// The grader's cache of what does not depend on the submission: `dir`, `info`, `clear`, `warm`.
    #[command(subcommand)]
    Cache(cache::CacheCommand),
    /// The sandboxed worker `grade` starts for each submission (reads a job on stdin).
    #[command(name = "__grade-worker", hide = true)]
    GradeWorker {
        /// Grade one job after another, one JSON line each, until the input ends (a class's worker).
        #[arg(long = "many")]
        many: bool,
    },
    /// List the adapters wgpu sees (after WGPU_BACKEND / WGPU_ADAPTER_NAME filtering).
    Adapters,
}

pub fn run(args: Args) -> Result<Exit> {
    match args.command {
        Command::Render { scene, all, model, gpu, shader, out, out_dir, scenes } => {
            if all {
                render::render_all(scenes.as_deref(), model.map(Into::into), gpu, &out_dir)
            } else {
                let Some(scene) = scene else {
                    bail!("name a scene file (e.g. scenes/directional.toml), or pass --all")
                };
                let out = out.unwrap_or_else(|| PathBuf::from(format!("{}.png", file_stem(&scene))));
                render::render_one(&scene, model.map_or(ShadingModel::Phong, Into::into), gpu, shader.as_deref(), &out)
            }
        }
        Command::Bless { scenes, golden, check, prune } => bless::bless(&scenes, &golden, check, prune),
        Command::Conform(args) => conform::conform(args),
        Command::Grade(args) => grade::grade(*args),
        Command::Measure(args) => measure::measure(args),
        Command::Merge { out, shards } => grade::merge(&out, &shards),
        Command::Assignment(command) => assignment(command),
        Command::Template { which, lang } => {
            if which == "contract" {
                print!("{}", shaders::CONTRACT_WGSL);
                return Ok(Exit::Passed);
            }
            if which == "glsl-contract" {
                print!("{}", glsl::CONTRACT_GLSL);
                return Ok(Exit::Passed);
            }
            let lang = ::grade::Lang::parse(&lang).map(|l| l.tag()).unwrap_or("en");
            match shaders::TEMPLATES.iter().find(|(l, m, _)| *l == lang && m.name() == which) {
                Some((_, _, source)) => print!("{source}"),
                None => bail!("no template `{which}`: choose phong, gouraud, contract or glsl-contract"),
            }
            Ok(Exit::Passed)
        }
        Command::GradeWorker { many } => {
            let (input, output) = (std::io::stdin().lock(), std::io::stdout().lock());
            if many {
                ::grade::grader::pool::serve_many(input, output)?;
            } else {
                ::grade::grader::sandbox::serve(input, output)?;
            }
            Ok(Exit::Passed)
        }
        Command::Cache(command) => cache::run(command),
        Command::Autograde(args) => platform::autograde(args),
        Command::Kit(args) => platform::kit(args),
        Command::Adapters => {
            let list = gpu::adapters();
            if list.is_empty() {
                bail!("no adapter found{}", filter_note());
            }
            for a in list {
                println!("{a} ({})", a.device_type);
            }
            Ok(Exit::Passed)
        }
    }
}

pub(crate) fn file_stem(path: &Path) -> String {
    path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "render".into())
}

pub(crate) fn filter_note() -> String {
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
pub(crate) fn first_gpu() -> Result<std::sync::Arc<gpu::Gpu>> {
    let Some(adapter) = gpu::adapters().into_iter().next() else { bail!("no GPU adapter found{}", filter_note()) };
    Ok(gpu::Gpu::open(&adapter)?)
}

fn assignment(command: AssignmentCommand) -> Result<Exit> {
    use ::grade::assignment::{preset, Assignment, PRESETS};
    match command {
        AssignmentCommand::Init { preset: None, .. } => {
            for (name, what, _) in PRESETS {
                println!("{name:14} {what}");
            }
            Ok(Exit::Passed)
        }
        AssignmentCommand::Init { preset: Some(name), out } => {
            let text = preset(&name).map_err(anyhow::Error::msg)?;
            match out {
                None => print!("{text}"),
                Some(path) => {
                    if path.exists() {
                        bail!("{}: exists; name a new file (an assignment is never overwritten)", path.display());
                    }
                    files::write_atomic(&path, text.as_bytes())?;
                    eprintln!(
                        "wrote {}: edit it, then `shadecheck grade SUBMISSIONS --assignment {}`",
                        path.display(),
                        path.display()
                    );
                }
            }
            Ok(Exit::Passed)
        }
        AssignmentCommand::Check { file } => {
            let a = Assignment::load(&file).map_err(anyhow::Error::msg)?;
            let shading = a.shading.map_or("any (the method the images match)", |m| m.name());
            let interface = a.interface.as_ref().map_or("recognised from each submission", |i| i.name.as_str());
            let scenes = match &a.scenes {
                ::grade::grader::SceneSource::Builtin => "the built-in catalog".to_string(),
                ::grade::grader::SceneSource::Dir(d) => d.display().to_string(),
            };
            println!("{}: {}", file.display(), a.name);
            println!("  shading {shading}, reflection {}, GLSL ES interface {interface}", a.reflection);
            let only = if a.only.is_empty() { String::new() } else { format!(" (only {})", a.only.join(", ")) };
            println!("  scenes: {scenes}{only}; hints {}", if a.hints { "on" } else { "off" });
            Ok(Exit::Passed)
        }
    }
}
