//! The lowered stages → one WGSL module of the student contract: each stage through naga's GLSL front
//! end and validator, its names made distinct (`vs_…`, `fs_…`; the contract's blocks get the
//! contract's names), written back as WGSL by naga, and the two joined with the contract's
//! declarations once. The result goes through the same grader as a WGSL submission.

use naga::front::glsl::{Frontend, Options};
use naga::valid::{Capabilities, ValidationFlags, Validator};

use crate::lower::{Lowered, STUDENT_MAIN};
use crate::problem::GlslProblem;
use crate::source::{Stage, StageSource};

/// The contract's names for the lowering's blocks (types, then variables).
const CONTRACT_TYPES: [(&str, &str); 4] = [
    ("ShadecheckTransforms", "Transforms"),
    ("ShadecheckLight", "Light"),
    ("ShadecheckLighting", "Lighting"),
    ("ShadecheckMaterial", "Material"),
];
const CONTRACT_VARIABLES: [(&str, &str); 3] =
    [("shadecheck_transforms", "transforms"), ("shadecheck_lighting", "lighting"), ("shadecheck_material", "material")];

/// The place in the student's file of byte range `span` of the lowered text.
fn place_of(span: naga::Span, lowered: &Lowered, source: &StageSource) -> crate::problem::Place {
    let start = span.to_range().map_or(0, |r| r.start);
    source.place(lowered.original(start))
}

/// naga's module of one lowered stage, validated, with its names prefixed.
fn stage_module(stage: Stage, lowered: &Lowered, source: &StageSource) -> Result<String, Vec<GlslProblem>> {
    let naga_stage = match stage {
        Stage::Vertex => naga::ShaderStage::Vertex,
        Stage::Fragment => naga::ShaderStage::Fragment,
    };
    let options = Options { stage: naga_stage, defines: Default::default() };
    let mut module = Frontend::default().parse(&options, &lowered.text).map_err(|errors| {
        errors
            .errors
            .iter()
            .map(|e| {
                GlslProblem::new("translate", place_of(e.meta, lowered, source))
                    .arg("stage", stage.name())
                    .arg("message", e.kind.to_string())
            })
            .collect::<Vec<_>>()
    })?;
    let info = Validator::new(ValidationFlags::all(), Capabilities::default()).validate(&module).map_err(|e| {
        let span = e.spans().next().map(|(s, _)| *s).unwrap_or_default();
        vec![GlslProblem::new("translate", place_of(span, lowered, source))
            .arg("stage", stage.name())
            .arg("message", format!("{}", e.as_inner()))]
    })?;
    // The checks that protect a GPU (loops without a bound, huge arrays), on the student's own module:
    // a problem points at the GLSL line and names the student's function, not the translation's.
    let found = shaders::lint_module(&module, &|span| place_of(span, lowered, source));
    let lint: Vec<GlslProblem> = found
        .iter()
        .map(|p| {
            let problem = GlslProblem::new(&format!("lint-{}", p.id()), p.location().clone());
            // The lowering renamed the student's `main`: the message names the function they wrote.
            let student =
                |k: &str, v: String| if k == "function" && v == STUDENT_MAIN { "main".to_string() } else { v };
            p.args().into_iter().fold(problem.arg("problem", p.id()), |g, (k, v)| g.arg(k, student(k, v)))
        })
        .collect();
    if !lint.is_empty() {
        return Err(lint);
    }
    rename(&mut module, stage);
    naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty()).map_err(|e| {
        vec![GlslProblem::whole("translate-internal", &source.file)
            .arg("stage", stage.name())
            .arg("message", e.to_string())]
    })
}

/// Gives every name of `module` its stage's prefix, the contract's blocks their contract names, and
/// the entry point the contract's name (`vs_main`, `fs_main`).
fn rename(module: &mut naga::Module, stage: Stage) {
    let prefix = match stage {
        Stage::Vertex => "vs_",
        Stage::Fragment => "fs_",
    };
    let handles: Vec<_> = module.types.iter().map(|(h, _)| h).collect();
    for handle in handles {
        let ty = module.types[handle].clone();
        let Some(name) = ty.name.as_deref() else { continue };
        let new_name = CONTRACT_TYPES
            .iter()
            .find(|(ours, _)| *ours == name)
            .map_or_else(|| format!("{prefix}{name}"), |(_, contract)| contract.to_string());
        let renamed = naga::Type { name: Some(new_name), inner: ty.inner.clone() };
        if module.types.get(&renamed).is_none() {
            module.types.replace(handle, renamed);
        }
    }
    for (_, g) in module.global_variables.iter_mut() {
        if let Some(name) = &mut g.name {
            *name = CONTRACT_VARIABLES
                .iter()
                .find(|(ours, _)| ours == name)
                .map_or_else(|| format!("{prefix}{name}"), |(_, contract)| contract.to_string());
        }
    }
    for (_, f) in module.functions.iter_mut() {
        if let Some(name) = &mut f.name {
            *name = format!("{prefix}{name}");
        }
    }
    for (_, c) in module.constants.iter_mut() {
        if let Some(name) = &mut c.name {
            *name = format!("{prefix}{name}");
        }
    }
    for e in &mut module.entry_points {
        e.name = format!("{prefix}main");
    }
}

/// `wgsl` without the declarations (a struct of `struct Name {` … `}` lines, or a variable's
/// attribute line and `var<…> name: Type;` line) that `keep` already has.
fn without_shared(wgsl: &str, keep: &str) -> String {
    let lines: Vec<&str> = wgsl.lines().collect();
    let mut out: Vec<&str> = Vec::with_capacity(lines.len());
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let shared_struct =
            CONTRACT_TYPES.iter().any(|(_, name)| line == format!("struct {name} {{")) && keep.contains(line);
        if shared_struct {
            while i < lines.len() && lines[i] != "}" {
                i += 1;
            }
            i += 1;
            continue;
        }
        let shared_variable = CONTRACT_VARIABLES
            .iter()
            .any(|(_, name)| line.starts_with("var<uniform> ") && line.contains(&format!(" {name}: ")))
            && keep.contains(line);
        if shared_variable {
            if out.last().is_some_and(|l| l.starts_with("@group(")) {
                out.pop();
            }
            i += 1;
            continue;
        }
        out.push(line);
        i += 1;
    }
    out.join("\n")
}

/// The WGSL module of the two lowered stages.
pub fn translate(lowered: [&Lowered; 2], sources: [&StageSource; 2]) -> Result<String, Vec<GlslProblem>> {
    let vertex = stage_module(Stage::Vertex, lowered[0], sources[0]);
    let fragment = stage_module(Stage::Fragment, lowered[1], sources[1]);
    match (vertex, fragment) {
        (Ok(v), Ok(f)) => {
            let f = without_shared(&f, &v);
            let wgsl = format!(
                "// Translated from GLSL ES by shadecheck: {} + {}\n{v}\n{f}\n",
                sources[0].file, sources[1].file
            );
            // The grader parses at most this much WGSL: a longer translation is the student's shader
            // being too long, said in its terms, not a parse failure of a file they never wrote.
            if wgsl.len() > shaders::MAX_SOURCE_BYTES {
                let file = if sources[0].file == sources[1].file {
                    sources[0].file.clone()
                } else {
                    format!("{} + {}", sources[0].file, sources[1].file)
                };
                return Err(vec![GlslProblem::whole("translation-too-large", &file)
                    .arg("bytes", wgsl.len().to_string())
                    .arg("limit", shaders::MAX_SOURCE_BYTES.to_string())]);
            }
            Ok(wgsl)
        }
        (v, f) => Err(v.err().into_iter().chain(f.err()).flatten().collect()),
    }
}
