//! A WebGL page graded as a whole: run in a real browser under the page's instrumentation
//! (`page::instrumentation`), its shaders as compiled taken through the GLSL pipeline like any GLSL
//! submission, and its own computations — the normals it uploads, the normal matrix at each draw, and
//! whether it runs at all — judged from what the draws read ([`page::findings`]). Each of those is a
//! `page-…` scene of the result, with its points and its hint; the details are [`outcome::PageResult`].

use std::path::Path;
use std::time::{Duration, Instant};

use outcome::message::Message;
use outcome::{PageError, PageResult, Text};
use page::capture::Capture;

use super::page_checks::{add_checks, computation_checks, function_check, function_meshes, runs_check};

use super::{assemble, grade_source_in, max_score, pool, Ending, GradeOptions, Header, Submission};
use crate::Graded;

pub use page::function::is_function_path;

/// The binding the instrumentation delivers its capture through.
const BINDING: &str = "__shadecheckDeliver";

/// The file a page folder is graded by.
pub const PAGE_ENTRY: &str = "index.html";

/// Which HTML submissions run in the browser.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Browser {
    /// A page folder's `index.html`; a model's page (`phong.html`) is graded by its script elements.
    Auto,
    /// Every HTML submission (`grade --page`).
    Always,
    /// None: every page by its script elements (`grade --no-browser`).
    Never,
}

/// How a page is run and what its checks are worth (the assignment's `[page]` table).
#[derive(Clone, Debug, PartialEq)]
pub struct PageOptions {
    /// Which HTML submissions run in the browser.
    pub browser: Browser,
    /// Browser start to capture: a page that has not drawn its first frame by then timed out.
    pub limit: Duration,
    /// How long after its load event a page that has not drawn is waited for.
    pub settle: Duration,
    /// Points of each check: the page runs (no uncaught error, draws, its program linked), its
    /// normals, its normal matrix.
    pub runs_points: f64,
    pub normals_points: f64,
    pub normal_matrix_points: f64,
    /// The page's own normals function (`utils.calculateNormals`), run on the catalog's meshes when
    /// the assignment names it, and what its answers are worth.
    pub normals_function: Option<String>,
    pub normals_function_points: f64,
    /// Which readings of N = N1 + N2 + … pass (both, unless the assignment picks one).
    pub normals_reading: page::Reading,
    /// The canvas after the first frame against the reference of the same draws.
    pub canvas_points: f64,
    /// The page's JavaScript heap, MiB.
    pub heap_mb: u32,
}

impl Default for PageOptions {
    fn default() -> Self {
        PageOptions {
            browser: Browser::Auto,
            limit: Duration::from_secs(10),
            settle: Duration::from_millis(1500),
            runs_points: 1.0,
            normals_points: 5.0,
            normal_matrix_points: 5.0,
            normals_function: None,
            normals_function_points: 5.0,
            normals_reading: page::Reading::Either,
            canvas_points: 2.0,
            heap_mb: 512,
        }
    }
}

impl PageOptions {
    /// The points the three checks are worth.
    pub fn max_points(&self) -> f64 {
        let function = if self.normals_function.is_some() { self.normals_function_points } else { 0.0 };
        self.runs_points + self.normals_points + self.normal_matrix_points + self.canvas_points + function
    }
}

/// The Chromium pages run in, as `--version` names it (`Chromium 156.0…`), or why there is none.
pub fn chromium_version() -> Result<String, String> {
    let path = browser::find_chromium().map_err(|e| e.to_string())?;
    let out = std::process::Command::new(&path).arg("--version").output().map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout).trim().to_string();
    Ok(if text.is_empty() { path.display().to_string() } else { text })
}

/// Whether the HTML file at `path` is run in the browser under `options`.
pub fn runs_in_browser(path: &Path, options: &PageOptions) -> bool {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("").to_ascii_lowercase();
    let html = name.ends_with(".html") || name.ends_with(".htm");
    match options.browser {
        Browser::Never => false,
        Browser::Always => html,
        Browser::Auto => name == PAGE_ENTRY,
    }
}

/// Whether `path` is a page folder: a folder with an `index.html` of its own (not a link, which the
/// page's server would refuse anyway).
pub fn is_page_folder(path: &Path) -> bool {
    path.is_dir() && path.join(PAGE_ENTRY).symlink_metadata().is_ok_and(|m| m.is_file())
}

/// Grades the page `entry` (relative to `folder`) as `student`: the browser's run, the shaders it
/// compiled over the catalog, and its own computations.
pub fn grade_page(
    folder: &Path,
    entry: &str,
    student: &str,
    options: &GradeOptions,
    worker: Option<&mut pool::Worker>,
) -> Graded {
    let started = Instant::now();
    let file = folder.join(entry).display().to_string();
    let header = Header {
        student: student.to_string(),
        file: file.clone(),
        expect: options.expect,
        reflection: options.reflection,
        assignment: options.assignment.clone(),
        lang: options.lang,
        max_score: max_score(options),
    };
    let tool_failure = |what: String| {
        let mut g = super::tool_failure(student, &file, options, &what);
        g.max_score += options.page.max_points();
        g
    };
    let chromium = match browser::find_chromium() {
        Ok(c) => c,
        Err(e) => return tool_failure(e.to_string()),
    };
    // The catalog's meshes are built only for a page whose normals function is asked for.
    let meshes = if options.page.normals_function.is_some() { function_meshes() } else { Vec::new() };
    let function = options
        .page
        .normals_function
        .as_ref()
        .and_then(|name| Some((name.clone(), page::function::expression(name, &meshes)?)));
    let request = browser::PageRequest {
        folder: folder.to_path_buf(),
        entry: entry.to_string(),
        inject: page::instrumentation(BINDING, millis(options.page.settle), 300, 64, 64 << 20),
        binding: BINDING.to_string(),
        after: function.as_ref().map(|(_, js)| js.clone()).into_iter().collect(),
        limit: options.page.limit,
        after_limit: Duration::from_secs(2),
        window: (800, 800),
        heap_mb: options.page.heap_mb,
    };
    let run = match browser::run_page(&chromium, &request) {
        Ok(r) => r,
        Err(e) => return tool_failure(format!("the browser could not run {file}: {e}")),
    };
    let capture = run.delivered.as_deref().map(Capture::parse);
    let capture = match capture {
        Some(Ok(c)) => Some(c),
        Some(Err(e)) => return tool_failure(format!("{file}: {e}")),
        None => None,
    };
    let lang = options.lang;
    // The shaders the first draw used, else the last program linked, else the page's script elements.
    let sources = capture.as_ref().and_then(|c| shaders_of(c, folder, entry));
    let mut graded = match sources {
        Some(sources) => {
            let submission = Submission { file: file.clone(), source: String::new(), glsl: Some(sources) };
            grade_source_in(&header, submission, options, started, worker)
        }
        None => match super::read_glsl::read_glsl(&folder.join(entry), options.max_bytes, "phong", lang) {
            Ok(sources) if capture.is_none() => {
                let submission = Submission { file: file.clone(), source: String::new(), glsl: Some(sources) };
                grade_source_in(&header, submission, options, started, worker)
            }
            _ => {
                let problem = outcome::Problem {
                    stage: outcome::Stage::Read,
                    message: Text::new(Message::new("page-no-program").arg("file", entry), lang),
                    location: None,
                    detail: None,
                };
                let events = [super::Event::Rejected { problems: vec![problem] }, super::Event::Done];
                assemble(&header, &events, &Ending::Finished, started.elapsed().as_secs_f64())
            }
        },
    };
    let names = names_for(options.interface.as_ref(), capture.as_ref());
    let findings = match (&capture, &names) {
        (Some(c), Some((_, n))) => Some(page::findings(c, n, options.page.normals_reading)),
        _ => None,
    };
    let ending = match (&run.ending, &capture) {
        (_, Some(c)) => c.ending.clone().unwrap_or_else(|| "first-frame".into()),
        (browser::Ending::TimedOut, None) => "timed-out".into(),
        (browser::Ending::Crashed(_), None) => "crashed".into(),
        _ => "closed".into(),
    };
    let mut result = PageResult {
        entry: entry.to_string(),
        ending: ending.clone(),
        seconds: run.seconds,
        draws: capture.as_ref().map_or(0, |c| c.draws.len()),
        draws_seen: capture.as_ref().map_or(0, |c| c.draws_seen),
        frames: capture.as_ref().map_or(0, |c| c.frames),
        canvas: None,
        errors: run.exceptions.iter().map(|e| page_error(folder, e)).collect(),
        refused: run.refused.iter().map(|r| format!("{} — {}", r.url, r.reason)).collect(),
        dialogs: run.dialogs.iter().chain(&run.popups).cloned().collect(),
        normals: Vec::new(),
        normal_matrices: Vec::new(),
    };
    if let (Some(dir), Some(png)) = (&options.images, capture.as_ref().and_then(|c| c.canvas_png())) {
        // The images folder is claimed as the scenes' images claim it: ours, or nothing is written.
        let path = dir.join("page.canvas.png");
        if compare::Artifacts::claim(dir).is_ok() && files::write_atomic(&path, &png).is_ok() {
            result.canvas = Some(path);
        }
    }
    let mut checks = Vec::new();
    checks.push(runs_check(&result, findings.as_ref(), &run, options));
    let drew = capture.as_ref().is_some_and(|c| !c.draws.is_empty());
    let (normals, normal_matrix) = computation_checks(findings.as_ref(), drew, options, &mut result);
    checks.push(normals);
    if let Some(name) = &options.page.normals_function {
        checks.push(function_check(name, run.after.first(), &meshes, options));
    }
    checks.push(normal_matrix);
    let model = graded.judged_model.as_deref().and_then(scene::ShadingModel::from_name);
    let canvas = match &capture {
        Some(c) => super::page_canvas::canvas_check(
            c,
            names.as_ref().map(|(i, _)| i),
            model.unwrap_or(scene::ShadingModel::Phong),
            options,
            options.page.canvas_points,
        ),
        None => Some(super::page_checks::check(
            "page-canvas",
            None,
            options.page.canvas_points,
            Message::new("page-not-captured"),
            options.lang,
        )),
    };
    checks.extend(canvas);
    add_checks(&mut graded, checks, result);
    graded.seconds = started.elapsed().as_secs_f64();
    graded
}

fn millis(d: Duration) -> u32 {
    u32::try_from(d.as_millis()).unwrap_or(u32::MAX)
}

/// The page's names for position, normal, model-view and normal matrix: the assignment's interface's,
/// else the first built-in interface whose position and normal attributes and model-view uniform the
/// page's first draw reads.
fn names_for(
    interface: Option<&glsl::Interface>,
    capture: Option<&Capture>,
) -> Option<(glsl::Interface, page::PageNames)> {
    use glsl::interface::Role;
    let of = |i: &glsl::Interface| {
        let name = |role| i.uniforms.iter().chain(&i.attributes).find(|v| v.role == role).map(|v| v.name.clone());
        Some(page::PageNames {
            position: name(Role::Position)?,
            normal: name(Role::Normal)?,
            model_view: name(Role::ModelView)?,
            normal_matrix: name(Role::NormalMatrix),
        })
    };
    if let Some(i) = interface {
        return Some((i.clone(), of(i)?));
    }
    let draw = capture?.draws.iter().find(|d| d.linked)?;
    let attribute = |a: &str| draw.attributes.iter().any(|x| x.name == a);
    let fits = |n: &page::PageNames| {
        attribute(&n.position) && attribute(&n.normal) && draw.uniforms.contains_key(&n.model_view)
    };
    // The recognisable built-in whose every uniform the draw has, the fullest first; else any whose
    // position, normal and model-view names it reads (enough for the normals and K, not the canvas).
    let all_set = |i: &glsl::Interface| {
        i.uniforms.iter().all(|v| draw.uniforms.keys().any(|k| k == &v.name || k.starts_with(&format!("{}[", v.name))))
    };
    let builtins = glsl::interface_file::builtins();
    let mut complete: Vec<&glsl::Interface> = builtins.iter().filter(|i| i.recognisable && all_set(i)).collect();
    complete.sort_by_key(|i| std::cmp::Reverse(i.uniforms.len()));
    complete.into_iter().chain(builtins.iter()).find_map(|i| of(i).filter(fits).map(|n| (i.clone(), n)))
}

/// The two stages of the program the page drew with, each placed in the file it came from when its
/// text is found there word for word (a script element, a JS string, a fetched file).
fn shaders_of(capture: &Capture, folder: &Path, entry: &str) -> Option<glsl::Sources> {
    let program = capture
        .draws
        .iter()
        .find_map(|d| d.program.filter(|_| d.linked))
        .and_then(|id| capture.program(id))
        .or_else(|| capture.programs.iter().rev().find(|p| p.linked))
        .or_else(|| capture.programs.last())?;
    let stage = |name: &str| program.shaders.iter().find(|s| s.stage == name).map(|s| s.source.clone());
    let (vertex, fragment) = (stage("vertex")?, stage("fragment")?);
    let texts = page_files(folder);
    let place = |kind: glsl::Stage, text: String| {
        for (name, content) in &texts {
            if let Some(at) = content.find(text.as_str()).filter(|_| !text.trim().is_empty()) {
                let before = &content[..at];
                let line = before.matches('\n').count() as u32;
                let prefix = before.rsplit('\n').next().unwrap_or("").to_string();
                return glsl::StageSource::within(kind, name, &text, line, prefix);
            }
        }
        let what = match kind {
            glsl::Stage::Vertex => "vertex shader",
            glsl::Stage::Fragment => "fragment shader",
        };
        glsl::StageSource::file(kind, &format!("{entry} ({what} as compiled)"), text)
    };
    Some(glsl::Sources { vertex: place(glsl::Stage::Vertex, vertex), fragment: place(glsl::Stage::Fragment, fragment) })
}

/// The page folder's text files a shader may be written in, by name relative to the folder.
fn page_files(folder: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut stack = vec![folder.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        for e in entries.flatten() {
            let path = e.path();
            let Ok(kind) = e.file_type() else { continue };
            if kind.is_dir() && out.len() < 200 {
                stack.push(path);
            } else if kind.is_file() && is_text(&path) {
                if let Ok(text) = std::fs::read_to_string(&path) {
                    let name = path.strip_prefix(folder).unwrap_or(&path).display().to_string();
                    out.push((name, text));
                }
            }
        }
    }
    out.sort();
    out
}

fn is_text(path: &Path) -> bool {
    let small = std::fs::metadata(path).is_ok_and(|m| m.len() <= 4 << 20);
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    small && ["html", "htm", "js", "mjs", "glsl", "vert", "frag", "vs", "fs", "txt"].contains(&ext.as_str())
}

fn page_error(folder: &Path, e: &browser::JsException) -> PageError {
    let location = e.file.as_ref().filter(|f| !f.contains("://")).map(|f| {
        let line_text = std::fs::read_to_string(folder.join(f))
            .ok()
            .and_then(|t| t.lines().nth(e.line.saturating_sub(1) as usize).map(str::to_string))
            .unwrap_or_default();
        outcome::Location { file: f.clone(), line: e.line, column: e.column, source_line: line_text }
    });
    PageError { text: e.text.clone(), location }
}
