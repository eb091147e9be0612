//! Graded submissions as the grader makes them, for the tests: a passing one, a failing one with a hint
//! and real images, a rejected one with problems, a tool error, and one full of hostile text.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use framebuffer::{write_rgba16_png, Image};
use outcome::{
    Diagnosis, Graded, Hint, Lang, Location, Message, NonFinite, Problem, SceneImages, SceneResult, SceneStatus, Stage,
    Status, Text, SCHEMA_VERSION,
};

/// The linear colour of the test reference image, and its sRGB code as a browser must show it.
pub const REFERENCE_LINEAR: [f32; 4] = [0.05, 0.5, 1.0, 1.0];
pub const REFERENCE_SRGB: [u8; 3] = [63, 188, 255];
/// The submission's, likewise.
pub const SUBMISSION_LINEAR: [f32; 4] = [1.0, 0.5, 0.05, 1.0];
pub const SUBMISSION_SRGB: [u8; 3] = [255, 188, 63];
/// The 8-bit heat map's colour (kept as is).
pub const DIFF_RGB: [u8; 3] = [240, 120, 0];

/// A fresh, empty scratch folder.
pub fn scratch(name: &str) -> PathBuf {
    testkit::scratch(&format!("report-{name}"))
}

fn text(message: Message) -> Text {
    Text::new(message, Lang::En)
}

/// Writes the three images of a failed scene into `dir`: 16-bit linear reference and submission, and
/// an 8-bit heat map, each `size` × `size`, solid colours.
pub fn write_images(dir: &Path, stem: &str, size: u32) -> SceneImages {
    std::fs::create_dir_all(dir).unwrap();
    let images = SceneImages {
        reference: dir.join(format!("{stem}.expected.png")),
        submission: dir.join(format!("{stem}.actual.png")),
        diff: dir.join(format!("{stem}.diff.png")),
    };
    write_rgba16_png(&images.reference, &Image::new(size, size, REFERENCE_LINEAR)).unwrap();
    write_rgba16_png(&images.submission, &Image::new(size, size, SUBMISSION_LINEAR)).unwrap();
    let [r, g, b] = DIFF_RGB;
    image::RgbaImage::from_pixel(size, size, image::Rgba([r, g, b, 255])).save(&images.diff).unwrap();
    images
}

/// A passing scene.
pub fn pass_scene(scene: &str, model: &str) -> SceneResult {
    SceneResult {
        scene: scene.to_string(),
        description: format!("the {scene} scene"),
        model: model.to_string(),
        status: SceneStatus::Pass,
        max_error: Some(1.2e-3),
        rmse: Some(2.0e-4),
        tolerance: Some(4.0e-3),
        compared: 16_000,
        exempt: 120,
        exempt_differing: 0,
        exempt_worst: None,
        worst_pixel: Some((31, 12)),
        non_finite: None,
        reading: None,
        points: 1.0,
        max_points: 1.0,
        message: text(Message::new("scene-pass").arg("error", "1.20e-3").arg("tolerance", "4.00e-3")),
        images: None,
        seconds: 0.031,
        ill_conditioned: None,
        hidden_on_canvas: None,
    }
}

/// A failing scene, with `images` if given.
pub fn fail_scene(scene: &str, model: &str, images: Option<SceneImages>) -> SceneResult {
    SceneResult {
        status: SceneStatus::Fail,
        max_error: Some(0.248),
        rmse: Some(0.061),
        worst_pixel: Some((40, 22)),
        non_finite: Some(NonFinite { count: 3, first: (7, 9) }),
        points: 0.0,
        message: text(
            Message::new("scene-fail")
                .arg("error", "2.48e-1")
                .arg("x", 40u32)
                .arg("y", 22u32)
                .arg("ratio", "62")
                .arg("tolerance", "4.00e-3"),
        ),
        images,
        seconds: 0.087,
        ..pass_scene(scene, model)
    }
}

fn base(student: &str, status: Status) -> Graded {
    Graded {
        schema: SCHEMA_VERSION,
        tool_version: "0.1.0".to_string(),
        student: student.to_string(),
        file: format!("submissions/{student}/phong.wgsl"),
        expected_model: Some("phong".to_string()),
        judged_model: Some("phong".to_string()),
        reflection: "phong".to_string(),
        assignment: None,
        status,
        stage: Stage::Render,
        problems: Vec::new(),
        scenes: Vec::new(),
        score: 0.0,
        max_score: 0.0,
        hint: None,
        summary: text(Message::new("summary-passed")),
        adapter: Some("vulkan/llvmpipe (LLVM 19.1.7, 256 bits)/Mesa 25.0.7".to_string()),
        lang: Lang::En,
        seconds: 0.412,
        language: None,
        notes: Vec::new(),
        skipped: Vec::new(),
        page: None,
    }
}

fn summary(id: &str, passed: usize, total: usize, score: f64, max: f64) -> Text {
    text(Message::new(id).arg("passed", passed).arg("total", total).arg("score", score).arg("max", max))
}

/// Every scene passes.
pub fn passing(student: &str) -> Graded {
    let scenes = vec![
        pass_scene("flat-quad", "phong"),
        pass_scene("non-uniform-scale", "phong"),
        pass_scene("two-lights", "phong"),
    ];
    Graded {
        scenes,
        score: 3.0,
        max_score: 3.0,
        summary: summary("summary-passed", 3, 3, 3.0, 3.0),
        ..base(student, Status::Passed)
    }
}

/// One scene passes, one fails (with images when `images` is given), and a hint names the mistake.
pub fn failing_with_hint(student: &str, images: Option<SceneImages>) -> Graded {
    let scenes = vec![pass_scene("flat-quad", "phong"), fail_scene("non-uniform-scale", "phong", images)];
    let hint = Hint {
        diagnosis: Diagnosis::Mistake { id: "normal-by-modelview".to_string() },
        distance: 1.1e-3,
        reference_distance: 6.2e-2,
        confidence: "sure".to_string(),
        scenes: vec!["non-uniform-scale".to_string(), "sheared-sphere".to_string()],
        region: Some("lit-side".to_string()),
        name: text(Message::new("mistake-normal-by-modelview-name")),
        advice: text(Message::new("mistake-normal-by-modelview-hint")),
        runners_up: vec![("normal-not-normalized".to_string(), 2.3e-2), ("phong-not-renormalized".to_string(), 4.0e-2)],
        equivalent: Vec::new(),
    };
    Graded {
        scenes,
        score: 1.0,
        max_score: 2.0,
        hint: Some(hint),
        summary: summary("summary-failed", 1, 2, 1.0, 2.0),
        seconds: 0.87,
        ..base(student, Status::Failed)
    }
}

/// Rejected at validation: one problem with a location, the source line and naga's diagnostic.
pub fn rejected(student: &str) -> Graded {
    let file = format!("submissions/{student}/phong.wgsl");
    let problem = Problem {
        stage: Stage::Validate,
        message: text(
            Message::new("validate-error")
                .arg("file", file.as_str())
                .arg("line", 12u32)
                .arg("column", 14u32)
                .arg("what", "no definition in scope for identifier: `nromal`"),
        ),
        location: Some(Location {
            file: file.clone(),
            line: 12,
            column: 14,
            source_line: "\tlet n = K * nromal;".to_string(),
        }),
        detail: Some("error: no definition in scope for identifier: `nromal`\n   ┌─ phong.wgsl:12:14".to_string()),
    };
    let interface = Problem {
        stage: Stage::Validate,
        message: text(Message::new("interface-problem").arg("file", file.as_str()).arg("what", "fs_main is missing")),
        location: None,
        detail: None,
    };
    let first = problem.message.text.clone();
    Graded {
        stage: Stage::Validate,
        judged_model: None,
        problems: vec![problem, interface],
        max_score: 3.0,
        summary: text(Message::new("summary-rejected").arg("count", 2u32).arg("first", first)),
        adapter: None,
        seconds: 0.02,
        ..base(student, Status::Rejected)
    }
}

/// The tool failed before any scene.
pub fn tool_error(student: &str) -> Graded {
    Graded {
        judged_model: None,
        summary: text(Message::new("summary-tool-error").arg("what", "no adapter")),
        adapter: None,
        max_score: 3.0,
        ..base(student, Status::ToolError)
    }
}

/// The text of a hostile submission: quotes, markup, an ampersand, accents, a newline, controls.
pub const HOSTILE: &str = "Zoë \"O'Brien\" <script>alert('x')</script> & co\nline two\u{7}\u{202E}";

/// A failing submission whose every text is [`HOSTILE`].
pub fn hostile() -> Graded {
    let mut g = failing_with_hint(HOSTILE, None);
    g.file = HOSTILE.to_string();
    g.summary.text = HOSTILE.to_string();
    g.adapter = Some(HOSTILE.to_string());
    for scene in &mut g.scenes {
        scene.scene = HOSTILE.to_string();
        scene.description = HOSTILE.to_string();
        scene.message.text = HOSTILE.to_string();
        scene.reading = Some(HOSTILE.to_string());
    }
    if let Some(hint) = &mut g.hint {
        hint.name.text = HOSTILE.to_string();
        hint.advice.text = HOSTILE.to_string();
    }
    g.problems = rejected("x").problems;
    for p in &mut g.problems {
        p.message.text = HOSTILE.to_string();
        p.detail = Some(HOSTILE.to_string());
        if let Some(l) = &mut p.location {
            l.file = HOSTILE.to_string();
            l.source_line = HOSTILE.to_string();
        }
    }
    g
}

/// Asserts that every key of `ours` is a key the platform documents (`documented`, its example), with a
/// value of the same JSON type, recursively; arrays are held to the union of the documented elements.
pub fn assert_shape(ours: &serde_json::Value, documented: &serde_json::Value, path: &str) {
    use serde_json::Value;
    match (ours, documented) {
        // An empty documented object is free-form (Gradescope's `extra_data`: any JSON the grader keeps).
        (Value::Object(_), Value::Object(d)) if d.is_empty() => {}
        (Value::Object(o), Value::Object(d)) => {
            for (key, value) in o {
                let Some(doc) = d.get(key) else { panic!("{path}.{key} is not a documented field") };
                assert_shape(value, doc, &format!("{path}.{key}"));
            }
        }
        (Value::Array(o), Value::Array(d)) => {
            assert!(!d.is_empty(), "{path}: the documented example has no element to hold ours to");
            let mut union = serde_json::Map::new();
            for element in d {
                match element {
                    Value::Object(m) => {
                        for (k, v) in m {
                            union.entry(k.clone()).or_insert(v.clone());
                        }
                    }
                    other => {
                        for element in o {
                            assert_shape(element, other, &format!("{path}[]"));
                        }
                        return;
                    }
                }
            }
            let union = Value::Object(union);
            for element in o {
                assert_shape(element, &union, &format!("{path}[]"));
            }
        }
        (Value::String(_), Value::String(_))
        | (Value::Number(_), Value::Number(_))
        | (Value::Bool(_), Value::Bool(_)) => {}
        _ => panic!("{path}: {ours} is not of the documented type of {documented}"),
    }
}

/// The fixture `name` in tests/fixtures.
pub fn fixture(name: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name)).unwrap()
}
