//! `grade`: a student's submission (or a folder of them) judged over the catalog, with hints, reports
//! and course-platform formats. Parsing and printing only: the work is in `grade::grader`.

use grade::Exit;
use std::path::PathBuf;
use std::time::Duration;

use anyhow::{bail, Result};
use grade::assignment::Assignment;
use grade::grader::{self, GradeOptions, Isolation, Limits, Rubric, SceneSource};
use grade::{Graded, Lang};
use outcome::PlatformOptions;

use super::Model;

/// A learning platform whose bulk download a class folder is (`platform::roster`).
#[derive(Clone, Copy, clap::ValueEnum)]
pub(crate) enum RosterName {
    /// Moodle's assignment: one folder per student, `Full Name_ID_assignsubmission_file`.
    Moodle,
    /// Canvas: flat files, `sortablename_USERID_ATTACHMENTID_file.wgsl`.
    Canvas,
}

impl From<RosterName> for platform::roster::Roster {
    fn from(r: RosterName) -> Self {
        match r {
            RosterName::Moodle => platform::roster::Roster::Moodle,
            RosterName::Canvas => platform::roster::Roster::Canvas,
        }
    }
}

/// A course platform's result format (`report::Format`).
#[derive(Clone, Copy, clap::ValueEnum)]
pub(crate) enum Format {
    /// Gradescope autograder results.json.
    Gradescope,
    /// PrairieLearn external grading results.
    Prairielearn,
    /// GitHub Classroom autograding (version 1).
    GithubClassroom,
    /// GitHub Classroom's successor, Classroom 50: `result.json` (classroom50/result/v1).
    Classroom50,
    /// JUnit XML (CodeGrade, GitLab, CI systems). Without --out, into $CG_JUNIT_XML_LOCATION when
    /// CodeGrade sets it.
    Junit,
    /// Moodle VPL's evaluation output (`Comment :=>>`, `Grade :=>>`, out of 10).
    MoodleVpl,
}

impl From<Format> for report::Format {
    fn from(f: Format) -> Self {
        match f {
            Format::Gradescope => report::Format::Gradescope,
            Format::Prairielearn => report::Format::Prairielearn,
            Format::GithubClassroom => report::Format::GithubClassroom,
            Format::Classroom50 => report::Format::Classroom50,
            Format::Junit => report::Format::Junit,
            Format::MoodleVpl => report::Format::MoodleVpl,
        }
    }
}

fn formatted(format: Format, graded: &[Graded], platform: &PlatformOptions) -> String {
    report::formatted(format.into(), graded, platform)
}

#[derive(clap::Args)]
pub(crate) struct GradeArgs {
    /// The submission: a .wgsl file, or a folder with one file or one folder per student.
    pub(crate) path: PathBuf,
    /// The assignment, in one file (docs/GRADING.md): shading method, reflection model, GLSL ES
    /// interface, scenes, rubric, language and hints. Not with the options it sets; --lang still
    /// chooses the language of this run.
    #[arg(long, conflicts_with_all = ["expect", "reflection", "interface", "scenes", "only", "rubric", "no_hints"])]
    pub(crate) assignment: Option<PathBuf>,
    /// The shading model the submission must implement (omitted: the report says which it matches).
    #[arg(long, value_enum)]
    pub(crate) expect: Option<Model>,
    /// The reflection model of the assignment, which the submission is judged in: `lambert` (ambient +
    /// diffuse), `phong` (the contract's: + Phong's specular) or `blinn-phong` (+ Blinn's).
    #[arg(long, value_enum, default_value = "phong")]
    pub(crate) reflection: super::Reflection,
    /// The GLSL ES interface of the starter code: a built-in — `book` (one directional light),
    /// `book-point` (one positional light, eye space), `book-point-object` (the same in object
    /// space), `book-object-camera`, `lights`, `webgl-fundamentals`, `three` (interfaces/) — or an
    /// interface file of your own (FILE.toml, docs/INTERFACES.md). Omitted: recognised from each
    /// submission's declarations among the built-ins, except the book's positional light, whose two
    /// spaces declare the same names and which must be named.
    #[arg(long, value_name = "NAME|FILE")]
    pub(crate) interface: Option<String>,
    /// Render on the adapter whose name contains this (default: the first, Vulkan preferred).
    #[arg(long)]
    pub(crate) adapter: Option<String>,
    /// Grade one file on every adapter present, one after the other (the exit code is the worst).
    /// Not with --report (one page per submission) nor a folder.
    #[arg(long, conflicts_with_all = ["adapter", "report"])]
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
    /// Write each failing scene's reference / submission / diff images into this folder (default: no
    /// images, which would be most of a failing submission's time; --report writes them too).
    #[arg(long)]
    pub(crate) artifacts: Option<PathBuf>,
    /// Keep nothing across runs: compute the conditioning estimates and the known mistakes' renders
    /// afresh (default: kept in the cache, see `shadecheck cache`).
    #[arg(long)]
    pub(crate) no_cache: bool,
    /// The language of every message to the student: `en` or `pt-BR` (default: from LC_ALL / LANG).
    #[arg(long)]
    pub(crate) lang: Option<String>,
    /// Do not look for the mistake a failing submission shows.
    #[arg(long)]
    pub(crate) no_hints: bool,
    /// Run every HTML submission as a whole page in Chromium (its normals, normal matrix and shaders
    /// as compiled), not only a page folder's index.html.
    #[arg(long, conflicts_with = "no_browser")]
    pub(crate) page: bool,
    /// Grade an index.html by its `<script type="x-shader/…">` elements alone, without running it.
    #[arg(long)]
    pub(crate) no_browser: bool,
    /// A page's own normals function, as the page calls it (utils.calculateNormals): run on the
    /// catalog's meshes and held to the lecture's rule, as a check of its own.
    #[arg(long, value_name = "NAME")]
    pub(crate) normals_function: Option<String>,
    /// Print this course-platform format on stdout (or into --out) instead of the text.
    #[arg(long, value_enum)]
    pub(crate) format: Option<Format>,
    /// With --format: write it into this file instead of stdout.
    #[arg(long, requires = "format")]
    pub(crate) out: Option<PathBuf>,
    /// Write an HTML report (reference, submission and diff of every scene) into this folder; for a
    /// class folder, the gradebook, the class page and every student's report (default: `grades`, unless
    /// --format or --json is given: then no folder is made).
    #[arg(long)]
    pub(crate) report: Option<PathBuf>,
    /// A class folder: how many submissions to grade at once (default: the core count + 1).
    #[arg(long)]
    pub(crate) jobs: Option<usize>,
    /// A class folder: grade only the deterministic slice I of N (e.g. 2/4); join them with `merge`.
    #[arg(long)]
    pub(crate) shard: Option<grader::batch::Shard>,
    /// A class folder downloaded from Moodle or Canvas: name each student as the platform does
    /// (`Ana Souza_12345_assignsubmission_file` → Ana Souza, participant 12345) and write the CSV that
    /// platform's gradebook imports into the report folder (`moodle-grades.csv`, `canvas-grades.csv`).
    #[arg(long, value_enum)]
    pub(crate) roster: Option<RosterName>,
    /// With --roster: the assignment's maximum grade in that gradebook (grades are the share of points
    /// earned, on this scale).
    #[arg(long, default_value_t = 100.0, requires = "roster")]
    pub(crate) grade_max: f64,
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
    Ok(Lang::from_env())
}

/// The longest `--timeout` accepted: a day. Far beyond any submission, and small enough to be a time.
pub(crate) const MAX_TIMEOUT_S: f64 = 86_400.0;
/// The `--memory-mb` range: measured on lavapipe (docs/benchmarks.md, "What grading costs"), a
/// worker grades a passing and a failing submission, hint included, within 768 MiB of address space;
/// at 640 MiB the hint is lost and at 512 MiB the driver's failures turn into wrong verdicts and a
/// crash blamed on the shader. Above 16 TiB the byte count no longer means anything.
pub(crate) const MEMORY_MB: std::ops::RangeInclusive<u64> = 768..=(1 << 24);
/// The `--max-bytes` range: a shader is a few KB; naga is never given more than
/// `shaders::MAX_SOURCE_BYTES` anyway, and a larger read limit only costs memory.
const MAX_BYTES: std::ops::RangeInclusive<u64> = 1..=(64 << 20);

/// The grading options and the platforms' (the assignment's `[platform]` table, else the defaults).
fn options(args: &GradeArgs) -> Result<(GradeOptions, PlatformOptions)> {
    // Every number is held to its range here, before anything runs: an instructor's slip is the tool's
    // failure (exit 3) with the option and the range, never a panic, a wrapped value or a student's fault.
    if !(args.timeout.is_finite() && args.timeout > 0.0 && args.timeout <= MAX_TIMEOUT_S) {
        bail!("--timeout must be a number of seconds above 0 and at most {MAX_TIMEOUT_S}, not {}", args.timeout);
    }
    if !MEMORY_MB.contains(&args.memory_mb) {
        bail!("--memory-mb must be between {} and {} MiB, not {}", MEMORY_MB.start(), MEMORY_MB.end(), args.memory_mb);
    }
    if let Some(name) = args.normals_function.as_deref().filter(|n| !grader::page::is_function_path(n)) {
        bail!("--normals-function {name:?}: write the function's name as the page calls it, identifiers joined by dots (utils.calculateNormals)");
    }
    if !MAX_BYTES.contains(&args.max_bytes) {
        bail!(
            "--max-bytes must be between {} and {} bytes, not {}",
            MAX_BYTES.start(),
            MAX_BYTES.end(),
            args.max_bytes
        );
    }
    if args.jobs == Some(0) {
        bail!("--jobs must be at least 1");
    }
    let exe = std::env::current_exe()?;
    let rubric = match &args.rubric {
        Some(path) => Rubric::load(path).map_err(anyhow::Error::msg)?,
        None => Rubric::default(),
    };
    let assignment = args.assignment.as_deref().map(Assignment::load).transpose().map_err(anyhow::Error::msg)?;
    let limits = Limits { wall: Duration::from_secs_f64(args.timeout), memory_bytes: args.memory_mb << 20 };
    let reflection = assignment.as_ref().map_or(args.reflection.into(), |a| a.reflection);
    let quick = || grade::quick::scenes_in(reflection);
    let only_scenes = match &assignment {
        Some(a) if args.quick && (a.scenes != SceneSource::Builtin || !a.only.is_empty()) => bail!(
            "--quick grades the built-in catalog's quick subset, but {} names its own scenes: grade without --quick",
            args.assignment.as_deref().unwrap_or(std::path::Path::new("")).display()
        ),
        Some(a) if !args.quick => a.only.clone(),
        _ if args.quick => quick(),
        _ => args.only.clone(),
    };
    let mut options = GradeOptions {
        expect: args.expect.map(Into::into),
        reflection,
        interface: match &args.interface {
            Some(i) => Some(glsl::interface_file::resolve(i).map_err(anyhow::Error::msg)?),
            None => None,
        },
        assignment: None,
        scenes: args.scenes.clone().map_or(SceneSource::Builtin, SceneSource::Dir),
        only_scenes: only_scenes.clone(),
        adapter: args.adapter.clone(),
        images: args.artifacts.clone(),
        all_images: false,
        max_images: None,
        cache: if args.no_cache { None } else { super::cache::this_build(&exe) },
        rubric,
        hints: !args.no_hints,
        lang: lang(args.lang.as_deref())?,
        max_bytes: args.max_bytes,
        isolation: if args.in_process { Isolation::InProcess } else { Isolation::Worker { exe, limits } },
        page: grader::page::PageOptions {
            browser: match (args.page, args.no_browser) {
                (true, _) => grader::page::Browser::Always,
                (_, true) => grader::page::Browser::Never,
                _ => grader::page::Browser::Auto,
            },
            limit: std::time::Duration::from_secs_f64(args.timeout),
            normals_function: args.normals_function.clone(),
            ..Default::default()
        },
    };
    let platform = assignment.as_ref().map(|a| a.platform.clone()).unwrap_or_default();
    if let Some(a) = assignment {
        options = options.with_assignment(a, args.lang.is_some());
        // `--quick` over the assignment's own catalog, as checked above.
        options.only_scenes = only_scenes;
    }
    options.check().map_err(anyhow::Error::msg)?;
    Ok((options, platform))
}

pub(crate) fn grade(args: GradeArgs) -> Result<Exit> {
    // Every output checked before any work: writable, and neither an input nor another output.
    let outputs: Vec<(&str, &std::path::Path)> = [("--json", args.json.as_deref()), ("--out", args.out.as_deref())]
        .into_iter()
        .filter_map(|(o, p)| Some((o, p?)))
        .collect();
    let mut inputs = vec![args.path.as_path()];
    inputs.extend(args.rubric.as_deref());
    inputs.extend(args.assignment.as_deref());
    files::check_outputs(&inputs, &outputs)?;
    for (_, path) in &outputs {
        files::check_writable(path)?;
    }
    // The failure images' folder is found foreign before grading, not after (the verdict would be lost).
    if let (None, Some(artifacts)) = (&args.report, &args.artifacts) {
        files::check_claimable(artifacts, compare::Artifacts::MARKER)?;
    }
    if args.all_adapters && args.path.is_dir() {
        bail!(
            "--all-adapters grades one file on each adapter, not a folder: grade the folder with --adapter NAME, \
             once per adapter, into two report folders"
        );
    }
    if args.all_adapters && args.format.is_some_and(|f| !matches!(f, Format::Junit)) {
        bail!(
            "--all-adapters gives several results for one submission, but a course platform takes one: use \
             --adapter NAME with --format, or --format junit"
        );
    }
    // A page folder (its index.html beside its scripts) is one submission, named after the folder.
    let page_folder = grader::page::is_page_folder(&args.path);
    if args.path.is_dir() && !page_folder {
        if let Some(entries) = grader::batch::student_folder(&args.path) {
            return grade_student_folder(&args, &entries);
        }
        return grade_class(args);
    }
    let path = if page_folder { args.path.join(grader::page::PAGE_ENTRY) } else { args.path.clone() };
    let (mut options, platform) = options(&args)?;
    // Held until the report is published: a second run into the folder is refused, not interleaved,
    // and the report (page and images) is written beside it and switched in whole.
    let staged = args.report.as_deref().map(report::stage_report_dir).transpose()?;
    if let Some(staged) = &staged {
        options.images = Some(staged.path().join("images"));
        options.all_images = true;
    }
    // `ana/phong.wgsl` is Ana's: a file named after its model takes its folder's name.
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let folder = path.parent().and_then(|p| p.file_name()).map(|n| n.to_string_lossy().into_owned());
    let named_by_folder = scene::ShadingModel::from_name(&stem).is_some() || stem == "index";
    let student = match folder {
        Some(f) if named_by_folder && !f.is_empty() => f,
        _ => stem,
    };
    if args.all_adapters {
        return grade_on_every_adapter(&args, options, &student);
    }
    let graded = grader::grade_file(&path, &student, &options);
    // The page embeds the images from the staged folder; every other output names where they will be.
    let page = staged.as_ref().map(|s| report::write_html_report(&graded, s.path())).transpose()?;
    let graded = match &staged {
        Some(staged) => graded.with_image_paths(|p| staged.published_path(p)),
        None => graded,
    };
    match args.format {
        Some(format) => emit(&formatted(format, std::slice::from_ref(&graded), &platform), out(&args).as_deref())?,
        None => print!("{}", report::terminal(&graded)),
    }
    if let Some(path) = &args.json {
        files::write_atomic(path, serde_json::to_string_pretty(&graded)?.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    if let (Some(staged), Some(page)) = (staged, page) {
        let page = staged.published_path(&page);
        staged.publish()?;
        eprintln!("wrote {}", page.display());
    }
    Ok(graded.status.exit())
}

/// One student's folder (`ana/` with `phong.wgsl` and `gouraud.wgsl`): each file graded as that
/// student under the model its name gives, printed like a single file, exiting with the worst status —
/// a failing student is not a graded class. A report folder is written only when `--report` asks.
fn grade_student_folder(args: &GradeArgs, entries: &[grader::batch::Entry]) -> Result<Exit> {
    let (mut options, platform) = options(args)?;
    let staged = args.report.as_deref().map(report::stage_report_dir).transpose()?;
    if staged.is_some() {
        options.all_images = true;
    }
    let images = staged.as_ref().map(|s| s.path().join("images"));
    let ids = report::unique_names(&entries.iter().map(|e| e.student.clone()).collect::<Vec<_>>());
    let models: Vec<String> = entries.iter().map(|e| e.expect.map_or("any", |m| m.name()).to_string()).collect();
    let images_for =
        |k: usize, _: &grader::batch::Entry| images.as_ref().map(|i| i.join(format!("{}-{}", ids[k], models[k])));
    let graded = grader::batch::grade_all(entries, &options, 1, &images_for, &|_, _, _| {});
    let book = staged.as_ref().map(|s| report::write_staged_gradebook(&graded, s)).transpose()?;
    let graded: Vec<Graded> = match &staged {
        Some(s) => graded.into_iter().map(|g| g.with_image_paths(|p| s.published_path(p))).collect(),
        None => graded,
    };
    match args.format {
        Some(format) => emit(&formatted(format, &graded, &platform), out(args).as_deref())?,
        None => graded.iter().for_each(|g| print!("{}", report::terminal(g))),
    }
    if let Some(path) = &args.json {
        files::write_atomic(path, serde_json::to_string_pretty(&graded)?.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    if let (Some(staged), Some(book)) = (staged, book) {
        staged.publish()?;
        eprintln!("wrote {}", book.index.display());
    }
    Ok(Exit::worst(graded.iter().map(|g| g.status.exit())).unwrap_or(Exit::ToolFailed))
}

/// `--all-adapters`: the submission graded on each adapter in turn.
fn grade_on_every_adapter(args: &GradeArgs, options: GradeOptions, student: &str) -> Result<Exit> {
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
        Some(format) => emit(&formatted(format, &all, &PlatformOptions::default()), out(args).as_deref())?,
        None => all.iter().for_each(|g| print!("{}", report::terminal(g))),
    }
    if let Some(path) = &args.json {
        files::write_atomic(path, serde_json::to_string_pretty(&all)?.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    Ok(Exit::worst(all.iter().map(|g| g.status.exit())).unwrap_or(Exit::ToolFailed))
}

/// Where `--format`'s document goes: `--out`, else CodeGrade's JUnit location when it runs us
/// (`$CG_JUNIT_XML_LOCATION`, which its JUnit step reads), else stdout (`None`).
fn out(args: &GradeArgs) -> Option<PathBuf> {
    args.out.clone().or_else(|| match args.format {
        Some(Format::Junit) => std::env::var_os("CG_JUNIT_XML_LOCATION").filter(|v| !v.is_empty()).map(PathBuf::from),
        _ => None,
    })
}

/// Prints `text` on stdout, or writes it to `out` atomically.
fn emit(text: &str, out: Option<&std::path::Path>) -> Result<()> {
    match out {
        Some(path) => {
            files::write_atomic(path, text.as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        None => print!("{text}"),
    }
    Ok(())
}

/// How many failing scenes of each submission in a class get images (the worst first): writing and
/// embedding them is most of a failing submission's time (~35 ms a scene).
const CLASS_IMAGES: usize = 4;

/// A class folder: every submission, in parallel, into a gradebook — written into `--report`, or into
/// `grades` when nothing else was asked for; with `--format` or `--json` alone, no folder is made.
/// Progress and the closing line go to stderr, so stdout holds only what `--format` asked for.
fn grade_class(args: GradeArgs) -> Result<Exit> {
    let folder = match (&args.report, (args.format.is_some() || args.json.is_some()) && args.roster.is_none()) {
        (Some(dir), _) => Some(dir.clone()),
        (None, false) => Some(PathBuf::from("grades")),
        (None, true) => None,
    };
    if !(args.grade_max.is_finite() && args.grade_max > 0.0) {
        bail!("--grade-max must be a number above 0, not {}", args.grade_max);
    }
    // Held for the whole run (grading, then the gradebook): a second run into the folder is refused
    // at once, instead of seeing this one's half-written files or overwriting its gradebook. The run
    // writes beside the folder and switches it in whole at the end, so a kill or a full disk leaves the
    // previous report as it was.
    let staged = folder.as_deref().map(report::stage_report_dir).transpose()?;
    let (options, platform) = options(&args)?;
    // A class's pages show the images of each student's worst failures; every scene's numbers.
    let options = GradeOptions { max_images: Some(CLASS_IMAGES), ..options };
    let found = grader::batch::discover(&args.path).map_err(anyhow::Error::msg)?;
    for file in grader::batch::not_submissions(&args.path) {
        eprintln!(
            "{}",
            report::printable(&format!(
                "left out {}: not a submission (a .wgsl file, a GLSL pair, an HTML page or a folder per student)",
                file.display()
            ))
        );
    }
    if found.is_empty() {
        bail!("{}: no submission found (a .wgsl file or a folder per student)", args.path.display());
    }
    // A shard may be empty (more shards than submissions): it still writes its (empty) gradebook, so
    // `merge` of every shard works.
    let entries = grader::batch::shard(found, args.shard);
    let (entries, identities) = match args.roster {
        Some(roster) => platform::roster::identify(roster.into(), entries),
        None => (entries, Default::default()),
    };
    let jobs = args.jobs.unwrap_or_else(grader::batch::default_jobs);
    // One identity per submission for every file it owns: its images under `images/<id>`, its page
    // under `students/<id>` (`write_gradebook` names the pages with the same function, over the same
    // students in the same order), so two names that sanitise alike never share a folder.
    let images = staged.as_ref().map(|s| s.path().join("images"));
    let ids = report::unique_names(&entries.iter().map(|e| e.student.clone()).collect::<Vec<_>>());
    let images_for = |k: usize, _: &grader::batch::Entry| images.as_ref().map(|i| i.join(&ids[k]));
    let bar = progress_bar(entries.len());
    let progress = |done: usize, total: usize, g: &Graded| match &bar {
        Some(bar) => {
            bar.set_position(done as u64);
            bar.set_message(report::printable(&format!("{} {}", g.student, g.status.code())));
        }
        None => eprintln!(
            "{}",
            report::printable(&format!(
                "[{done}/{total}] {} ({}): {} — {}",
                g.student,
                g.file,
                g.status.code(),
                g.summary.text
            ))
        ),
    };
    let graded = grader::batch::grade_all(&entries, &options, jobs, &images_for, &progress);
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let book = staged.as_ref().map(|s| report::write_staged_gradebook(&graded, s)).transpose()?;
    if let (Some(roster), Some(staged)) = (args.roster, &staged) {
        let roster: platform::roster::Roster = roster.into();
        let title = options.assignment.clone().unwrap_or_else(|| "shadecheck".to_string());
        let csv = platform::roster::gradebook_csv(roster, &graded, &identities, args.grade_max, &title);
        files::write_atomic(&staged.path().join(roster.csv_name()), csv.as_bytes())?;
        let unnamed = graded.iter().filter(|g| !identities.contains_key(&g.student)).count();
        if unnamed > 0 {
            eprintln!(
                "{unnamed} submissions' names are not {}'s download names: they have no row in {}",
                roster.name(),
                roster.csv_name()
            );
        }
    }
    let graded: Vec<Graded> = match &staged {
        Some(s) => graded.into_iter().map(|g| g.with_image_paths(|p| s.published_path(p))).collect(),
        None => graded,
    };
    if let Some(staged) = staged {
        staged.publish()?;
    }
    if let Some(format) = args.format {
        emit(&formatted(format, &graded, &platform), out(&args).as_deref())?;
    }
    if let Some(path) = &args.json {
        files::write_atomic(path, serde_json::to_string_pretty(&graded)?.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    let passed = graded.iter().filter(|g| g.status == grade::Status::Passed).count();
    let tool_errors = graded.iter().filter(|g| g.status == grade::Status::ToolError).count();
    match &book {
        Some(book) => eprintln!(
            "{passed} of {} submissions pass; wrote {}, {}{} and {}",
            graded.len(),
            book.csv.display(),
            book.json.display(),
            args.roster
                .map(|r| {
                    let r: platform::roster::Roster = r.into();
                    format!(", {}", book.csv.with_file_name(r.csv_name()).display())
                })
                .unwrap_or_default(),
            book.index.display()
        ),
        None => eprintln!("{passed} of {} submissions pass (no gradebook: --report DIR writes one)", graded.len()),
    }
    // A class is graded when every row is: failing students are not the tool's failure.
    Ok(if tool_errors > 0 { Exit::ToolFailed } else { Exit::Passed })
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
pub(crate) fn merge(out: &std::path::Path, shards: &[PathBuf]) -> Result<Exit> {
    // The shards are read first, so a bad shard leaves no folder behind; the folder is then held while written.
    let graded = report::merge_gradebooks(shards)?;
    let staged = report::stage_report_dir(out)?;
    let book = report::write_staged_gradebook(&graded, &staged)?;
    staged.publish()?;
    println!(
        "{} rows from {} shards; wrote {} and {}",
        graded.len(),
        shards.len(),
        book.csv.display(),
        book.index.display()
    );
    Ok(Exit::Passed)
}
