//! A WebGL page graded as a whole: run in a real browser under the page's instrumentation
//! (`page::instrumentation`), its shaders as compiled taken through the GLSL pipeline like any GLSL
//! submission, and its own computations — the normals it uploads, the normal matrix at each draw, and
//! whether it runs at all — judged from what the draws read ([`page::findings`]). Each of those is a
//! `page-…` scene of the result, with its points and its hint; the details are [`outcome::PageResult`].

use std::path::Path;
use std::time::{Duration, Instant};

use outcome::message::Message;
use outcome::{PageError, PageMatrix, PageNormals, PageResult, SceneResult, SceneStatus, Status, Text};
use page::capture::Capture;

use super::{assemble, grade_source_in, max_score, pool, Ending, GradeOptions, Header, Submission};
use crate::{Graded, Lang};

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
            heap_mb: 512,
        }
    }
}

impl PageOptions {
    /// The points the three checks are worth.
    pub fn max_points(&self) -> f64 {
        let function = if self.normals_function.is_some() { self.normals_function_points } else { 0.0 };
        self.runs_points + self.normals_points + self.normal_matrix_points + function
    }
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
    let meshes = function_meshes();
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
    if let (Some(path), Some(json)) = (std::env::var_os("SHADECHECK_DUMP_CAPTURE"), &run.delivered) {
        let _ = std::fs::write(path, json);
    }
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
        (Some(c), Some(n)) => Some(page::findings(c, n)),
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
        let path = dir.join("page-canvas.png");
        if std::fs::create_dir_all(dir).is_ok() && files::write_atomic(&path, &png).is_ok() {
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
fn names_for(interface: Option<&glsl::Interface>, capture: Option<&Capture>) -> Option<page::PageNames> {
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
        return of(i);
    }
    let draw = capture?.draws.iter().find(|d| d.linked)?;
    glsl::interface_file::builtins().iter().filter_map(of).find(|n| {
        let attribute = |a: &str| draw.attributes.iter().any(|x| x.name == a);
        attribute(&n.position) && attribute(&n.normal) && draw.uniforms.contains_key(&n.model_view)
    })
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

/// A check's result row.
fn check(scene: &str, passed: Option<bool>, points: f64, message: Message, lang: Lang) -> SceneResult {
    let status = match passed {
        Some(true) => SceneStatus::Pass,
        Some(false) => SceneStatus::Fail,
        None => SceneStatus::NotRun,
    };
    SceneResult {
        scene: scene.to_string(),
        description: outcome::Localizer::get(lang).render(&Message::new(format!("{scene}-description"))),
        model: "page".to_string(),
        status,
        max_error: None,
        rmse: None,
        tolerance: None,
        compared: 0,
        exempt: 0,
        exempt_differing: 0,
        exempt_worst: None,
        worst_pixel: None,
        non_finite: None,
        reading: None,
        points: if passed == Some(true) { points } else { 0.0 },
        max_points: points,
        message: Text::new(message, lang),
        images: None,
        seconds: 0.0,
        ill_conditioned: None,
        hidden_on_canvas: None,
    }
}

/// Whether the page ran: it drew, its first draw's program linked, no uncaught error, in time.
fn runs_check(
    result: &PageResult,
    findings: Option<&page::PageFindings>,
    run: &browser::PageRun,
    options: &GradeOptions,
) -> SceneResult {
    let lang = options.lang;
    let points = options.page.runs_points;
    let message = match (result.ending.as_str(), result.errors.first()) {
        ("timed-out", _) => Message::new("page-timed-out").arg("seconds", options.page.limit.as_secs_f64()),
        ("crashed", _) => Message::new("page-crashed").arg(
            "why",
            match &run.ending {
                browser::Ending::Crashed(why) => why.as_str(),
                _ => "",
            },
        ),
        (_, Some(e)) => {
            let at = e.location.as_ref().map(|l| format!("{}:{}:{}", l.file, l.line, l.column)).unwrap_or_default();
            Message::new("page-js-error").arg("at", at).arg("error", e.text.as_str()).arg("count", result.errors.len())
        }
        _ if result.draws_seen == 0 => Message::new("page-draws-nothing"),
        _ => match findings.and_then(|f| f.problems.first()) {
            Some(problem) => problem.clone(),
            None => Message::new("page-runs-pass")
                .arg("draws", result.draws_seen as usize)
                .arg("frames", result.frames as usize),
        },
    };
    let passed = message.id == "page-runs-pass";
    check("page-runs", Some(passed), points, message, lang)
}

/// The normals and normal-matrix checks, their details into `result`.
fn computation_checks(
    findings: Option<&page::PageFindings>,
    drew: bool,
    options: &GradeOptions,
    result: &mut PageResult,
) -> (SceneResult, SceneResult) {
    let lang = options.lang;
    let page_options = &options.page;
    let Some(f) = findings else {
        let why = if drew { Message::new("page-no-interface") } else { Message::new("page-not-captured") };
        return (
            check("page-normals", None, page_options.normals_points, why.clone(), lang),
            check("page-normal-matrix", None, page_options.normal_matrix_points, why, lang),
        );
    };
    result.normals = f
        .meshes
        .iter()
        .map(|m| PageNormals {
            draw: m.draw + 1,
            vertices: m.vertices,
            triangles: m.triangles,
            sharing: kebab(&m.sharing),
            passed: m.check.passed,
            reading: m.check.reading.clone(),
            worst_vertex: m.check.worst_vertex,
            worst: m.check.worst,
            mistake: m.check.mistake.map(|x| kebab(&x)),
            picture: m
                .picture
                .iter()
                .map(|v| outcome::page::PictureVertex { position: v.position, normal: v.normal, wrong: v.wrong })
                .collect(),
        })
        .collect();
    result.normal_matrices = f
        .normal_matrices
        .iter()
        .map(|c| PageMatrix {
            draw: c.draw + 1,
            passed: c.passed,
            error: c.error,
            expected: c.expected,
            found: c.found,
            mistake: c.mistake.map(|x| mistake_code(&x)),
        })
        .collect();
    let normals = match (&f.normals_unchecked, f.meshes.iter().find(|m| !m.check.passed)) {
        (Some(why), _) => check("page-normals", None, page_options.normals_points, why.clone(), lang),
        (None, Some(m)) => {
            let hint = m.check.mistake.map(|x| x.message()).unwrap_or_else(|| m.check.message.clone());
            let message = Message::new("page-normals-failed")
                .arg("draw", m.draw + 1)
                .arg("verdict", outcome::Localizer::get(lang).render(&m.check.message))
                .arg("hint", outcome::Localizer::get(lang).render(&hint));
            check("page-normals", Some(false), page_options.normals_points, message, lang)
        }
        (None, None) => {
            let vertices: usize = f.meshes.iter().map(|m| m.vertices).sum();
            let message = Message::new("page-normals-pass").arg("vertices", vertices);
            check("page-normals", Some(true), page_options.normals_points, message, lang)
        }
    };
    // The failing draw that names its mistake best: a later draw can show what the first cannot (a
    // normal matrix never updated shows only once M has changed).
    let failing = f
        .normal_matrices
        .iter()
        .filter(|c| !c.passed)
        .min_by_key(|c| (c.mistake.is_none() || c.mistake == Some(page::NormalMatrixMistake::Other), c.draw));
    let normal_matrix = match (&f.normal_matrix_unchecked, failing) {
        (Some(why), _) => check("page-normal-matrix", None, page_options.normal_matrix_points, why.clone(), lang),
        (None, Some(c)) => {
            let hint = c.mistake.map(|x| x.message()).unwrap_or_else(|| c.message.clone());
            let message = Message::new("page-normal-matrix-failed")
                .arg("verdict", outcome::Localizer::get(lang).render(&c.message))
                .arg("hint", outcome::Localizer::get(lang).render(&hint));
            check("page-normal-matrix", Some(false), page_options.normal_matrix_points, message, lang)
        }
        (None, None) => {
            let message = Message::new("page-normal-matrix-all-pass").arg("draws", f.normal_matrices.len());
            check("page-normal-matrix", Some(true), page_options.normal_matrix_points, message, lang)
        }
    };
    (normals, normal_matrix)
}

/// The catalog's meshes a page's normals function is run on: a sphere (shared poles and seam), a
/// torus (every vertex shared by six triangles) and a cube (each face its own four vertices).
fn function_meshes() -> Vec<page::function::FunctionMesh> {
    let of = |name: &str, mesh: Result<scene::Mesh, scene::ErrorKind>| {
        mesh.ok().map(|m| page::function::FunctionMesh {
            name: name.to_string(),
            positions: m.positions.iter().map(|p| p.as_vec3().to_array()).collect(),
            triangles: m.triangles,
        })
    };
    [
        of("sphere", scene::mesh::sphere(1.0, 8, 12)),
        of("torus", scene::mesh::torus(1.0, 0.4, 12, 8)),
        of("cube", Ok(scene::mesh::cube(2.0))),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// The page's normals function judged on the catalog's meshes.
fn function_check(
    name: &str,
    answer: Option<&Result<String, String>>,
    meshes: &[page::function::FunctionMesh],
    options: &GradeOptions,
) -> SceneResult {
    let (lang, points) = (options.lang, options.page.normals_function_points);
    let render = |m: &Message| outcome::Localizer::get(lang).render(m);
    let (passed, message) = match answer {
        None => (None, Message::new("page-not-captured")),
        Some(Err(why)) => {
            (Some(false), Message::new("page-function-failed-to-run").arg("name", name).arg("why", why.as_str()))
        }
        Some(Ok(json)) => match page::function::judge_function(json, meshes) {
            Err(why) => (Some(false), why.arg("name", name)),
            Ok(checks) => match checks.iter().find(|c| !c.check.as_ref().is_some_and(|k| k.passed)) {
                None => (Some(true), Message::new("page-function-pass").arg("name", name).arg("meshes", checks.len())),
                Some(c) => {
                    let why = match (&c.check, &c.error) {
                        (Some(k), _) => {
                            let hint = k.mistake.map(|x| x.message()).unwrap_or_else(|| k.message.clone());
                            format!("{}. {}", render(&k.message), render(&hint))
                        }
                        (None, Some(e)) => e.clone(),
                        (None, None) => String::new(),
                    };
                    let message = Message::new("page-function-fail")
                        .arg("name", name)
                        .arg("mesh", c.mesh.as_str())
                        .arg("why", why);
                    (Some(false), message)
                }
            },
        },
    };
    check("page-normals-function", passed, points, message, lang)
}

/// A serde enum's kebab-case name.
fn kebab<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_value(value).ok().and_then(|v| v.as_str().map(String::from)).unwrap_or_default()
}

fn mistake_code(m: &page::NormalMatrixMistake) -> String {
    serde_json::to_value(m)
        .ok()
        .and_then(|v| v.get("kind").and_then(|k| k.as_str()).map(String::from))
        .unwrap_or_default()
}

/// The checks joined to the shaders' result: points, status and summary.
fn add_checks(graded: &mut Graded, checks: Vec<SceneResult>, result: PageResult) {
    let failed = checks.iter().filter(|c| !c.status.passed()).count();
    let count = checks.len();
    graded.score += checks.iter().map(|c| c.points).sum::<f64>() + 0.0;
    graded.max_score += checks.iter().map(|c| c.max_points).sum::<f64>() + 0.0;
    let scenes = graded.scenes.len();
    let points = |m: Message, g: &Graded| m.arg("score", format!("{}", g.score)).arg("max", format!("{}", g.max_score));
    graded.scenes.extend(checks);
    let summary = match (graded.status, graded.summary.message.id.as_str()) {
        (Status::Passed, _) if failed == 0 => {
            Some(points(Message::new("page-summary-passed").arg("scenes", scenes).arg("checks", count), graded))
        }
        (Status::Passed, _) => {
            graded.status = Status::Failed;
            Some(points(Message::new("page-summary-failed").arg("count", failed), graded))
        }
        (Status::Failed, "summary-failed") => Some(points(
            Message::new("summary-failed").arg("passed", graded.passed_scenes()).arg("total", graded.scenes.len()),
            graded,
        )),
        _ => None,
    };
    if let Some(m) = summary {
        graded.summary = Text::new(m, graded.lang);
    }
    graded.page = Some(result);
}
