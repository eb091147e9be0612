//! The example submissions in `examples/submissions/`: one folder per "student", each a model answer
//! with one known mistake made (so every catalog mistake has one), the other model handed in, and
//! correct answers in other styles. `expected.toml` says what grading each must give; this test
//! grades them all and holds the grader to it — every mistake rejected *and* named, no hint for a
//! correct one. `UPDATE_EXAMPLES=1 cargo test --test it examples::` rewrites the mistake files after the
//! model answers or the catalog of mistakes changed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use grade::grader::{grade_file, GradeOptions, Isolation};
use grade::mistakes::KNOWN;
use grade::mistakes_glsl::GLSL_KNOWN;
use grade::Status;
use scene::{ReflectionModel, ShadingModel};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/submissions")
}

#[derive(serde::Deserialize, Debug)]
struct Expectation {
    status: String,
    hint: Option<String>,
    /// The assignment's reflection model (`grade --reflection`); Phong, the contract's, when absent.
    #[serde(default)]
    reflection: Option<String>,
    /// The GLSL ES interface named (`grade --interface`); recognised from the declarations when absent.
    #[serde(default)]
    interface: Option<String>,
    /// The failing scenes whose note says a WebGL canvas would hide the difference (none when absent).
    #[serde(default)]
    hidden_on_canvas: Vec<String>,
}

/// The examples with two known mistakes at once: (folder, the mistakes in the catalog's order, as the
/// hint names them), each made in the Phong model answer.
const PAIRS: &[(&str, &str, &str)] =
    &[("ambient-missing-and-specular-unguarded", "specular-unguarded", "ambient-missing")];

/// `(folder, file, contents)` of every example generated from a mistake.
fn generated() -> Vec<(String, String, String)> {
    let templates = ShadingModel::ALL.map(|model| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("templates/{}.wgsl", model.name()));
        let template = std::fs::read_to_string(path).expect("the template exists");
        (format!("template-{}", model.name()), format!("{}.wgsl", model.name()), template)
    });
    // The model answers in the other reflection models, as a Lambert or Blinn–Phong assignment's
    // correct submissions.
    let correct = [ReflectionModel::Lambert, ReflectionModel::BlinnPhong].into_iter().flat_map(|reflection| {
        ShadingModel::ALL.map(|model| {
            let (_, answer) = shaders::model_answer_in(model, reflection);
            let header = format!(
                "// Example submission: the model answer of a {reflection} assignment \
                 (`shadecheck grade --reflection {reflection}`).\n"
            );
            (format!("correct-{reflection}"), format!("{}.wgsl", model.name()), header + answer)
        })
    });
    KNOWN
        .iter()
        .map(|m| {
            let model = m.models[m.models.len() - 1];
            let reflection = reflection_of(m);
            let (_, answer) = shaders::model_answer_in(model, reflection);
            let source = m.apply(answer).expect("the mistake applies to its model answer");
            let assignment = match reflection {
                ReflectionModel::Phong => String::new(),
                r => format!(" in a {r} assignment (`shadecheck grade --reflection {r}`)"),
            };
            let header = format!(
                "// Example submission with one known mistake{assignment}: {} (see \
                 crates/outcome/locales/en/mistakes.ftl).\n",
                m.id
            );
            (m.id.to_string(), format!("{}.wgsl", model.name()), header + &source)
        })
        .chain(PAIRS.iter().map(|&(folder, first, second)| {
            let known = |id: &str| KNOWN.iter().find(|m| m.id == id).expect("a known mistake");
            let (_, answer) = shaders::model_answer_in(ShadingModel::Phong, ReflectionModel::Phong);
            let source = known(first).combined_with(known(second), answer).expect("the two edits combine");
            let header = format!(
                "// Example submission with two known mistakes at once: {first} and {second} (see \
                 crates/outcome/locales/en/mistakes.ftl); the hint names both.\n"
            );
            (folder.to_string(), "phong.wgsl".to_string(), header + &source)
        }))
        .chain(correct)
        .chain(templates)
        .chain(GLSL_KNOWN.iter().flat_map(|m| {
            let sources = m.apply().expect("the mistake applies to its GLSL model answer");
            let header = format!(
                "// Example submission with one known mistake: {} (see crates/grade/src/mistakes_glsl.rs).\n",
                m.id
            );
            let model = m.model.name();
            // `#version 300 es` must stay the first line (WebGL 2 and glslang insist).
            let with_header = |text: String| match text.split_once('\n') {
                Some((first, rest)) if first.starts_with("#version") => format!("{first}\n{header}{rest}"),
                _ => header.clone() + &text,
            };
            [("vert", sources.vertex.text), ("frag", sources.fragment.text)]
                .map(|(ext, text)| (m.example_name(), format!("{model}.{ext}"), with_header(text)))
        }))
        .collect()
}

/// The reflection model a mistake's example is written and graded in: the contract's where the mistake
/// can be made in it, else the first it can be made in.
fn reflection_of(m: &grade::mistakes::Mistake) -> ReflectionModel {
    if m.reflections.contains(&ReflectionModel::Phong) {
        ReflectionModel::Phong
    } else {
        m.reflections[0]
    }
}

/// The file of `folder` that holds its `model` submission: `<model>.wgsl`, `.vert` (with its `.frag`)
/// or `.html`.
fn submission(folder: &str, model: ShadingModel) -> Option<PathBuf> {
    ["wgsl", "vert", "html"]
        .iter()
        .map(|ext| examples().join(folder).join(format!("{}.{ext}", model.name())))
        .find(|p| p.exists())
}

#[test]
fn every_mistake_has_a_current_example_and_an_expectation() {
    let update = std::env::var("UPDATE_EXAMPLES").is_ok_and(|v| v == "1");
    let expected: BTreeMap<String, Expectation> =
        toml::from_str(&std::fs::read_to_string(examples().join("expected.toml")).unwrap()).unwrap();
    for (folder, file, contents) in generated() {
        let path = examples().join(&folder).join(&file);
        if update {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &contents).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == contents,
            "{} is not current: run UPDATE_EXAMPLES=1 cargo test --test it examples::",
            path.display()
        );
        let e = expected.get(&folder).unwrap_or_else(|| panic!("expected.toml has no [{folder}]"));
        let pair = PAIRS.iter().find(|p| p.0 == folder).map(|p| format!("{}+{}", p.1, p.2));
        let own = match folder.strip_prefix("glsl-") {
            _ if pair.is_some() => pair.as_deref(),
            _ if folder.starts_with("template-") => Some("unfinished"),
            _ if folder.starts_with("correct-") => None,
            Some(rest) => Some(GLSL_KNOWN.iter().find(|m| m.example_name() == folder).map_or(rest, |m| m.id)),
            None => Some(folder.as_str()),
        };
        assert_eq!(e.hint.as_deref(), own, "[{folder}] must expect its own hint");
        let reflection = KNOWN
            .iter()
            .find(|m| m.id == folder)
            .map(reflection_of)
            .or_else(|| folder.strip_prefix("correct-").and_then(ReflectionModel::from_name));
        let named = e.reflection.as_deref().map_or(Some(ReflectionModel::Phong), ReflectionModel::from_name);
        if let Some(reflection) = reflection {
            assert_eq!(named, Some(reflection), "[{folder}] must say reflection = \"{reflection}\"");
        }
    }
    for folder in expected.keys() {
        assert!(examples().join(folder).is_dir(), "expected.toml names {folder}, which is not in examples/submissions");
    }
}

#[test]
fn every_example_gets_its_expected_verdict_and_hint() {
    if !crate::common::have_gpu() {
        return;
    }
    let expected: BTreeMap<String, Expectation> =
        toml::from_str(&std::fs::read_to_string(examples().join("expected.toml")).unwrap()).unwrap();
    // Two at a time: the CPU reference of one overlaps the other's GPU draws.
    let work: Vec<(&String, &Expectation, ShadingModel)> = expected
        .iter()
        .flat_map(|(folder, e)| ShadingModel::ALL.into_iter().map(move |m| (folder, e, m)))
        .filter(|(folder, _, m)| submission(folder, *m).is_some())
        .collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let failures = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                let Some(&(folder, e, model)) = work.get(k) else { break };
                if let Some(f) = grade_one(folder, e, model) {
                    failures.lock().unwrap().push(f);
                }
            });
        }
    });
    // ~0.8 GB of renders: worth nothing once every example is graded.
    let _ = std::fs::remove_dir_all(mistake_cache());
    let failures = failures.into_inner().unwrap();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The known mistakes' renders, shared by every example this process grades.
fn mistake_cache() -> &'static std::path::Path {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("shadecheck-examples-cache-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    })
}

/// Grades one example; `Some(why)` when it does not get what `expected.toml` says.
fn grade_one(folder: &str, e: &Expectation, model: ShadingModel) -> Option<String> {
    let path = submission(folder, model).expect("only folders with a submission are graded");
    // A GLSL mistake's example is graded on the first two scenes that expose the mistake (the WGSL examples
    // already cover the rest of the catalog; this keeps the test's time down).
    let only_scenes = GLSL_KNOWN
        .iter()
        .find(|m| m.example_name() == folder)
        .and_then(|m| KNOWN.iter().find(|k| k.id == m.id))
        .map(|k| k.exposed_by.iter().take(2).map(|s| s.to_string()).collect())
        .unwrap_or_default();
    let reflection = e.reflection.as_deref().map_or(Some(ReflectionModel::Phong), ReflectionModel::from_name);
    let Some(reflection) = reflection else {
        return Some(format!("[{folder}]: no reflection model {:?}", e.reflection));
    };
    // A built-in's name, or the instructor's interface file in the example's folder.
    let interface = match e.interface.as_deref() {
        None => None,
        Some(n) => match glsl::interface_file::resolve_in(n, path.parent().unwrap_or(&path)) {
            Ok(i) => Some(i),
            Err(why) => return Some(format!("[{folder}]: no interface {n:?}: {why}")),
        },
    };
    let options = GradeOptions {
        expect: Some(model),
        reflection,
        interface,
        only_scenes,
        // The verdicts and hints are what this test checks; writing every failing scene's images would
        // cost more than grading.
        images: None,
        isolation: Isolation::InProcess,
        // As a class batch does: each known mistake is rendered once per scene, not once per example.
        cache: Some(mistake_cache().to_path_buf()),
        ..GradeOptions::new(PathBuf::new())
    };
    let graded = grade_file(&path, folder, &options);
    let hint = graded.hint.as_ref().map(|h| h.id());
    println!(
        "{folder}/{}: {} {} hint {:?} ({:?}, distance {:.2e} vs {:.2e}) in {:.2} s",
        model.name(),
        graded.status.code(),
        graded.summary.text,
        hint,
        graded.hint.as_ref().map(|h| h.confidence.as_str()),
        graded.hint.as_ref().map_or(0.0, |h| h.distance),
        graded.hint.as_ref().map_or(0.0, |h| h.reference_distance),
        graded.seconds,
    );
    if graded.status == Status::Passed && graded.hint.is_some() {
        return Some(format!("{folder}: a passing submission got a hint"));
    }
    let named = hint == e.hint
        || graded.hint.as_ref().is_some_and(|h| e.hint.as_ref().is_some_and(|want| h.equivalent.contains(want)));
    let hidden: Vec<String> =
        graded.scenes.iter().filter(|s| s.hidden_on_canvas.is_some()).map(|s| s.scene.clone()).collect();
    if hidden != e.hidden_on_canvas {
        return Some(format!(
            "{folder}/{}: the scenes a canvas would hide are {hidden:?}, expected {:?}",
            model.name(),
            e.hidden_on_canvas
        ));
    }
    (graded.status.code() != e.status || !named).then(|| {
        format!(
            "{folder}/{}: expected {} with hint {:?}, got {} with {:?}",
            model.name(),
            e.status,
            e.hint,
            graded.status.code(),
            hint
        )
    })
}
