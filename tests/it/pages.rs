//! The example pages in `examples/pages/`: WebGL pages in the textbook's style, one correct (three
//! ways: script elements, JS strings with a mat3 normal matrix, fetched files), one per JavaScript
//! mistake of the lecture (normals, normal matrix), one with a shader mistake, and hostile ones.
//! `expected.toml` says what each must get; this test runs every page in Chromium and holds the grader
//! to it — the right check failing with the right mistake, and the others passing.
//!
//! Skipped (with a printed line) without Chromium or a GPU adapter, unless `SHADECHECK_REQUIRE_BROWSER=1`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

use grade::grader::page::PageOptions;
use grade::grader::{grade_file, GradeOptions, Isolation};
use outcome::{Graded, SceneStatus};

#[derive(serde::Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
struct Expectation {
    normals: Option<String>,
    normals_mistake: Option<String>,
    normals_function: Option<String>,
    normal_matrix: Option<String>,
    normal_matrix_mistake: Option<String>,
    shaders: Option<String>,
    shader_mistake: Option<String>,
    page: String,
    canvas: Option<String>,
}

fn pages() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/pages")
}

fn check_status(g: &Graded, name: &str) -> Option<&'static str> {
    g.scenes.iter().find(|s| s.scene == name).map(|s| match s.status {
        SceneStatus::Pass => "pass",
        SceneStatus::Fail => "fail",
        _ => "not-run",
    })
}

/// What `g` shows of what `e` asks, as one line per difference.
fn differences(folder: &str, e: &Expectation, g: &Graded) -> Vec<String> {
    let mut out = Vec::new();
    let mut expect = |what: &str, wanted: &str, got: String| {
        if wanted != got {
            out.push(format!("[{folder}] {what}: expected {wanted}, got {got}"));
        }
    };
    let page = g.page.as_ref();
    let runs = g.scenes.iter().find(|s| s.scene == "page-runs");
    let how = match (page.map(|p| p.ending.as_str()), runs) {
        (Some("timed-out"), _) => "timed-out".to_string(),
        (_, Some(r)) if r.message.message.id == "page-js-error" => "js-error".to_string(),
        (_, Some(r)) if r.message.message.id == "page-draws-nothing" => "draws-nothing".to_string(),
        (Some(_), Some(r)) if r.status == SceneStatus::Pass && page.is_some_and(|p| !p.refused.is_empty()) => {
            "refused-requests".to_string()
        }
        (Some(_), Some(r)) if r.status == SceneStatus::Pass => "ok".to_string(),
        (p, r) => format!("{p:?} / {:?}", r.map(|r| &r.message.text)),
    };
    expect("page", &e.page, how);
    if let Some(wanted) = &e.normals {
        expect("normals", wanted, check_status(g, "page-normals").unwrap_or("absent").to_string());
    }
    if let Some(wanted) = &e.normals_mistake {
        let got = page.and_then(|p| p.normals.iter().find(|m| !m.passed)).and_then(|m| m.mistake.clone());
        expect("normals mistake", wanted, got.unwrap_or_else(|| "none".into()));
    }
    if let Some(wanted) = &e.canvas {
        expect("canvas", wanted, check_status(g, "page-canvas").unwrap_or("absent").to_string());
    }
    if let Some(wanted) = &e.normals_function {
        expect("normals function", wanted, check_status(g, "page-normals-function").unwrap_or("absent").to_string());
    }
    if let Some(wanted) = &e.normal_matrix {
        expect("normal matrix", wanted, check_status(g, "page-normal-matrix").unwrap_or("absent").to_string());
    }
    if let Some(wanted) = &e.normal_matrix_mistake {
        let mistakes: Vec<String> =
            page.map(|p| p.normal_matrices.iter().filter_map(|m| m.mistake.clone()).collect()).unwrap_or_default();
        // A K never updated is `stale` when it is an earlier draw's K, `unchanged` when it was computed
        // from an M the page never drew with: both are the lecture's "computed once".
        let named = mistakes.iter().any(|m| m == wanted || (wanted == "stale" && m == "unchanged"));
        expect("normal matrix mistake", wanted, if named { wanted.clone() } else { format!("{mistakes:?}") });
    }
    if let Some(wanted) = &e.shaders {
        let rendered: Vec<_> = g.scenes.iter().filter(|s| !outcome::page::is_page_check(&s.scene)).collect();
        let passed = !rendered.is_empty() && rendered.iter().all(|s| s.status.passed());
        expect("shaders", wanted, if passed { "pass".into() } else { "fail".into() });
    }
    if let Some(wanted) = &e.shader_mistake {
        expect("shader mistake", wanted, g.hint.as_ref().map_or("none".into(), |h| h.id()));
    }
    out
}

#[test]
fn every_example_page_gets_the_verdicts_and_hints_expected() {
    let found = browser::find_chromium().is_ok();
    if !testkit::present(testkit::Need::Browser, found, "chromium is not on PATH") || !crate::common::have_gpu() {
        return;
    }
    let text = std::fs::read_to_string(pages().join("expected.toml")).expect("expected.toml");
    let expected: BTreeMap<String, Expectation> = toml::from_str(&text).expect("expected.toml reads");
    let folders: Vec<String> = std::fs::read_dir(pages())
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    for f in &folders {
        assert!(expected.contains_key(f), "examples/pages/{f} has no entry in expected.toml");
    }
    let entries: Vec<(&String, &Expectation)> = expected.iter().collect();
    // Two pages at a time: each is a browser and a render, on this machine's two cores.
    let results: Vec<(String, Graded)> = std::thread::scope(|scope| {
        let chunks: Vec<Vec<(&String, &Expectation)>> =
            [0, 1].map(|k| entries.iter().skip(k).step_by(2).copied().collect()).to_vec();
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                scope.spawn(move || {
                    chunk
                        .into_iter()
                        .map(|(folder, e)| {
                            let hostile = e.page == "timed-out";
                            let options = GradeOptions {
                                isolation: Isolation::InProcess,
                                // A page that never draws costs its limit: 4 s is plenty for one that does.
                                page: PageOptions {
                                    limit: Duration::from_secs(if hostile { 3 } else { 15 }),
                                    normals_function: Some("utils.calculateNormals".into()),
                                    ..PageOptions::default()
                                },
                                ..GradeOptions::new(PathBuf::new())
                            };
                            let path = pages().join(folder).join("index.html");
                            (folder.clone(), grade_file(&path, folder, &options))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().expect("a grading thread")).collect()
    });
    let mut wrong = Vec::new();
    for (folder, g) in &results {
        let page = g.page.as_ref();
        println!(
            "{folder:<26} {:<10} {:>5.2} s (browser {:.2} s, {}) {}",
            g.status.code(),
            g.seconds,
            page.map_or(0.0, |p| p.seconds),
            page.map_or("-", |p| p.ending.as_str()),
            g.summary.text
        );
        for s in g.scenes.iter().filter(|s| outcome::page::is_page_check(&s.scene)) {
            println!("    {:<20} {:<8} {}", s.scene, s.status.code(), s.message.text);
        }
        wrong.extend(differences(folder, &expected[folder], g));
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
