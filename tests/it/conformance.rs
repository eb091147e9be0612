//! Conformance on every adapter present: for every catalog scene × {Gouraud, Phong}, the GPU render of
//! the project's shader matches the CPU reference and the golden within the measured tolerance. And the
//! suite can fail: shaders with the classic mistakes are rejected on the scenes built to expose them.
//!
//! Every line printed and every failure names the adapter. Without an adapter the tests print one line
//! saying they were skipped and why, and pass — unless `SHADECHECK_REQUIRE_GPU=1` (set in CI).

use std::path::PathBuf;
use std::sync::OnceLock;

use grade::plan::Plan;
use grade::{conform, Expected, FlipPolicy, GlslAnswers, ShaderPair, Verdict};
use scene::{ReflectionModel, ShadingModel};

use crate::common::{adapters, root};

/// The reference renders and goldens of the whole catalog, rendered once for all tests of this file.
fn expected() -> &'static [Expected] {
    expected_in(ReflectionModel::Phong)
}

/// The reference renders of the whole catalog in reflection model `reflection` (and the goldens, which
/// hold Phong's), rendered at most once for all tests of this file.
fn expected_in(reflection: ReflectionModel) -> &'static [Expected] {
    static EXPECTED: [OnceLock<Vec<Expected>>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let slot = ReflectionModel::ALL.iter().position(|r| *r == reflection).expect("one of ALL");
    EXPECTED[slot].get_or_init(|| {
        let cases = golden::catalog_cases(&root().join("scenes")).expect("the catalog loads");
        Expected::prepare(cases, Some(&root().join("golden")), reflection).expect("the reference renders the catalog")
    })
}

fn artifacts() -> PathBuf {
    root().join("target").join("shadecheck")
}

/// The other reflection models, as `conform --reflection lambert|blinn-phong` runs them: the model
/// answers in that model pass every scene on every adapter against the live reference in it; and the
/// Phong answers fail a Lambert run (a highlight where the assignment wants none) and a Blinn–Phong one.
#[test]
fn the_model_answers_conform_in_every_reflection_model() {
    let Some(adapters) = adapters() else { return };
    let cases = golden::catalog_cases(&root().join("scenes")).expect("the catalog loads");
    for reflection in [ReflectionModel::Lambert, ReflectionModel::BlinnPhong] {
        let mut plan = Plan::project_in(cases.clone(), Some(root().join("golden")), reflection).unwrap();
        plan.perceptual = FlipPolicy::Never;
        assert_eq!(plan.glsl.len(), glsl::profile::INTERFACES.len(), "every interface's answers, in {reflection}");
        // The WGSL answers over the whole catalog; every interface's GLSL answers (which `conform
        // --reflection` runs over the whole catalog too) on a directional, a positional and a
        // many-light scene, to keep this test's time down.
        let glsl = std::mem::take(&mut plan.glsl);
        let report = plan.run(&adapters).unwrap();
        assert_eq!(report.results.len(), cases.len() * adapters.len());
        let few: Vec<_> = cases
            .iter()
            .filter(|c| ["directional-one", "positional-attenuation", "mixed-lights"].contains(&c.scene.as_str()))
            .cloned()
            .collect();
        let through_glsl = Plan { cases: few, glsl, ..plan.clone() };
        let glsl_report = through_glsl.run(&adapters).unwrap();
        assert_eq!(glsl_report.results.len(), through_glsl.rows_per_adapter() * adapters.len());
        let glsl_rows = glsl_report.results.iter().filter(|r| r.shader.starts_with("shaders/glsl/")).count();
        assert!(glsl_rows >= glsl::profile::INTERFACES.len() * 2 * adapters.len(), "{glsl_rows} GLSL rows");
        for r in report.results.iter().chain(&glsl_report.results) {
            assert!(r.verdict.passed(), "{} {} in {reflection} on {}: {:?}", r.shader, r.scene, r.adapter, r.verdict);
            assert_eq!(r.reflection, reflection.name());
            assert!(r.golden.is_none() && r.shader.ends_with(&format!("({reflection})")), "{r:?}");
        }
        // The contract's Phong answers, judged in this model: the highlight gives them away.
        plan.shaders = ShaderPair::project();
        let report = plan.run(&adapters).unwrap();
        let failed: Vec<&str> =
            report.results.iter().filter(|r| !r.verdict.passed()).map(|r| r.scene.as_str()).collect();
        println!("Phong answers judged in {reflection}: {} of {} rows fail", failed.len(), report.results.len());
        assert!(failed.len() >= 10 * adapters.len(), "{reflection}: only {failed:?} fail");
    }
}

/// What `shadecheck conform` runs — the same [`Plan`]: the WGSL answers and the GLSL ES answers of both
/// interfaces over the catalog, held to the reference and the goldens, on every adapter.
#[test]
fn project_shaders_conform_on_every_adapter() {
    let Some(adapters) = adapters() else { return };
    let cases = golden::catalog_cases(&root().join("scenes")).expect("the catalog loads");
    let mut plan = Plan::project(cases, Some(root().join("golden"))).unwrap_or_else(|e| panic!("{e}"));
    plan.artifacts = Some(artifacts().join("conform"));
    let report = plan.run(&adapters).expect("the reference renders the catalog and its goldens load");
    assert_eq!(report.results.len(), plan.rows_per_adapter() * adapters.len(), "one row per case, pair and adapter");
    // The book's positional interfaces draw their light unattenuated (glsl::defaults): a scene set so
    // differs from its golden, and is held to the live reference alone.
    let substituted = |shader: &str| {
        plan.glsl.iter().any(|g| {
            g.translated.substitutions.contains(&glsl::defaults::Substitution::Attenuation)
                && shader.starts_with(&format!("shaders/glsl/{}/", g.profile.name()))
        })
    };
    assert!(report.results.iter().any(|r| substituted(&r.shader)), "the book-point answers are judged");
    assert!(
        // A render judged by another of the contract's readings is not: the golden records the project's.
        report
            .results
            .iter()
            .all(|r| { r.golden.is_some() || r.reading.is_some() || !r.verdict.passed() || substituted(&r.shader) }),
        "every case is held to its golden (run `cargo run --release -- bless`)"
    );
    print!("{}", report.table());
    for r in &report.results {
        if let (Some(reference), Some(golden)) = (&r.reference, &r.golden) {
            println!(
                "{} {} {} on {} ({}): max error {:.3e} vs reference, {:.3e} vs golden; {} exempt pixels, {} of \
                 them covered by both, {} exempt and differing (worst {:.3e}), {} matching another surface",
                r.scene,
                r.model,
                r.shader,
                r.adapter,
                r.format,
                reference.max_error(),
                golden.max_error(),
                reference.exempt.total,
                reference.exempt_covered,
                reference.exempt_differing,
                reference.exempt_worst.as_ref().map_or(0.0, |p| p.error),
                reference.exempt_alternative
            );
        }
    }
    // The margin each tolerance keeps over the worst error observed on this run (README records it).
    for adapter in &adapters {
        let name = adapter.to_string();
        let ours: Vec<_> =
            report.results.iter().filter(|r| r.adapter == name).filter_map(|r| r.reference.as_ref()).collect();
        if let Some(worst) = ours.iter().max_by(|a, b| a.max_error().total_cmp(&b.max_error())) {
            println!(
                "{name}: worst max error {:.3e}; tolerance {} = {:.1e} is {:.1}x above it",
                worst.max_error(),
                worst.tolerance.name,
                worst.tolerance.max_abs,
                worst.tolerance.max_abs / worst.max_error().max(f32::MIN_POSITIVE)
            );
        }
    }
    assert!(report.passed(), "conformance failed:\n{}", report.table());
}

/// No pixel unchecked: on every adapter, a wrong colour put on one exempt pixel that both images cover (the
/// cube's creases and silhouette) fails the comparison as exempt and differing, while the render as drawn
/// passes, and so does one whose crease pixel shows the face on the other side.
#[test]
fn a_wrong_colour_on_an_exempt_pixel_is_caught() {
    let Some(adapters) = adapters() else { return };
    let cube = expected().iter().find(|e| e.case.scene == "cube" && e.case.model == ShadingModel::Phong).unwrap();
    let r = &cube.expected.reference;
    for adapter in &adapters {
        let gpu = gpu::Gpu::open(adapter).unwrap_or_else(|e| panic!("{adapter}: cannot open: {e}"));
        let (path, source) = shaders::model_answer(ShadingModel::Phong);
        let frame = &cube.case.frame;
        let render = gpu.render(frame, source, path, Some(frame.specialisation())).unwrap();
        let tolerance = grade::tolerance_for(render.format);
        let c = compare::compare_with(&r.image, &r.alternatives, &render.image, &r.mask, &tolerance).unwrap();
        assert!(c.passed() && c.exempt_covered > 0, "{adapter}: {c}");
        let covered = |p: [f32; 4]| p[3] >= compare::COVERAGE_ALPHA_THRESHOLD;
        let mut injected = 0;
        for i in (0..r.mask.flags.len()).filter(|&i| r.mask.flags[i] != 0) {
            if !(covered(r.image.pixels[i]) && covered(render.image.pixels[i])) {
                continue;
            }
            let mut wrong = render.image.clone();
            wrong.pixels[i][1] += 0.05;
            let c = compare::compare_with(&r.image, &r.alternatives, &wrong, &r.mask, &tolerance).unwrap();
            assert_eq!((c.over_tolerance, c.exempt_differing), (0, 1), "{adapter}: pixel {i}");
            assert!(!c.passed());
            let worst = c.exempt_worst.unwrap();
            assert_eq!(worst.y as usize * r.image.width as usize + worst.x as usize, i);
            injected += 1;
        }
        println!("{adapter}: cube phong, a wrong green on each of its {injected} covered exempt pixels is caught");
        assert_eq!(injected, c.exempt_covered);
        // A crease that flips shows the other face: allowed, with the reference's record of it, and only so.
        let (i, other) = r.alternatives[0];
        let mut flipped = render.image.clone();
        flipped.pixels[i as usize] = other;
        let c = compare::compare_with(&r.image, &r.alternatives, &flipped, &r.mask, &tolerance).unwrap();
        assert!(c.passed() && c.exempt_alternative == 1, "{adapter}: {c}");
        let c = compare::compare(&r.image, &flipped, &r.mask, &tolerance).unwrap();
        assert_eq!(c.exempt_differing, 1, "{adapter}: without the alternatives the other face is differing");
    }
}

#[test]
fn a_wrong_shader_is_rejected() {
    let Some(adapters) = adapters() else { return };
    // `exposed_by` promises 10x the widest tolerance (the GL one), so it holds on every adapter.
    const MIN_MARGIN: f32 = 10.0;
    let widest = grade::F16_TARGET_MAX_ABS.max(grade::F32_TARGET_MAX_ABS);
    let gpus: Vec<_> =
        adapters.iter().map(|a| gpu::Gpu::open(a).unwrap_or_else(|e| panic!("{a}: cannot open: {e}"))).collect();
    let mut failures = Vec::new();
    // Per mistake, per adapter: the smallest margin over its scenes and models, and where (for the summary).
    let mut least: Vec<(&str, Vec<(f32, String)>)> = Vec::new();
    for mistake in grade::mistakes::KNOWN {
        least.push((mistake.id, vec![(f32::INFINITY, String::new()); gpus.len()]));
        for (&model, &reflection) in mistake.models.iter().flat_map(|m| mistake.reflections.iter().map(move |r| (m, r)))
        {
            let (path, source) = shaders::model_answer_in(model, reflection);
            let wrong = mistake.apply(source).unwrap_or_else(|| panic!("{path} no longer takes {:?}", mistake.edits));
            let mut pair = ShaderPair::project_in(reflection);
            let slot = match model {
                ShadingModel::Gouraud => &mut pair.gouraud,
                ShadingModel::Phong => &mut pair.phong,
            };
            *slot = (format!("{path} with {}", mistake.id), wrong);
            // A mistake breaks the contract the specialisation assumes (ignores-light-count reads the
            // decoy slots, which a frame without lights gets no normals to light).
            pair.specialise = false;
            let case = format!("{model}, {reflection}");
            for scene in mistake.exposed_by_in(reflection) {
                let cases: Vec<&Expected> = expected_in(reflection)
                    .iter()
                    .filter(|e| e.case.scene == *scene && e.case.model == model)
                    .collect();
                assert_eq!(cases.len(), 1, "scene {scene} is in the catalog");
                let mut one = cases[0].clone();
                one.expected.golden = None;
                for (g, gpu) in gpus.iter().enumerate() {
                    let adapter = gpu.adapter().to_string();
                    // Verdicts and margins only: no failure images for the hundreds of failing cases.
                    let result = conform(std::slice::from_ref(&one), gpu, &pair, None, FlipPolicy::Never).remove(0);
                    // A NaN or infinite pixel is infinitely wrong (max_error covers finite pixels only).
                    let (error, non_finite, own) = match &result.reference {
                        Some(c) if c.non_finite > 0 => (f32::INFINITY, c.non_finite, c.tolerance.max_abs),
                        Some(c) => (c.max_error(), 0, c.tolerance.max_abs),
                        None => (f32::NAN, 0, f32::NAN),
                    };
                    let margin = error / widest;
                    println!(
                        "{} ({case}) on {adapter} ({scene}): {}, max error {error:.3e}{}, {:.0}x its tolerance \
                         {own:.0e}, margin {margin:.1}x over {widest:.0e}",
                        mistake.id,
                        result.verdict.label(),
                        if non_finite > 0 { format!(" (NaN/Inf in {non_finite} pixels)") } else { String::new() },
                        error / own,
                    );
                    if !matches!(result.verdict, Verdict::Fail { .. }) {
                        failures.push(format!(
                            "{adapter}: the shader with '{}' ({case}) was not rejected on {scene}: {:?}",
                            mistake.id, result.verdict
                        ));
                    } else if margin.is_nan() || margin < MIN_MARGIN {
                        failures.push(format!(
                            "{adapter}: '{}' ({case}) on {scene}: max error {error:.3e} is only {margin:.1}x the \
                             tolerance {widest:.0e}, under {MIN_MARGIN}x: this scene does not expose it; fix \
                             exposed_by in crates/grade/src/mistakes.rs",
                            mistake.id
                        ));
                    }
                    let smallest = &mut least.last_mut().expect("pushed above").1[g];
                    if smallest.1.is_empty() || margin.is_nan() || margin < smallest.0 {
                        *smallest = (margin, format!("{scene} {case}"));
                    }
                }
            }
        }
    }
    println!("smallest margin of each mistake over the tolerance {widest:.0e}, per adapter:");
    for (g, gpu) in gpus.iter().enumerate() {
        println!("  [{g}] {}", gpu.adapter());
    }
    for (id, per_adapter) in &least {
        let cells: Vec<String> =
            per_adapter.iter().enumerate().map(|(g, (m, case))| format!("[{g}] {m:>7.1}x ({case})")).collect();
        println!("  {id:28} {}", cells.join("  "));
    }
    assert!(failures.is_empty(), "{} case(s) failed:\n{}", failures.len(), failures.join("\n"));
}

/// The two model answers must light identically: their `shade` functions are the same text, so a fix
/// to one cannot silently miss the other.
#[test]
fn both_shaders_share_one_colour_equation() {
    let shade_fn = |source: &str| {
        let start = source.find("fn shade(").expect("a shade function");
        let end = source[start..].find("\n}\n").expect("its end") + start;
        source[start..end].to_string()
    };
    assert_eq!(
        shade_fn(shaders::GOURAUD_WGSL),
        shade_fn(shaders::PHONG_WGSL),
        "shaders/gouraud.wgsl and shaders/phong.wgsl differ in fn shade"
    );
}

/// The contract accepts three Phong readings; a shader following either of the two the project's own
/// does not follow passes every Phong case, and where the readings differ (non-uniform scale) the
/// verdict names the reading it matched.
#[test]
fn the_other_phong_readings_are_accepted() {
    let Some(adapters) = adapters() else { return };
    let (path, source) = shaders::model_answer(ShadingModel::Phong);
    let vertex_line = "out.normal = normalize(transforms.normal_matrix * vertex.normal);";
    let fragment_call = "shade(in.eye_position, normalize(in.normal))";
    assert!(source.contains(vertex_line) && source.contains(fragment_call), "{path} changed: update this test");
    let readings = [
        ("unnormalized", source.replace(vertex_line, "out.normal = transforms.normal_matrix * vertex.normal;")),
        (
            "object-space",
            source
                .replace(vertex_line, "out.normal = vertex.normal;")
                .replace(fragment_call, "shade(in.eye_position, normalize(transforms.normal_matrix * in.normal))"),
        ),
    ];
    let phong: Vec<Expected> = expected().iter().filter(|e| e.case.model == ShadingModel::Phong).cloned().collect();
    for (reading, wgsl) in readings {
        let mut pair = ShaderPair::project();
        pair.phong = (format!("{path} ({reading} reading)"), wgsl);
        pair.specialise = false;
        for adapter in &adapters {
            let gpu = gpu::Gpu::open(adapter).unwrap();
            let results = conform(&phong, &gpu, &pair, Some(&artifacts().join("readings")), FlipPolicy::OnFailure);
            for r in &results {
                assert!(r.verdict.passed(), "{adapter}: {} with the {reading} reading: {:?}", r.scene, r.verdict);
            }
            let scaled = results.iter().find(|r| r.scene == "non-uniform-scale").unwrap();
            println!(
                "{reading} reading on {adapter}: all Phong cases pass; non-uniform-scale matched {:?}",
                scaled.reading
            );
            // K is constant over a draw, so K·(interpolated n) = interpolated (K·n): the two readings are
            // the same function and either name may be reported; what matters is that a non-default
            // reading was needed and found.
            assert!(
                scaled.reading.is_some(),
                "{adapter}: the {reading} reading matched the default on non-uniform-scale"
            );
        }
    }
}

/// The project's GLSL ES answers (every interface), translated into the contract, cover exactly the
/// pixels the WGSL answers cover, at the depths they have: the GL clip-space remap after the student's
/// vertex stage (z' = (z + w) / 2 of the GL matrix D⁻¹·P) gives back the contract's coverage and
/// occlusion. (That they conform, on every scene their interface can draw, is the plan's, above.)
#[test]
fn glsl_model_answers_cover_what_the_wgsl_ones_cover() {
    let Some(adapters) = adapters() else { return };
    for adapter in &adapters {
        let gpu = gpu::Gpu::open(adapter).unwrap_or_else(|e| panic!("{adapter}: cannot open: {e}"));
        for profile in glsl::profile::INTERFACES {
            let answers = GlslAnswers::of(profile).unwrap_or_else(|e| panic!("{e}"));
            let pair = &answers.pair;
            let cases: Vec<Expected> = expected().iter().filter(|e| answers.draws(&e.case.frame)).cloned().collect();
            // Book: 9 scenes with one directional light and ambient-only; book-point: 6 with one
            // positional light and ambient-only; lights: all 21; each in both models.
            let drawn = match profile {
                glsl::Profile::Book | glsl::Profile::BookObjectCamera | glsl::Profile::Three => 20,
                glsl::Profile::BookPoint | glsl::Profile::BookPointObject | glsl::Profile::WebglFundamentals => 14,
                glsl::Profile::Lights => 42,
            };
            assert_eq!(cases.len(), drawn, "{profile:?}");
            for e in &cases {
                let (path, glsl_wgsl) = pair.for_model(e.case.model);
                let (wgsl_path, wgsl) = shaders::model_answer(e.case.model);
                let spec = Some(e.case.frame.specialisation());
                let ours = gpu.render(&e.case.frame, glsl_wgsl, path, None).expect("the GLSL answer renders");
                let theirs = gpu.render(&e.case.frame, wgsl, wgsl_path, spec).expect("the WGSL answer renders");
                let covered = |i: &framebuffer::Image| i.pixels.iter().map(|p| p[3] != 0.0).collect::<Vec<_>>();
                assert_eq!(
                    covered(&ours.image),
                    covered(&theirs.image),
                    "{path} covers other pixels than {wgsl_path} on {} ({adapter})",
                    e.case.scene
                );
            }
        }
    }
}
