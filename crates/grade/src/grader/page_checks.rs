//! The rows a page's run gives among its scenes (`page-runs`, `page-normals`, `page-normals-function`,
//! `page-normal-matrix`), each with its points and its hint in the student's language, and their
//! join to the shaders' result.

use outcome::message::Message;
use outcome::{PageMatrix, PageNormals, PageResult, SceneResult, SceneStatus, Status, Text};

use super::GradeOptions;
use crate::{Graded, Lang};

/// A check's result row.
pub(super) fn check(scene: &str, passed: Option<bool>, points: f64, message: Message, lang: Lang) -> SceneResult {
    let status = match passed {
        Some(true) => SceneStatus::Pass,
        Some(false) => SceneStatus::Fail,
        None => SceneStatus::NotRun,
    };
    let description = outcome::Localizer::get(lang).render(&Message::new(format!("{scene}-description")));
    let earned = if passed == Some(true) { points } else { 0.0 };
    SceneResult::without_figures(scene, description, "page", status, (earned, points), Text::new(message, lang))
}

/// Whether the page ran: it drew, its first draw's program linked, no uncaught error, in time.
pub(super) fn runs_check(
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
pub(super) fn computation_checks(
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
            picture: m.picture.clone(),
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
pub(super) fn function_meshes() -> Vec<page::function::FunctionMesh> {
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
pub(super) fn function_check(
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
        Some(Ok(json)) => match page::function::judge_function(json, meshes, options.page.normals_reading) {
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
pub(super) fn add_checks(graded: &mut Graded, checks: Vec<SceneResult>, result: PageResult) {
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
