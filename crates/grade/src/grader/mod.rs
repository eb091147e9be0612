//! Grading a student's submission: read → validate → interface → render every catalog scene → verdicts
//! → hint, stopping at the first stage that fails. Stages after the read run in a sandboxed worker
//! process ([`sandbox`]) unless the caller asks for an in-process run (a library's own `cargo test`).
//!
//! The result is a [`crate::Graded`], plain data, from which every output is written.

mod assemble;
pub mod batch;
pub mod cache;
mod conditioning;
mod distance;
mod hint;
mod job;
mod jobs;
pub mod page;
mod page_canvas;
mod page_checks;
mod pairs;
mod pipeline;
pub mod pool;
mod read_glsl;
mod rubric;
pub mod sandbox;
mod scenes;
mod terms;
mod view;
mod warm;

use std::path::{Path, PathBuf};
use std::time::Instant;

pub use ::judge::conditioning;
pub use assemble::{assemble, Ending, Header};
pub use intake::check;
pub use intake::{from_bytes, read_submission, DEFAULT_MAX_BYTES};
pub use job::{Event, Job};
pub use rubric::Rubric;
pub use sandbox::{Limits, WORKER_COMMAND};
pub use scenes::{load_scenes, GradeScene, SceneSource};
pub use warm::{warm, Warmed};

use crate::{Graded, Lang};

/// A submission that was read: its path as given (diagnostics use it) and its WGSL text, or a GLSL ES
/// submission's two stages (then `source` is empty).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Submission {
    pub file: String,
    pub source: String,
    pub glsl: Option<glsl::Sources>,
}

/// Where the stages after the read run.
#[derive(Clone, Debug, PartialEq)]
pub enum Isolation {
    /// In a worker process started from this executable (it must dispatch [`WORKER_COMMAND`] to
    /// [`sandbox::serve`]), under limits.
    Worker { exe: PathBuf, limits: Limits },
    /// In this process: no limits (for trusted shaders, e.g. a crate's own tests).
    InProcess,
}

/// How to grade.
#[derive(Clone, Debug)]
pub struct GradeOptions {
    /// The shading model the submission must implement; `None`: judge as the model the images match.
    pub expect: Option<scene::ShadingModel>,
    /// The reflection model the assignment names: which terms the colour equation sums (the contract's
    /// Phong by default).
    pub reflection: scene::ReflectionModel,
    /// The GLSL ES interface of the starter code (`None`: recognised from each submission's
    /// declarations; the book's positional interfaces must be named).
    pub interface: Option<glsl::Interface>,
    /// The name of the assignment these options come from ([`crate::assignment`]), for the reports.
    pub assignment: Option<String>,
    pub scenes: SceneSource,
    pub only_scenes: Vec<String>,
    pub adapter: Option<String>,
    /// Where scene images go; `all_images`: for every scene, not only failures.
    pub images: Option<PathBuf>,
    pub all_images: bool,
    /// At most this many scenes get images, the worst failures first (`None`: every one).
    pub max_images: Option<usize>,
    /// This build's cache folder ([`cache::build_dir`]), where what does not depend on the submission
    /// (conditioning estimates, the known mistakes' renders) is kept across runs; `None`: nothing kept.
    pub cache: Option<PathBuf>,
    pub rubric: Rubric,
    pub hints: bool,
    pub lang: Lang,
    pub max_bytes: u64,
    pub isolation: Isolation,
    /// How a WebGL page is run and what its own checks are worth.
    pub page: page::PageOptions,
}

impl GradeOptions {
    /// The defaults: the built-in catalog, the first adapter (Vulkan preferred), hints on, English,
    /// 1 MiB, in a worker of `exe` with the default limits.
    pub fn new(exe: PathBuf) -> Self {
        GradeOptions {
            expect: None,
            reflection: scene::ReflectionModel::Phong,
            interface: None,
            assignment: None,
            scenes: SceneSource::Builtin,
            only_scenes: Vec::new(),
            adapter: None,
            images: None,
            all_images: false,
            max_images: None,
            cache: None,
            rubric: Rubric::default(),
            hints: true,
            lang: Lang::En,
            max_bytes: DEFAULT_MAX_BYTES,
            isolation: Isolation::Worker { exe, limits: Limits::default() },
            page: page::PageOptions::default(),
        }
    }
}

impl GradeOptions {
    /// These options with everything `assignment` states: its shading method, reflection model,
    /// interface, scenes, rubric, hints, and its language unless `keep_lang` (a `--lang` of this run).
    pub fn with_assignment(mut self, assignment: crate::assignment::Assignment, keep_lang: bool) -> Self {
        self.expect = assignment.shading;
        self.reflection = assignment.reflection;
        self.interface = assignment.interface;
        self.assignment = Some(assignment.name);
        self.scenes = assignment.scenes;
        self.only_scenes = assignment.only;
        self.rubric = assignment.rubric;
        self.hints = assignment.hints;
        let function = assignment.page.normals_function.clone().or(self.page.normals_function.take());
        self.page = page::PageOptions { browser: self.page.browser, normals_function: function, ..assignment.page };
        if !keep_lang {
            self.lang = assignment.lang.unwrap_or(self.lang);
        }
        self
    }
}

/// The result of a submission the tool could not grade at all (its assignment unreadable, no
/// adapter), as `student`'s file `file`: a tool error saying `what`, worth the catalog's points.
pub fn tool_failure(student: &str, file: &str, options: &GradeOptions, what: &str) -> Graded {
    let header = Header {
        student: student.to_string(),
        file: file.to_string(),
        expect: options.expect,
        reflection: options.reflection,
        assignment: options.assignment.clone(),
        lang: options.lang,
        max_score: max_score(options),
    };
    let events = [Event::ToolError { what: what.to_string() }, Event::Done];
    assemble(&header, &events, &Ending::Finished, 0.0)
}

/// Grades the file at `path` as `student`.
pub fn grade_file(path: &Path, student: &str, options: &GradeOptions) -> Graded {
    grade_file_in(path, student, options, None)
}

/// [`grade_file`], in the long-lived `worker` when there is one and `options` isolate the submission
/// in a worker (a class: [`batch::grade_all`]).
pub fn grade_file_in(path: &Path, student: &str, options: &GradeOptions, worker: Option<&mut pool::Worker>) -> Graded {
    if page::runs_in_browser(path, &options.page) {
        if let (Some(folder), Some(name)) = (path.parent(), path.file_name().and_then(|n| n.to_str())) {
            let folder = if folder.as_os_str().is_empty() { Path::new(".") } else { folder };
            return page::grade_page(folder, name, student, options, worker);
        }
    }
    let started = Instant::now();
    let header = Header {
        student: student.to_string(),
        file: path.display().to_string(),
        expect: options.expect,
        reflection: options.reflection,
        assignment: options.assignment.clone(),
        lang: options.lang,
        max_score: max_score(options),
    };
    let model = options.expect.unwrap_or(scene::ShadingModel::Phong).name();
    let read = if read_glsl::is_glsl(path) {
        read_glsl::read_glsl(path, options.max_bytes, model, options.lang).map(|sources| Submission {
            file: path.display().to_string(),
            source: String::new(),
            glsl: Some(sources),
        })
    } else {
        read_submission(path, options.max_bytes, model, options.lang)
            .map(|read| Submission { file: read.file, source: read.source, glsl: None })
            .map_err(|p| vec![*p])
    };
    let submission = match read {
        Ok(s) => s,
        Err(problems) => {
            let events = [Event::Rejected { problems }, Event::Done];
            return assemble(&header, &events, &Ending::Finished, started.elapsed().as_secs_f64());
        }
    };
    grade_source_in(&header, submission, options, started, worker)
}

/// The scene names of `source`, from the file names alone (nothing is loaded).
pub fn catalog_names(source: &SceneSource) -> Vec<String> {
    let mut names: Vec<String> = match source {
        SceneSource::Builtin => scene::BUILTIN_FILES
            .iter()
            .filter_map(|(path, _)| path.strip_prefix("scenes/")?.strip_suffix(".toml").map(String::from))
            .filter(|n| !n.contains('/'))
            .collect(),
        SceneSource::Dir(dir) => std::fs::read_dir(dir)
            .map(|r| {
                r.flatten()
                    .filter_map(|e| e.path().file_name()?.to_str()?.strip_suffix(".toml").map(String::from))
                    .collect()
            })
            .unwrap_or_default(),
    };
    names.sort();
    names
}

impl GradeOptions {
    /// The instructor's choices held to the catalog before anything is graded: every `only_scenes`
    /// name and every scene the rubric names must be a scene of it. `Err` says which, and the
    /// catalog's names — the tool's failure (an instructor's typo), never a student's.
    pub fn check(&self) -> Result<(), String> {
        let names = catalog_names(&self.scenes);
        let list = || names.join(", ");
        let unknown: Vec<&String> = self.only_scenes.iter().filter(|s| !names.contains(s)).collect();
        if !unknown.is_empty() {
            let unknown: Vec<&str> = unknown.iter().map(|s| s.as_str()).collect();
            return Err(format!("--scene {}: not in the catalog; its scenes are {}", unknown.join(", "), list()));
        }
        let unknown = self.rubric.unknown_scenes(&names);
        if !unknown.is_empty() {
            return Err(format!(
                "the rubric names {}, not in the catalog; its scenes are {}",
                unknown.join(", "),
                list()
            ));
        }
        Ok(())
    }
}

/// The points the catalog is worth under `options`' rubric (as the model asked for, else Phong),
/// counted from the scene file names alone.
pub fn max_score(options: &GradeOptions) -> f64 {
    let model = options.expect.unwrap_or(scene::ShadingModel::Phong);
    let names = catalog_names(&options.scenes);
    names
        .iter()
        .filter(|n| options.only_scenes.is_empty() || options.only_scenes.contains(n))
        .map(|n| options.rubric.points(n, model))
        .sum()
}

/// Grades a submission already read.
pub fn grade_source(header: &Header, submission: Submission, options: &GradeOptions, started: Instant) -> Graded {
    grade_source_in(header, submission, options, started, None)
}

pub(crate) fn grade_source_in(
    header: &Header,
    submission: Submission,
    options: &GradeOptions,
    started: Instant,
    mut worker: Option<&mut pool::Worker>,
) -> Graded {
    let job = Job {
        file: submission.file,
        source: submission.source,
        glsl: submission.glsl,
        expect: options.expect,
        reflection: options.reflection,
        interface: options.interface.clone(),
        scenes: options.scenes.clone(),
        only_scenes: options.only_scenes.clone(),
        adapter: options.adapter.clone(),
        images: options.images.clone(),
        all_images: options.all_images,
        max_images: options.max_images,
        rubric: options.rubric.clone(),
        hints: options.hints,
        lang: options.lang,
        cache: options.cache.clone(),
        backends: (options.adapter.is_none() && vulkan_installed()).then(|| "vulkan".to_string()),
    };
    let (events, ending) = match &options.isolation {
        Isolation::Worker { exe, limits } => {
            let mut run = |job: &Job| match worker.as_deref_mut() {
                Some(w) => w.run(job),
                None => sandbox::run_sandboxed(job, exe, limits),
            };
            let (events, ending) = run(&job);
            let no_adapter =
                events.iter().any(|e| matches!(e, Event::ToolError { what } if what.starts_with(job::NO_ADAPTER)));
            if no_adapter && job.backends.is_some() {
                // The Vulkan loader is there but no Vulkan adapter is: list every backend (in a fresh
                // worker: one that reported a tool error retires).
                run(&Job { backends: None, ..job })
            } else {
                (events, ending)
            }
        }
        Isolation::InProcess => {
            let mut events = Vec::new();
            job::run(&job, &mut |e| events.push(e));
            (events, Ending::Finished)
        }
    };
    assemble(header, &events, &ending, started.elapsed().as_secs_f64())
}

/// Whether a Vulkan driver is installed (an ICD manifest in the loader's standard folders).
fn vulkan_installed() -> bool {
    ["/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d", "/usr/local/share/vulkan/icd.d"].iter().any(|d| {
        std::fs::read_dir(d)
            .is_ok_and(|mut r| r.any(|e| e.is_ok_and(|e| e.path().extension().is_some_and(|x| x == "json"))))
    })
}

/// The library's one-line check for a crate's own tests: grades the WGSL at `path` as `model` over the
/// built-in catalog, in this process, and returns the verdicts.
pub fn check_shader(path: impl AsRef<Path>, model: scene::ShadingModel) -> Graded {
    let path = path.as_ref();
    let student = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let options =
        GradeOptions { expect: Some(model), isolation: Isolation::InProcess, ..GradeOptions::new(PathBuf::new()) };
    grade_file(path, &student, &options)
}

/// Panics with the verdicts of every scene when `graded` did not pass: for `cargo test`.
pub fn assert_passes(graded: &Graded) {
    if graded.status != crate::Status::Passed {
        let mut text = format!("{}: {}\n", graded.file, graded.summary.text);
        for p in &graded.problems {
            text += &format!("  {}\n", p.message.text);
        }
        for s in &graded.scenes {
            text += &format!("  {:<28} {:<9} {}\n", s.scene, s.status.code(), s.message.text);
        }
        if let Some(h) = &graded.hint {
            text += &format!("hint: {}\n  {}\n", h.name.text, h.advice.text);
        }
        panic!("{text}");
    }
}
