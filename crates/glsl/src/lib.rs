//! GLSL ES submissions, graded like WGSL ones: the shaders a WebGL course's students write, in the
//! WebGL Beginner's Guide's names (Cantor & Jones, 2012, chapter 3), taken from a `.vert`/`.frag` pair
//! or an HTML page's `<script type="x-shader/…">` elements, validated as a browser would (glslang under
//! WebGL's limits), held to one of its interfaces ([`Interface`]: a built-in of `interfaces/` — the
//! book's chapter 3, the lights profile, WebGL Fundamentals, three.js — or the instructor's file),
//! lowered to GLSL 4.50 and through naga
//! into one WGSL module of the student contract. What the interface leaves out (an undeclared colour,
//! attenuation) is set by one rule ([`defaults`]) that the grader applies to every scene. Every
//! diagnostic points at the student's file, line and column.
//!
//! The stages, in order: [`html::extract`] or [`pair`] → [`front_end`] (= [`es::validate`] →
//! [`profile::recognise`] → [`lower::lower`] → [`translate::translate`]), then
//! [`defaults::substitutions`].

pub mod answers;
mod answers_reflection;
pub mod declarations;
pub mod defaults;
pub mod es;
mod fill;
pub mod html;
pub mod interface;
pub mod interface_file;
pub mod lower;
pub mod pair;
pub mod problem;
pub mod profile;
mod semicolon;
pub mod source;
pub mod tokens;
pub mod translate;

pub use problem::{GlslProblem, Place};

/// The GLSL ES counterpart of the student contract (`shaders/glsl/contract.glsl`), compiled in.
pub const CONTRACT_GLSL: &str = include_str!("../../../shaders/glsl/contract.glsl");
pub use interface::Interface;
pub use profile::Profile;
pub use source::{Sources, Stage, StageSource};

use declarations::{globals, Storage};
use es::Version;

/// A GLSL ES submission translated into the student contract's WGSL.
#[derive(Clone, Debug, PartialEq)]
pub struct Translated {
    /// One WGSL module with `vs_main` and `fs_main` and the contract's bindings.
    pub wgsl: String,
    /// The interface the shaders follow (a built-in or the instructor's file).
    pub interface: Interface,
    /// The uniforms the shaders declare (both stages), which decide the substitutions and, where an
    /// interface has both a light direction and a light position, which lights it draws.
    pub declared: Vec<String>,
    /// Whether the instructor named the profile (`--interface`), rather than the declarations.
    pub named: bool,
    /// What the grader sets because the interface leaves it out ([`defaults`]): apply to every scene.
    pub substitutions: Vec<defaults::Substitution>,
    /// The versions of the vertex and fragment stages.
    pub versions: [&'static str; 2],
    /// Remarks that do not reject the submission (`mediump` in the fragment stage, each
    /// substitution), as problems.
    pub notes: Vec<GlslProblem>,
}

/// Validates, checks and translates `sources` in the interface its declarations show: every problem
/// found, or the translation.
pub fn front_end(sources: &Sources) -> Result<Translated, Vec<GlslProblem>> {
    front_end_as(sources, None)
}

/// [`front_end`] in the interface `named` (`None`: recognised from the declarations, where a bare
/// `vec3 uLightPosition` is the [`profile::AMBIGUOUS`] problem).
pub fn front_end_as(sources: &Sources, named: Option<&Interface>) -> Result<Translated, Vec<GlslProblem>> {
    let g = [globals(&sources.vertex.text), globals(&sources.fragment.text)];
    let mut problems = Vec::new();
    let mut versions = [Version::Es100; 2];
    for (k, stage) in [Stage::Vertex, Stage::Fragment].into_iter().enumerate() {
        let source = sources.stage(stage);
        match Version::of(g[k].version.as_ref().map(|v| v.1.as_str())) {
            Ok(v) => versions[k] = v,
            Err(written) => {
                let at = g[k].version.as_ref().map_or(0, |v| v.0 .0);
                problems.push(
                    GlslProblem::new("version", source.place(at)).arg("stage", stage.name()).arg("version", written),
                );
            }
        }
    }
    // GLSL has no NUL character (and glslang takes C strings): say where it is instead.
    for stage in [Stage::Vertex, Stage::Fragment] {
        let source = sources.stage(stage);
        if let Some(at) = source.text.find('\0') {
            problems.push(GlslProblem::new("nul", source.place(at)).arg("stage", stage.name()));
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    if versions[0] != versions[1] {
        return Err(vec![GlslProblem::whole("version-mismatch", sources.file())
            .arg("vertex", versions[0].name())
            .arg("fragment", versions[1].name())]);
    }
    let problems = es::validate(sources, versions);
    if !problems.is_empty() {
        return Err(problems);
    }
    let interface = profile::recognise(sources, [&g[0], &g[1]], named)?;
    let version = versions[0];
    let varyings = lower::varying_locations(&g[0], version);
    let mut problems = Vec::new();
    let fragment_inputs = match version {
        Version::Es100 => Storage::Varying,
        Version::Es300 => Storage::In,
    };
    for d in g[1].declarations.iter().filter(|d| d.storage == fragment_inputs) {
        let vertex_storage = if version == Version::Es100 { Storage::Varying } else { Storage::Out };
        match g[0].find(vertex_storage, &d.name) {
            None => problems.push(
                GlslProblem::new("varying-missing", sources.fragment.place(d.at))
                    .arg("name", &d.name)
                    .arg("vertex", &sources.vertex.file),
            ),
            Some(v) if v.base_type != d.base_type || v.array != d.array => problems.push(
                GlslProblem::new("varying-type", sources.fragment.place(d.at))
                    .arg("name", &d.name)
                    .arg("fragment-type", &d.base_type)
                    .arg("vertex-type", &v.base_type),
            ),
            Some(_) => {}
        }
    }
    if !g[0].functions.iter().any(|(n, _)| n == "main") || !g[1].functions.iter().any(|(n, _)| n == "main") {
        let stage = if g[0].functions.iter().any(|(n, _)| n == "main") { Stage::Fragment } else { Stage::Vertex };
        problems.push(GlslProblem::whole("no-main", &sources.stage(stage).file).arg("stage", stage.name()));
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let lowered = [
        lower::lower(Stage::Vertex, &sources.vertex.text, &g[0], version, &interface, &varyings),
        lower::lower(Stage::Fragment, &sources.fragment.text, &g[1], version, &interface, &varyings),
    ];
    let wgsl = translate::translate([&lowered[0], &lowered[1]], [&sources.vertex, &sources.fragment])?;
    let mut notes = Vec::new();
    if let Some(t) =
        tokens::tokenize(&sources.fragment.text).into_iter().find(|t| t.text(&sources.fragment.text) == "mediump")
    {
        notes.push(GlslProblem::new("mediump", sources.fragment.place(t.start)));
    }
    let mut declared: Vec<String> = g
        .iter()
        .flat_map(|g| g.declarations.iter())
        .filter(|d| d.storage == Storage::Uniform)
        .map(|d| d.name.clone())
        .collect();
    declared.sort();
    declared.dedup();
    let substitutions = defaults::substitutions(&interface, &declared);
    notes.extend(
        substitutions.iter().map(|s| {
            GlslProblem::whole(s.note_id(), sources.file()).arg("name", defaults::missing_name(&interface, *s))
        }),
    );
    Ok(Translated {
        wgsl,
        interface,
        declared,
        named: named.is_some(),
        substitutions,
        versions: [versions[0].name(), versions[1].name()],
        notes,
    })
}
