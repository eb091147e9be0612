//! The GLSL front end on the variations students write (every one must translate into the contract)
//! and on every mistake of the interface (each with its problem, at its line and column).

use glsl::answers::answer;
use glsl::{front_end, GlslProblem, Profile, Sources, Stage, StageSource};
use scene::ShadingModel;

fn pair(vertex: &str, fragment: &str) -> Sources {
    Sources {
        vertex: StageSource::file(Stage::Vertex, "s.vert", vertex.to_string()),
        fragment: StageSource::file(Stage::Fragment, "s.frag", fragment.to_string()),
    }
}

fn book_phong() -> (String, String) {
    let a = answer(Profile::Book, ShadingModel::Phong);
    (a.vertex.to_string(), a.fragment.to_string())
}

/// The translation of `sources`, validated and held to the WGSL contract.
fn translates(sources: &Sources) -> glsl::Translated {
    let t = front_end(sources).unwrap_or_else(|p| panic!("{p:#?}"));
    let validated = shaders::validate(&t.wgsl, "t.wgsl").unwrap_or_else(|e| panic!("{e}\n{}", t.wgsl));
    let problems = shaders::check_interface(&shaders::interface(&validated.module));
    assert!(problems.is_empty(), "{problems:?}\n{}", t.wgsl);
    t
}

/// The only problem of `sources`, which must be `id`.
fn one_problem(sources: &Sources, id: &str) -> GlslProblem {
    let problems = front_end(sources).expect_err("rejected");
    assert_eq!(problems.len(), 1, "{problems:#?}");
    assert_eq!(problems[0].id, id, "{problems:#?}");
    problems[0].clone()
}

fn line_of(text: &str, needle: &str) -> u32 {
    text.lines().position(|l| l.contains(needle)).expect("the needle is in the text") as u32 + 1
}

#[test]
fn variations_of_the_books_style_translate() {
    let (v, f) = book_phong();
    // Several names in one statement, colours as vec3, uNMatrix as mat3, comments before everything.
    let f2 = f
        .replace(
            "uniform vec4 uLightAmbient;\nuniform vec4 uLightDiffuse;",
            "uniform vec4 uLightAmbient, uLightDiffuse;",
        )
        .replace("uniform vec4 uMaterialSpecular;", "uniform vec3 uMaterialSpecular;")
        .replace("uMaterialSpecular * specular;", "vec4(uMaterialSpecular, 1.0) * specular;");
    let v2 = format!(
        "/* a student's header */\n{}",
        v.replace("uniform mat4 uNMatrix;", "uniform mat3 uNMatrix;")
            .replace("vec3(uNMatrix * vec4(aVertexNormal, 1.0))", "uNMatrix * aVertexNormal")
    );
    assert_ne!(f2, f);
    let t = translates(&pair(&v2, &f2));
    assert_eq!((t.interface.name.as_str(), t.versions), ("book", ["GLSL ES 1.00", "GLSL ES 1.00"]));
    assert!(t.notes.is_empty());
}

#[test]
fn webgl2_with_layout_locations_and_an_ambient_only_shader_translate() {
    let a = answer(Profile::Lights, ShadingModel::Phong);
    let v = a.vertex.replace("in vec3 aVertexNormal;", "layout(location = 7) in vec3 aVertexNormal;");
    assert_eq!(translates(&pair(&v, a.fragment)).interface.name, "lights");
    // No light at all: the book's interface (nothing of the lights profile is declared).
    let v = "attribute vec3 aVertexPosition;\nuniform mat4 uMVMatrix, uPMatrix;\n\
             void main() { gl_Position = uPMatrix * uMVMatrix * vec4(aVertexPosition, 1.0); }\n";
    let f = "precision mediump float;\nuniform vec4 uLightAmbient;\nuniform vec4 uMaterialAmbient;\n\
             void main() { gl_FragColor = uLightAmbient * uMaterialAmbient; }\n";
    let t = translates(&pair(v, f));
    assert_eq!(t.interface.name, "book");
    // `mediump` is noted at its place, not rejected; then what the interface leaves out.
    let ids: Vec<&str> = t.notes.iter().map(|n| n.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "mediump",
            "default-material-diffuse",
            "default-material-specular",
            "default-light-diffuse",
            "default-light-specular"
        ]
    );
    let at = t.notes[0].at.as_ref().unwrap();
    assert_eq!((t.notes[0].id.as_str(), at.line, at.column), ("mediump", 1, 11));
}

#[test]
fn a_name_outside_the_interface_is_named_with_the_nearest_one() {
    let (v, f) = book_phong();
    let f = f
        .replace("uniform vec4 uLightSpecular;", "uniform vec4 uLightSpecualr;")
        .replace("Is = uLightSpecular *", "Is = uLightSpecualr *");
    let p = one_problem(&pair(&v, &f), "unknown-uniform-near");
    assert_eq!(
        (p.get("name"), p.get("nearest"), p.get("profile")),
        (Some("uLightSpecualr"), Some("uLightSpecular"), Some("book"))
    );
    let at = p.at.unwrap();
    assert_eq!((at.file.as_str(), at.line, at.column), ("s.frag", line_of(&f, "uLightSpecualr;"), 14));
}

#[test]
fn wrong_types_and_misplaced_declarations_are_each_reported() {
    let (v, f) = book_phong();
    let p = one_problem(
        &pair(
            &v,
            &f.replace("uniform float uShininess;", "uniform int uShininess;")
                .replace("uShininess);", "float(uShininess));"),
        ),
        "uniform-type",
    );
    assert_eq!((p.get("declared"), p.get("expected")), (Some("int"), Some("float")));
    let p = one_problem(
        &pair(
            &v.replace("attribute vec3 aVertexNormal;", "attribute vec4 aVertexNormal;")
                .replace("vec4(aVertexNormal, 1.0)", "aVertexNormal"),
            &f,
        ),
        "attribute-type",
    );
    assert_eq!(p.get("name"), Some("aVertexNormal"));
    let p = one_problem(
        &pair(
            &v.replace("attribute vec3 aVertexPosition;", "attribute vec3 aPosition;")
                .replace("vec4(aVertexPosition, 1.0)", "vec4(aPosition, 1.0)"),
            &f,
        ),
        "unknown-attribute",
    );
    assert_eq!(p.get("name"), Some("aPosition"));
}

#[test]
fn varyings_must_pair_by_name_and_type() {
    let (v, f) = book_phong();
    // glslang's link of two ES 1.00 stages does not check varyings: the grader does, at the fragment's line.
    let f2 = f.replace("varying vec3 vEyeVec;", "varying vec3 vEye;").replace("normalize(vEyeVec)", "normalize(vEye)");
    let problems = front_end(&pair(&v, &f2)).expect_err("rejected");
    let p = problems.iter().find(|p| p.id == "varying-missing" || p.id == "es-link").expect("reported");
    if p.id == "varying-missing" {
        assert_eq!((p.get("name"), p.at.as_ref().map(|a| a.line)), (Some("vEye"), Some(line_of(&f2, "vEye;"))));
    }
    let f3 = f
        .replace("varying vec3 vNormal;", "varying vec4 vNormal;")
        .replace("normalize(vNormal)", "normalize(vNormal.xyz)");
    let problems = front_end(&pair(&v, &f3)).expect_err("rejected");
    assert!(problems.iter().any(|p| p.id == "varying-type" || p.id == "es-link"), "{problems:#?}");
}

#[test]
fn glslang_holds_webgl_1_to_its_limits_and_reports_the_students_line() {
    let (v, f) = book_phong();
    // A `while` loop: not in WebGL 1 (GLSL ES 1.00, Appendix A).
    let f = f.replace(
        "    vec4 finalColor = Ia + Id + Is;",
        "    int k = 0;\n    while (k < 2) { k++; }\n    vec4 finalColor = Ia + Id + Is;",
    );
    let problems = front_end(&pair(&v, &f)).expect_err("rejected");
    let p = &problems[0];
    assert_eq!((p.id.as_str(), p.get("stage"), p.get("version")), ("es", Some("fragment"), Some("GLSL ES 1.00")));
    assert_eq!(p.at.as_ref().unwrap().line, line_of(&f, "while"));
    // The same shader as WebGL 2 (GLSL ES 3.00) may loop with `while`.
    let a = answer(Profile::Lights, ShadingModel::Phong);
    let f3 = a.fragment.replace("    color.a = 1.0;", "    int k = 0;\n    while (k < 2) { k++; }\n    color.a = 1.0;");
    translates(&pair(a.vertex, &f3));
}

#[test]
fn versions_must_be_webgls_and_agree() {
    let (v, f) = book_phong();
    let p = one_problem(&pair(&format!("#version 330\n{v}"), &f), "version");
    assert_eq!((p.get("version"), p.at.as_ref().map(|a| a.line)), (Some("330"), Some(1)));
    let a = answer(Profile::Lights, ShadingModel::Phong);
    let p = one_problem(&pair(a.vertex, &f), "version-mismatch");
    assert_eq!((p.get("vertex"), p.get("fragment")), (Some("GLSL ES 3.00"), Some("GLSL ES 1.00")));
}

#[test]
fn a_uniform_block_is_not_the_books_interface() {
    let a = answer(Profile::Lights, ShadingModel::Phong);
    let f = a.fragment.replace("uniform float uShininess;", "uniform Extra { float uShininess; };");
    let p = one_problem(&pair(a.vertex, &f), "uniform-block");
    assert_eq!(p.get("name"), Some("Extra"));
}

#[test]
fn a_nul_character_is_reported_at_its_place_not_a_crash() {
    // Found by the glsl_front fuzz target: glslang takes C strings, and its Rust binding panicked.
    let (v, f) = book_phong();
    let f = f.replacen("uniform", "u\0niform", 1);
    let p = one_problem(&pair(&v, &f), "nul");
    let at = p.at.clone().unwrap();
    assert_eq!((p.get("stage"), at.line, at.column), (Some("fragment"), line_of(&f, "u\0niform"), 2));
}

/// The lights profile's Phong answer with `extra` at the start of the fragment stage's `main`.
fn lights_phong_with(extra: &str) -> Sources {
    let a = answer(Profile::Lights, ShadingModel::Phong);
    let start = "void main(void) {\n";
    assert!(a.fragment.contains(start), "the answer's fragment main changed: update this test");
    pair(a.vertex, &a.fragment.replacen(start, &format!("{start}{extra}\n"), 1))
}

/// GLSL that glslang accepts but that would hang or crash a GPU is the student's mistake, found by the
/// same checks as WGSL's, at the line of the GLSL they wrote and naming their function (`main`).
#[test]
fn gpu_hazards_in_glsl_are_rejected_at_the_glsl_line() {
    let hazards = [
        ("    while (true) {}", "lint-loop-never-ends"),
        ("    float big[100000]; big[0] = 1.0;", "lint-function-memory-too-large"),
        ("    for (int k = 0; k < 100000; k++) { }", "lint-loop-too-long"),
    ];
    for (line, id) in hazards {
        let sources = lights_phong_with(line);
        let problem = one_problem(&sources, id);
        let at = problem.at.as_ref().expect("a place");
        assert_eq!((at.file.as_str(), at.line), ("s.frag", line_of(&sources.fragment.text, line.trim())), "{line}");
        assert_eq!(problem.get("function"), Some("main"), "{problem:?}");
    }
    // Bounded by the light count, as GLSL ES 3.00 allows: no problem (the lowering's `uNumLights` is a
    // private variable set once from the contract's count).
    let a = answer(Profile::Lights, ShadingModel::Phong);
    let by_count = a.fragment.replace(
        "for (int i = 0; i < MAX_LIGHTS; i++) {\n        if (i >= uNumLights) break;",
        "for (int i = 0; i < uNumLights; i++) {",
    );
    assert_ne!(by_count, a.fragment, "the answer's light loop changed: update this test");
    translates(&pair(a.vertex, &by_count));
}

/// A GLSL shader whose translation is over the WGSL the grader parses is too long, said in its terms.
#[test]
fn a_translation_over_the_wgsl_limit_is_the_shader_being_too_long() {
    let body: String =
        (0..700).map(|k| format!("    float v{k} = vNormal.x * {k}.0 + sin(vNormal.y + {k}.0);\n")).collect();
    let problem = one_problem(&lights_phong_with(&body), "translation-too-large");
    let bytes: usize = problem.get("bytes").unwrap().parse().unwrap();
    assert!(bytes > shaders::MAX_SOURCE_BYTES, "{problem:?}");
    assert_eq!(problem.get("limit"), Some(shaders::MAX_SOURCE_BYTES.to_string().as_str()));
}
