//! The GLSL ES front end on arbitrary bytes: the input is split at its first `\0` into a vertex and a
//! fragment shader (or, when it starts with `<`, taken whole as an HTML page) and goes through
//! extraction → glslang under WebGL's limits → the profile check → lowering → naga's GLSL front end →
//! the joined WGSL, which must then validate and follow the contract. Any panic, hang or unbounded
//! allocation is a finding, and so is a problem a student cannot read: one without text, or with a
//! place outside the file. The same bytes are also read as an instructor's interface file, whose
//! every slip must be an error at a line of the file, never a panic.
#![no_main]

use glsl::{GlslProblem, Sources, Stage, StageSource};
use libfuzzer_sys::fuzz_target;

const MAX_BYTES: usize = 64 * 1024;

fuzz_target!(|data: &[u8]| {
    if data.len() > MAX_BYTES {
        return;
    }
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Err(e) = glsl::interface_file::parse("fuzz.toml", text) {
        let lines = text.lines().count() + 1;
        assert!(e.line >= 1 && e.line <= lines && e.column >= 1, "{e}");
    }
    let (sources, file_text) = if text.starts_with('<') {
        match glsl::html::extract("fuzz.html", text) {
            Ok(s) => (s, text.to_string()),
            Err(problems) => {
                problems.iter().for_each(|p| assert_readable(p, text));
                return;
            }
        }
    } else {
        let (vertex, fragment) = text.split_once('\0').unwrap_or((text, ""));
        let sources = Sources {
            vertex: StageSource::file(Stage::Vertex, "fuzz.vert", vertex.to_string()),
            fragment: StageSource::file(Stage::Fragment, "fuzz.frag", fragment.to_string()),
        };
        (sources, String::new())
    };
    match glsl::front_end(&sources) {
        Ok(translated) => {
            let validated = shaders::validate(&translated.wgsl, "translated.wgsl")
                .unwrap_or_else(|e| panic!("the translation is not valid WGSL: {e}\n{}", translated.wgsl));
            let problems = shaders::check_interface(&shaders::interface(&validated.module));
            assert!(problems.is_empty(), "the translation breaks the contract: {problems:?}");
        }
        Err(problems) => {
            assert!(!problems.is_empty(), "rejected with no problem listed");
            for p in &problems {
                let whole = match p.at.as_ref().map(|a| a.file.as_str()) {
                    Some("fuzz.vert") => sources.vertex.text.clone(),
                    Some("fuzz.frag") => sources.fragment.text.clone(),
                    _ => file_text.clone(),
                };
                assert_readable(p, &whole);
            }
        }
    }
});

/// A problem names its message and, where it has a place, a 1-based line inside the file.
fn assert_readable(problem: &GlslProblem, file_text: &str) {
    assert!(!problem.id.is_empty(), "{problem:?}");
    if let Some(at) = &problem.at {
        assert!(at.line >= 1 && at.column >= 1, "a place is 1-based: {problem:?}");
        let lines = file_text.lines().count() as u32 + 1;
        assert!(at.line <= lines, "line {} of a {}-line file: {problem:?}", at.line, lines - 1);
    }
}
