//! GLSL ES as the book writes it → GLSL 4.50 that naga's front end takes (it reads only desktop
//! `#version 440/450/460`), keeping every byte's way back to the student's source.
//!
//! What changes, and why each is safe:
//! - `#version 100` / `300 es` (or none) → `#version 450`, followed by the contract's three uniform
//!   blocks (the same bindings, layout and member names as `shaders/contract.wgsl`);
//! - `attribute` / vertex `in` → `layout(location = N) in` by the interface's roles (the contract's
//!   vertex buffers: position at 0, normal at 1);
//! - `varying` / `out` / fragment `in` → `layout(location = k)`, k by the varying's name (sorted), so
//!   the stages pair by name as WebGL pairs them;
//! - `gl_FragColor` → an `out vec4` at location 0;
//! - loose uniforms → private globals of the same name and type, filled from the contract's blocks at
//!   the start of the stage (a uniform is read-only in GLSL ES, which glslang has checked, so a private
//!   copy behaves the same);
//! - `main` → `shadecheck_student_main`, called from a `main` that fills the uniforms first and, in
//!   the vertex stage, maps the student's OpenGL clip-space depth (z in [−w, w], what the book's
//!   `uPMatrix` gives) to WebGPU's (z in [0, w]) afterwards: z' = (z + w) / 2. `uPMatrix` is the GL
//!   matrix D⁻¹·P of the scene's WebGPU projection P (D: z' = z/2 + w/2), so the remap gives back
//!   exactly P's depth and x, y, w are untouched: coverage is the contract's.

use crate::declarations::{Globals, Storage};
use crate::es::Version;
use crate::interface::Interface;
use crate::source::Stage;
use crate::tokens::{tokenize, Kind};

/// The name the student's `main` gets.
pub const STUDENT_MAIN: &str = "shadecheck_student_main";
/// The fragment colour output of a GLSL ES 1.00 fragment stage (for `gl_FragColor`).
pub const FRAG_COLOR: &str = "shadecheck_FragColor";

/// The contract's blocks in GLSL (std140 gives the WGSL contract's offsets: vec3 aligned to 16, a
/// scalar after a vec3 in its last 4 bytes, mat3 as three 16-byte columns, `Light` 64 bytes).
pub const CONTRACT_BLOCKS: &str = "\
layout(std140, set = 0, binding = 0) uniform ShadecheckTransforms { mat4 model_view; mat4 projection; mat3 normal_matrix; } shadecheck_transforms;
struct ShadecheckLight { vec4 position; vec3 diffuse; vec3 specular; vec3 attenuation; };
layout(std140, set = 0, binding = 1) uniform ShadecheckLighting { vec3 ambient; uint count; ShadecheckLight lights[4]; } shadecheck_lighting;
layout(std140, set = 0, binding = 2) uniform ShadecheckMaterial { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } shadecheck_material;
";

/// A run of the lowered text and where it came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Segment {
    /// Byte offset in the lowered text.
    out: usize,
    /// Byte offset in the student's text where it came from (for inserted text: the place it stands for).
    src: usize,
    len: usize,
    /// Copied byte for byte (else inserted or rewritten).
    copied: bool,
}

/// One stage lowered to GLSL 4.50, with its map back to the student's source.
#[derive(Clone, Debug)]
pub struct Lowered {
    pub text: String,
    segments: Vec<Segment>,
}

impl Lowered {
    /// The offset in the student's text that byte `out` of the lowered text came from (for inserted
    /// text, the start of what it replaced).
    pub fn original(&self, out: usize) -> usize {
        let i = self.segments.partition_point(|s| s.out <= out).saturating_sub(1);
        match self.segments.get(i) {
            Some(s) if s.copied => s.src + (out - s.out).min(s.len),
            Some(s) => s.src,
            None => 0,
        }
    }
}

/// One textual edit of the student's source: replace `start..end` with `text`.
struct Edit {
    start: usize,
    end: usize,
    text: String,
}

/// The varyings' locations: by name, sorted, from the vertex stage's declarations.
pub fn varying_locations(vertex: &Globals, version: Version) -> Vec<String> {
    let storage = match version {
        Version::Es100 => Storage::Varying,
        Version::Es300 => Storage::Out,
    };
    let mut names: Vec<String> =
        vertex.declarations.iter().filter(|d| d.storage == storage).map(|d| d.name.clone()).collect();
    names.sort();
    names.dedup();
    names
}

/// The statements that fill the stage's uniform copies from the contract's blocks
/// ([`crate::fill`]).
fn fill_uniforms(globals: &Globals, interface: &Interface) -> String {
    let mut out = String::new();
    for d in globals.declarations.iter().filter(|d| d.storage == Storage::Uniform && !d.block) {
        // The interface check has refused every other name.
        if let Some(v) = interface.uniform(&d.name) {
            out += &crate::fill::statement(v, d);
        }
    }
    out
}

/// Lowers one stage. `globals` are the stage's own; `varyings` the locations from
/// [`varying_locations`]. The profile check must have passed (every uniform is the profile's).
pub fn lower(
    stage: Stage,
    source: &str,
    globals: &Globals,
    version: Version,
    interface: &Interface,
    varyings: &[String],
) -> Lowered {
    let mut edits = Vec::new();
    let mut prologue = String::from("#version 450\n#define GL_ES 1\n");
    prologue += CONTRACT_BLOCKS;
    prologue += crate::fill::HELPERS;
    if stage == Stage::Fragment && version == Version::Es100 {
        prologue += &format!("layout(location = 0) out vec4 {FRAG_COLOR};\n");
    }
    if stage == Stage::Vertex {
        // The contract's vertex buffers are bound whatever the shader reads: an attribute the student
        // does not declare (an ambient-only shader needs no normal) is declared here, unused.
        for location in [0, 1] {
            let declared = globals.declarations.iter().any(|d| {
                matches!(d.storage, Storage::Attribute | Storage::In)
                    && interface.attribute(&d.name).and_then(|a| a.role.location()) == Some(location)
            });
            if !declared {
                prologue += &format!("layout(location = {location}) in vec3 shadecheck_unused_{location};\n");
            }
        }
    }
    match &globals.version {
        Some(((start, end), _)) => edits.push(Edit { start: *start, end: *end, text: prologue.trim_end().into() }),
        None => edits.push(Edit { start: 0, end: 0, text: prologue }),
    }
    // Declarations, one statement at a time (a statement may declare several names).
    let mut statements: Vec<(usize, usize)> = globals.declarations.iter().map(|d| d.statement).collect();
    statements.dedup();
    for (start, end) in statements {
        let names: Vec<_> = globals.declarations.iter().filter(|d| d.statement == (start, end)).collect();
        let mut text = String::new();
        for d in &names {
            let array = d.array.as_ref().map(|a| format!("[{a}]")).unwrap_or_default();
            let leading = if d.leading.is_empty() { String::new() } else { format!("{} ", d.leading) };
            let varying = |direction: &str| {
                let location = varyings.iter().position(|v| *v == d.name).unwrap_or(varyings.len());
                format!("layout(location = {location}) {leading}{direction} {} {}{array}; ", d.ty, d.name)
            };
            text += &match (d.storage, stage) {
                (Storage::Uniform, _) if d.block => String::new(),
                (Storage::Uniform, _) => format!("{} {}{array}; ", d.ty, d.name),
                (Storage::Attribute | Storage::In, Stage::Vertex) => {
                    let location = interface.attribute(&d.name).and_then(|a| a.role.location()).unwrap_or(15);
                    format!("layout(location = {location}) in {} {}{array}; ", d.ty, d.name)
                }
                (Storage::Varying | Storage::Out, Stage::Vertex) => varying("out"),
                (Storage::Varying | Storage::In, Stage::Fragment) => varying("in"),
                (Storage::Out, Stage::Fragment) => format!("layout(location = 0) out {} {}{array}; ", d.ty, d.name),
                _ => String::new(),
            };
        }
        if names.iter().all(|d| d.storage == Storage::Const) {
            continue;
        }
        edits.push(Edit { start, end, text: text.trim_end().to_string() });
    }
    // `main` and `gl_FragColor`.
    for (name, at) in &globals.functions {
        if name == "main" {
            edits.push(Edit { start: *at, end: at + 4, text: STUDENT_MAIN.into() });
        }
    }
    if stage == Stage::Fragment && version == Version::Es100 {
        for t in tokenize(source) {
            if t.kind == Kind::Identifier && t.text(source) == "gl_FragColor" {
                edits.push(Edit { start: t.start, end: t.end, text: FRAG_COLOR.into() });
            }
        }
    }
    edits.sort_by_key(|e| (e.start, e.end));
    let mut epilogue = format!("\nvoid main() {{\n{}    {STUDENT_MAIN}();\n", fill_uniforms(globals, interface));
    if stage == Stage::Vertex {
        epilogue += "    gl_Position.z = 0.5 * (gl_Position.z + gl_Position.w);\n";
    }
    epilogue += "}\n";
    edits.push(Edit { start: source.len(), end: source.len(), text: epilogue });

    let mut text = String::with_capacity(source.len() + 2048);
    let mut segments = Vec::new();
    let mut at = 0;
    for e in edits {
        if e.start < at {
            continue; // overlapping edits cannot happen between distinct statements; keep the first
        }
        if e.start > at {
            segments.push(Segment { out: text.len(), src: at, len: e.start - at, copied: true });
            text += &source[at..e.start];
        }
        segments.push(Segment { out: text.len(), src: e.start, len: e.text.len(), copied: false });
        text += &e.text;
        at = e.end;
    }
    if at < source.len() {
        segments.push(Segment { out: text.len(), src: at, len: source.len() - at, copied: true });
        text += &source[at..];
    }
    Lowered { text, segments }
}
