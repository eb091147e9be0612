//! `grade`: a student's submission (or a folder of them) judged over the catalog, with hints, reports
//! and course-platform formats. Parsing and printing only: the work is in `grade::grader`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::{bail, Result};
use grade::grader::{self, GradeOptions, Isolation, Limits, Rubric, SceneSource};
use grade::{Graded, Lang};

use super::Model;

/// A course platform's result format.
#[derive(Clone, Copy, clap::ValueEnum)]
pub(crate) enum Format {
    /// Gradescope autograder results.json.
    Gradescope,
    /// PrairieLearn external grading results.
    Prairielearn,
    /// GitHub Classroom autograding (version 1).
    GithubClassroom,
    /// JUnit XML (CodeGrade, CI systems).
    Junit,
}

fn formatted(format: Format, graded: &[Graded]) -> String {
    match (format, graded) {
        (Format::Junit, all) => report::junit(all),
        (Format::Gradescope, [one]) => report::gradescope(one),
        (Format::Prairielearn, [one]) => report::prairielearn(one),
        (Format::GithubClassroom, [one]) => report::github_classroom(one),
        // One submission per document: a class is a JSON array of them.
        (f, all) => {
            let each: Vec<String> = all.iter().map(|g| formatted(f, std::slice::from_ref(g))).collect();
            format!("[\n{}\n]\n", each.join(",\n"))
        }
    }
}

#[derive(clap::Args)]
pub(crate) struct GradeArgs {
    /// The submission: a .wgsl file, or a folder with one file or one folder per student.
    pub(crate) path: PathBuf,
    /// The shading model the submission must implement (omitted: the report says which it matches).
    #[arg(long, value_enum)]
    pub(crate) expect: Option<Model>,
    /// Render on the adapter whose name contains this (default: the first, Vulkan preferred).
    #[arg(long)]
    pub(crate) adapter: Option<String>,
    /// Grade on every adapter present, one after the other (the exit code is the worst).
    #[arg(long, conflicts_with = "adapter")]
    pub(crate) all_adapters: bool,
    /// Wall-clock limit for one submission (parse, validate and every scene), in seconds.
    #[arg(long, default_value_t = 10.0)]
    pub(crate) timeout: f64,
    /// Address-space limit of the worker that renders one submission, in MiB.
    #[arg(long, default_value_t = 8192)]
    pub(crate) memory_mb: u64,
    /// Largest submission file accepted, in bytes.
    #[arg(long, default_value_t = grader::DEFAULT_MAX_BYTES)]
    pub(crate) max_bytes: u64,
    /// The scene catalog (default: the catalog built into the binary).
    #[arg(long)]
    pub(crate) scenes: Option<PathBuf>,
    /// Only these scenes (repeatable).
    #[arg(long = "scene")]
    pub(crate) only: Vec<String>,
    /// Only the quick subset of the built-in catalog (docs/quick-scenes.txt: every known mistake is still
    /// caught with margin on one of them), for self-checks and CI; grading uses the whole catalog.
    #[arg(long, conflicts_with_all = ["only", "scenes"])]
    pub(crate) quick: bool,
    /// Points per scene and model (TOML; see docs/GRADING.md).
    #[arg(long)]
    pub(crate) rubric: Option<PathBuf>,
    /// Write the result as JSON (the project's versioned schema, docs/GRADING.md).
    #[arg(long)]
    pub(crate) json: Option<PathBuf>,
    /// Where failing scenes leave their reference / submission / diff images.
    #[arg(long, default_value = "target/shadecheck/grade")]
    pub(crate) artifacts: PathBuf,
    /// The language of every message to the student: `en` or `pt-BR` (default: from LC_ALL / LANG).
    #[arg(long)]
    pub(crate) lang: Option<String>,
    /// Do not look for the mistake a failing submission shows.
    #[arg(long)]
    pub(crate) no_hints: bool,
    /// Print this course-platform format on stdout (or into --out) instead of the text.
    #[arg(long, value_enum)]
    pub(crate) format: Option<Format>,
    /// With --format: write it into this file instead of stdout.
    #[arg(long, requires = "format")]
    pub(crate) out: Option<PathBuf>,
    /// Write an HTML report (reference, submission and diff of every scene) into this folder; for a
    /// class folder, the gradebook, the class page and every student's report (default: `grades`).
    #[arg(long)]
    pub(crate) report: Option<PathBuf>,
    /// A class folder: how many submissions to grade at once (default: the core count + 1).
    #[arg(long)]
    pub(crate) jobs: Option<usize>,
    /// A class folder: grade only the deterministic slice I of N (e.g. 2/4); join them with `merge`.
    #[arg(long)]
    pub(crate) shard: Option<grader::batch::Shard>,
    /// Grade in this process, without the sandbox (trusted shaders only).
    #[arg(long, hide = true)]
    pub(crate) in_process: bool,
}

fn lang(asked: Option<&str>) -> Result<Lang> {
    if let Some(tag) = asked {
        return Lang::parse(tag).ok_or_else(|| {
            let known: Vec<&str> = Lang::ALL.iter().map(|l| l.tag()).collect();
            anyhow::anyhow!("--lang {tag}: no translation; the languages are {}", known.join(", "))
        });
    }
    Ok(["LC_ALL", "LC_MESSAGES", "LANG"]
        .iter()
        .filter_map(|v| std::env::var(v).ok())
        .find(|v| !v.is_empty())
        .and_then(|v| Lang::parse(&v))
        .unwrap_or_default())
}

fn options(args: &GradeArgs) -> Result<GradeOptions> {
    if !(args.timeout.is_finite() && args.timeout > 0.0) {
        bail!("--timeout must be a positive number of seconds, not {}", args.timeout);
    }
    let exe = std::env::current_exe()?;
    let rubric = match &args.rubric {
        Some(path) => Rubric::load(path).map_err(anyhow::Error::msg)?,
        None => Rubric::default(),
    };
    let limits = Limits { wall: Duration::from_secs_f64(args.timeout), memory_bytes: args.memory_mb << 20 };
    Ok(GradeOptions {
        expect: args.expect.map(|m| scene::ShadingModel::from(m).name().to_string()),
        scenes: args.scenes.clone().map_or(SceneSource::Builtin, SceneSource::Dir),
        only_scenes: if args.quick { grade::quick::scenes() } else { args.only.clone() },
        adapter: args.adapter.clone(),
        images: Some(args.artifacts.clone()),
        all_images: false,
        max_images: None,
        cache: None,
        rubric,
        hints: !args.no_hints,
        lang: lang(args.lang.as_deref())?,
        max_bytes: args.max_bytes,
        isolation: if args.in_process { Isolation::InProcess } else { Isolation::Worker { exe, limits } },
    })
}

pub(crate) fn grade(args: GradeArgs) -> Result<ExitCode> {
    if let Some(json) = &args.json {
        framebuffer::check_writable(json)?;
    }
    if args.path.is_dir() {
        return grade_class(args);
    }
    let mut options = options(&args)?;
    if let Some(dir) = &args.report {
        report::claim_report_dir(dir)?;
        options.images = Some(dir.join("images"));
        options.all_images = true;
    }
    // `ana/phong.wgsl` is Ana's: a file named after its model takes its folder's name.
    let stem = args.path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let folder = args.path.parent().and_then(|p| p.file_name()).map(|n| n.to_string_lossy().into_owned());
    let student = match folder {
        Some(f) if scene::ShadingModel::from_name(&stem).is_some() && !f.is_empty() => f,
        _ => stem,
    };
    if args.all_adapters {
        return grade_on_every_adapter(&args, options, &student);
    }
    let graded = grader::grade_file(&args.path, &student, &options);
    match args.format {
        Some(format) => emit(&formatted(format, std::slice::from_ref(&graded)), args.out.as_deref())?,
        None => print!("{}", terminal(&graded)),
    }
    if let Some(path) = &args.json {
        framebuffer::write_atomic(path, serde_json::to_string_pretty(&graded)?.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(dir) = &args.report {
        let page = report::write_html_report(&graded, dir)?;
        eprintln!("wrote {}", page.display());
    }
    Ok(ExitCode::from(graded.status.exit_code()))
}

/// `--all-adapters`: the submission graded on each adapter in turn.
fn grade_on_every_adapter(args: &GradeArgs, options: GradeOptions, student: &str) -> Result<ExitCode> {
    if let Some(dir) = grader::sandbox::runtime_dir() {
        // Before the first wgpu instance of this process, which lists the GL backend too.
        std::env::set_var("XDG_RUNTIME_DIR", dir);
    }
    let adapters = gpu::adapters();
    if adapters.is_empty() {
        bail!("no GPU adapter found; on Debian, `apt-get install mesa-vulkan-drivers` provides Vulkan lavapipe");
    }
    let all: Vec<Graded> = adapters
        .iter()
        .map(|a| {
            grader::grade_file(&args.path, student, &GradeOptions { adapter: Some(a.to_string()), ..options.clone() })
        })
        .collect();
    match args.format {
        Some(format) => emit(&formatted(format, &all), args.out.as_deref())?,
        None => all.iter().for_each(|g| print!("{}", terminal(g))),
    }
    if let Some(path) = &args.json {
        framebuffer::write_atomic(path, serde_json::to_string_pretty(&all)?.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    Ok(ExitCode::from(all.iter().map(|g| g.status.exit_code()).max().unwrap_or(3)))
}

/// Prints `text` on stdout, or writes it to `out` atomically.
fn emit(text: &str, out: Option<&std::path::Path>) -> Result<()> {
    match out {
        Some(path) => {
            framebuffer::write_atomic(path, text.as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        None => print!("{text}"),
    }
    Ok(())
}

/// How many failing scenes of each submission in a class get images (the worst first): writing and
/// embedding them is most of a failing submission's time (~35 ms a scene).
const CLASS_IMAGES: usize = 4;

/// A class folder: every submission, in parallel, into a gradebook.
fn grade_class(args: GradeArgs) -> Result<ExitCode> {
    // A class's pages show the images of each student's worst failures; every scene's numbers.
    let out = args.report.clone().unwrap_or_else(|| PathBuf::from("grades"));
    let options = GradeOptions { max_images: Some(CLASS_IMAGES), cache: Some(out.join(".cache")), ..options(&args)? };
    report::claim_report_dir(&out)?;
    let entries = grader::batch::shard(grader::batch::discover(&args.path).map_err(anyhow::Error::msg)?, args.shard);
    if entries.is_empty() {
        bail!("{}: no submission found (a .wgsl file or a folder per student)", args.path.display());
    }
    // One more worker than cores: each spends part of its time starting up and waiting on readbacks
    // (`cargo bench --bench grade` on 2 cores, a class of 50: 16.0 s with 2 jobs, 14.2 s with 3).
    let jobs = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()) + 1);
    let images = out.join("images");
    let images_for = |e: &grader::batch::Entry| {
        let model = e.expect.clone().unwrap_or_else(|| "any".into());
        Some(images.join(report::sanitise_name(&format!("{}-{model}", e.student))))
    };
    let bar = progress_bar(entries.len());
    let progress = |done: usize, total: usize, g: &Graded| match &bar {
        Some(bar) => {
            bar.set_position(done as u64);
            bar.set_message(format!("{} {}", g.student, g.status.code()));
        }
        None => println!("[{done}/{total}] {} ({}): {} — {}", g.student, g.file, g.status.code(), g.summary.text),
    };
    let graded = grader::batch::grade_all(&entries, &options, jobs, &images_for, &progress);
    // The mistakes' renders are only worth keeping for one batch (they are ~1 MB each).
    if let Some(cache) = &options.cache {
        let _ = std::fs::remove_dir_all(cache);
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let book = report::write_gradebook(&graded, &out)?;
    if let Some(format) = args.format {
        emit(&formatted(format, &graded), args.out.as_deref())?;
    }
    if let Some(path) = &args.json {
        framebuffer::write_atomic(path, serde_json::to_string_pretty(&graded)?.as_bytes())?;
    }
    let passed = graded.iter().filter(|g| g.status == grade::Status::Passed).count();
    let tool_errors = graded.iter().filter(|g| g.status == grade::Status::ToolError).count();
    eprintln!(
        "{passed} of {} submissions pass; wrote {}, {} and {}",
        graded.len(),
        book.csv.display(),
        book.json.display(),
        book.index.display()
    );
    // A class is graded when every row is: failing students are not the tool's failure.
    Ok(ExitCode::from(if tool_errors > 0 { 3 } else { 0 }))
}

fn progress_bar(total: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(total as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}") {
        bar.set_style(style);
    }
    Some(bar)
}

/// `merge`: joins the gradebooks of shards into one.
pub(crate) fn merge(out: &std::path::Path, shards: &[PathBuf]) -> Result<ExitCode> {
    let graded = report::merge_gradebooks(shards)?;
    let book = report::write_gradebook(&graded, out)?;
    println!(
        "{} submissions from {} shards; wrote {} and {}",
        graded.len(),
        shards.len(),
        book.csv.display(),
        book.index.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The terminal text: problems with their source lines, one line per scene, the verdict, the hint —
/// every word in the report's language.
fn terminal(g: &Graded) -> String {
    use grade::{Localizer, Message};
    let l = Localizer::get(g.lang);
    let mut out = String::new();
    for p in &g.problems {
        out += &format!("{}\n", p.message.text);
        if let Some(at) = &p.location {
            out += &format!("    {}\n    {}^\n", at.source_line, " ".repeat(at.column.saturating_sub(1) as usize));
        }
    }
    if let Some(a) = &g.adapter {
        let model = g.judged_model.as_deref().unwrap_or("?");
        let line =
            Message::new("term-graded-as").arg("file", g.file.as_str()).arg("model", model).arg("adapter", a.as_str());
        out += &format!("{}\n", l.render(&line));
    }
    if let Some(language) = &g.language {
        out += &format!("  {}\n", language.text);
    }
    for n in &g.notes {
        out += &format!("{}\n", n.message.text);
    }
    let status = |s: &grade::SceneResult| l.render(&Message::new("term-scene-status").arg("status", s.status.code()));
    let width = g
        .scenes
        .iter()
        .map(|s| &s.scene)
        .chain(g.skipped.iter().map(|s| &s.scene))
        .map(|s| s.chars().count())
        .max()
        .unwrap_or(0);
    let status_width = g.scenes.iter().map(|s| status(s).chars().count()).max().unwrap_or(0);
    for s in &g.scenes {
        out += &format!("  {:<width$}  {:<status_width$}  {}\n", s.scene, status(s), s.message.text);
        if let Some(ill) = &s.ill_conditioned {
            let indent = " ".repeat(width + status_width + 6);
            out += &format!("{indent}{}\n", ill.note.text);
            for cause in &ill.causes {
                out += &format!("{indent}  - {}\n", cause.text);
            }
        }
    }
    let skipped = l.render(&Message::new("term-skipped"));
    for s in &g.skipped {
        out += &format!("  {:<width$}  {:<status_width$}  {}\n", s.scene, skipped, s.reason.text);
    }
    let verdict = l.render(&Message::new("term-status").arg("status", g.status.code()));
    out += &format!("{verdict}: {}\n", g.summary.text);
    if let Some(h) = &g.hint {
        let word = l.render(&Message::new("term-hint"));
        let indent = " ".repeat(word.chars().count() + 2);
        out += &format!("{word}: {}\n{indent}{}\n", h.name.text, h.advice.text);
    }
    let images: Vec<&std::path::Path> =
        g.scenes.iter().filter_map(|s| s.images.as_ref()).filter_map(|i| i.diff.parent()).collect();
    if let Some(dir) = images.first() {
        out += &format!("{}\n", l.render(&Message::new("term-images").arg("dir", dir.display().to_string())));
    }
    out += &format!("({:.2} s)\n", g.seconds);
    out
}
