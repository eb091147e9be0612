//! A module's interface as plain data (entry points, uniforms, attributes, varyings), and its check
//! against the student contract, with problems worded as the lecture words them.

use std::sync::OnceLock;

use naga::common::wgsl::{address_space_str, TryToWgsl, TypeContext};
use naga::{Handle, Module, Type, TypeInner};

/// A pipeline stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    Vertex,
    Fragment,
    Compute,
    /// Task, mesh, ray-tracing and any later stage: never part of the contract.
    Other,
}

impl Stage {
    fn of(stage: naga::ShaderStage) -> Self {
        match stage {
            naga::ShaderStage::Vertex => Stage::Vertex,
            naga::ShaderStage::Fragment => Stage::Fragment,
            naga::ShaderStage::Compute => Stage::Compute,
            _ => Stage::Other,
        }
    }

    /// The WGSL attribute: `@vertex`, `@fragment`, ...
    pub fn attribute(self) -> &'static str {
        match self {
            Stage::Vertex => "@vertex",
            Stage::Fragment => "@fragment",
            Stage::Compute => "@compute",
            Stage::Other => "(another stage)",
        }
    }
}

/// One input or output of an entry point: an attribute, a varying, a built-in or a colour output.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IoInfo {
    /// `@location(n)`, if it has one.
    pub location: Option<u32>,
    /// The built-in's WGSL name (`position`, `vertex_index`, ...), if it is one.
    pub builtin: Option<String>,
    /// The argument or struct member name.
    pub name: Option<String>,
    /// The WGSL type, e.g. `vec3<f32>`.
    pub type_name: String,
}

/// An entry point with its flattened inputs and outputs (struct members listed one by one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntryPointInfo {
    pub name: String,
    pub stage: Stage,
    pub inputs: Vec<IoInfo>,
    pub outputs: Vec<IoInfo>,
}

/// One field of a bound block, flattened: nested structs and arrays of structs are expanded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MemberInfo {
    /// E.g. `lights[2].diffuse`.
    pub path: String,
    /// Byte offset from the start of the block.
    pub offset: u32,
    /// The WGSL type of this field, e.g. `vec3<f32>`.
    pub type_name: String,
}

/// A global variable with `@group @binding`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BindingInfo {
    pub group: u32,
    pub binding: u32,
    /// The variable's name, e.g. `lighting`.
    pub name: Option<String>,
    /// `uniform`, `storage`, or `handle` (textures and samplers).
    pub space: String,
    /// The WGSL type name, e.g. `Lighting`.
    pub type_name: String,
    /// The block's size in bytes, where it has one.
    pub size: u32,
    /// The block's fields, flattened, in order of offset. Empty for a non-struct type.
    pub members: Vec<MemberInfo>,
}

/// What a module shows the pipeline: its entry points and its bindings.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Interface {
    pub entry_points: Vec<EntryPointInfo>,
    pub bindings: Vec<BindingInfo>,
}

impl Interface {
    /// The entry point called `name`, whatever its stage.
    pub fn entry_point(&self, name: &str) -> Option<&EntryPointInfo> {
        self.entry_points.iter().find(|e| e.name == name)
    }

    /// The vertex attributes `vs_main` reads (its inputs with a `@location`).
    pub fn vertex_inputs(&self) -> Vec<&IoInfo> {
        self.entry_point(VERTEX_ENTRY)
            .map(|e| e.inputs.iter().filter(|io| io.location.is_some()).collect())
            .unwrap_or_default()
    }

    /// The binding at `@group(group) @binding(binding)`.
    pub fn binding(&self, group: u32, binding: u32) -> Option<&BindingInfo> {
        self.bindings.iter().find(|b| b.group == group && b.binding == binding)
    }
}

/// The contract's vertex entry point.
const VERTEX_ENTRY: &str = "vs_main";
/// The contract's fragment entry point.
const FRAGMENT_ENTRY: &str = "fs_main";

fn type_name(module: &Module, ty: Handle<Type>) -> String {
    module.to_ctx().type_to_string(ty)
}

fn io(
    module: &Module,
    name: Option<&String>,
    ty: Handle<Type>,
    binding: Option<&naga::Binding>,
    out: &mut Vec<IoInfo>,
) {
    match binding {
        Some(naga::Binding::Location { location, .. }) => out.push(IoInfo {
            location: Some(*location),
            builtin: None,
            name: name.cloned(),
            type_name: type_name(module, ty),
        }),
        Some(naga::Binding::BuiltIn(b)) => out.push(IoInfo {
            location: None,
            builtin: Some(b.try_to_wgsl().map_or_else(|| format!("{b:?}"), String::from)),
            name: name.cloned(),
            type_name: type_name(module, ty),
        }),
        None => {
            if let TypeInner::Struct { members, .. } = &module.types[ty].inner {
                for m in members {
                    io(module, m.name.as_ref(), m.ty, m.binding.as_ref(), out);
                }
            }
        }
    }
}

fn flatten(module: &Module, ty: Handle<Type>, base: u32, path: String, out: &mut Vec<MemberInfo>) {
    match &module.types[ty].inner {
        TypeInner::Struct { members, .. } => {
            for m in members {
                let name = m.name.clone().unwrap_or_else(|| "?".into());
                let path = if path.is_empty() { name } else { format!("{path}.{name}") };
                flatten(module, m.ty, base + m.offset, path, out);
            }
        }
        TypeInner::Array { base: element, size: naga::ArraySize::Constant(n), stride }
            if matches!(module.types[*element].inner, TypeInner::Struct { .. }) =>
        {
            for i in 0..n.get() {
                flatten(module, *element, base + i * stride, format!("{path}[{i}]"), out);
            }
        }
        _ => out.push(MemberInfo { path, offset: base, type_name: type_name(module, ty) }),
    }
}

/// Reflects `module`'s interface: entry points with their inputs and outputs, and bound globals.
pub fn interface(module: &Module) -> Interface {
    let entry_points = module
        .entry_points
        .iter()
        .map(|ep| {
            let mut inputs = Vec::new();
            for arg in &ep.function.arguments {
                io(module, arg.name.as_ref(), arg.ty, arg.binding.as_ref(), &mut inputs);
            }
            let mut outputs = Vec::new();
            if let Some(result) = &ep.function.result {
                io(module, None, result.ty, result.binding.as_ref(), &mut outputs);
            }
            EntryPointInfo { name: ep.name.clone(), stage: Stage::of(ep.stage), inputs, outputs }
        })
        .collect();
    let mut bindings: Vec<BindingInfo> = module
        .global_variables
        .iter()
        .filter_map(|(_, var)| {
            let rb = var.binding.as_ref()?;
            let mut members = Vec::new();
            if matches!(module.types[var.ty].inner, TypeInner::Struct { .. }) {
                flatten(module, var.ty, 0, String::new(), &mut members);
            }
            Some(BindingInfo {
                group: rb.group,
                binding: rb.binding,
                name: var.name.clone(),
                space: address_space_str(var.space).0.unwrap_or("handle").to_string(),
                type_name: type_name(module, var.ty),
                size: module.types[var.ty].inner.size(module.to_ctx()),
                members,
            })
        })
        .collect();
    bindings.sort_by_key(|b| (b.group, b.binding));
    Interface { entry_points, bindings }
}

/// A way a module breaks the student contract. `Display` says what to change, in the lecture's words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum InterfaceProblem {
    /// No entry point of this name.
    MissingEntryPoint { name: String, stage: Stage },
    /// The entry point exists but is declared for another stage.
    WrongStage { name: String, expected: Stage, found: Stage },
    /// A uniform block of the contract is not declared at its binding.
    MissingUniform { group: u32, binding: u32, block: String },
    /// The binding exists but is not `var<uniform>`.
    NotUniform { group: u32, binding: u32, block: String, found: String },
    /// The block at this binding has another layout than the contract's.
    WrongLayout { group: u32, binding: u32, block: String, detail: String },
    /// A binding the contract does not have: the renderer provides nothing for it.
    UnexpectedBinding { group: u32, binding: u32, type_name: String },
    /// The vertex shader does not read a contract attribute.
    MissingAttribute { location: u32, attribute: String },
    /// The vertex shader reads a contract attribute with a type it cannot be read as.
    WrongAttributeType { location: u32, attribute: String, found: String },
    /// The vertex shader reads an attribute the renderer does not provide.
    UnexpectedAttribute { location: u32, type_name: String },
    /// The vertex shader does not write `@builtin(position)`.
    MissingClipPosition,
    /// The fragment shader reads a varying that the vertex shader does not write (or writes with another type).
    VaryingMismatch { location: u32, fragment: String, vertex: Option<String> },
    /// The fragment shader does not return a `vec4<f32>` at `@location(0)`.
    WrongColourOutput { found: Option<String> },
}

impl std::fmt::Display for InterfaceProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            InterfaceProblem::MissingEntryPoint { name, stage } => {
                let what = if *stage == Stage::Vertex { "vertex shader" } else { "fragment shader" };
                write!(f, "the {what} must be the entry point `{} fn {name}`; none is declared", stage.attribute())
            }
            InterfaceProblem::WrongStage { name, expected, found } => write!(
                f,
                "`{name}` must be declared with {} (it is declared with {})",
                expected.attribute(),
                found.attribute()
            ),
            InterfaceProblem::MissingUniform { group, binding, block } => write!(
                f,
                "the uniform block `{block}` must be declared as `@group({group}) @binding({binding}) var<uniform>` \
                 (copy the declaration from shaders/contract.wgsl)"
            ),
            InterfaceProblem::NotUniform { group, binding, block, found } => write!(
                f,
                "@group({group}) @binding({binding}) must be the uniform `var<uniform>` of type `{block}`, \
                 not `var<{found}>`"
            ),
            InterfaceProblem::WrongLayout { group, binding, block, detail } => write!(
                f,
                "the uniform at @group({group}) @binding({binding}) must have the layout of the contract's `{block}` \
                 (copy the struct from shaders/contract.wgsl): {detail}"
            ),
            InterfaceProblem::UnexpectedBinding { group, binding, type_name } => write!(
                f,
                "@group({group}) @binding({binding}) (`{type_name}`) is not in the contract: the renderer only \
                 provides the uniforms at @group(0) @binding(0), (1) and (2); remove it"
            ),
            InterfaceProblem::MissingAttribute { location, attribute } => write!(
                f,
                "the vertex shader must read the per-vertex {attribute} attribute at @location({location}) \
                 (the lecture's {attribute} ARRAY BUFFER)"
            ),
            InterfaceProblem::WrongAttributeType { location, attribute, found } => write!(
                f,
                "the {attribute} attribute at @location({location}) must be read as `vec3<f32>`, not `{found}`"
            ),
            InterfaceProblem::UnexpectedAttribute { location, type_name } => write!(
                f,
                "the vertex shader reads an attribute at @location({location}) (`{type_name}`), but the only \
                 ARRAY BUFFERs are the position at @location(0) and the normal at @location(1)"
            ),
            InterfaceProblem::MissingClipPosition => write!(
                f,
                "the vertex shader must write the clip-space position to an output marked `@builtin(position)`"
            ),
            InterfaceProblem::VaryingMismatch { location, fragment, vertex: None } => write!(
                f,
                "the fragment shader reads the varying @location({location}) (`{fragment}`), but the vertex \
                 shader does not write it: every varying must be written by `vs_main`"
            ),
            InterfaceProblem::VaryingMismatch { location, fragment, vertex: Some(vertex) } => write!(
                f,
                "the varying @location({location}) is written by the vertex shader as `{vertex}` but read by \
                 the fragment shader as `{fragment}`: both sides must use the same type"
            ),
            InterfaceProblem::WrongColourOutput { found } => {
                write!(f, "the fragment shader must return the colour as `@location(0) vec4<f32>` (alpha 1)")?;
                match found {
                    Some(t) => write!(f, ", not `{t}`"),
                    None => write!(f, "; it returns nothing at @location(0)"),
                }
            }
        }
    }
}

/// The contract's interface, parsed once from [`crate::CONTRACT_WGSL`].
struct Contract {
    bindings: Vec<BindingInfo>,
    /// `VertexInput`'s members: (location, attribute name).
    attributes: Vec<(u32, String)>,
}

fn contract() -> &'static Contract {
    static CONTRACT: OnceLock<Contract> = OnceLock::new();
    CONTRACT.get_or_init(|| {
        let module = naga::front::wgsl::parse_str(crate::CONTRACT_WGSL).expect("shaders/contract.wgsl parses");
        let (ty, _) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some("VertexInput"))
            .expect("shaders/contract.wgsl declares VertexInput");
        let mut inputs = Vec::new();
        io(&module, None, ty, None, &mut inputs);
        let attributes = inputs.into_iter().filter_map(|i| Some((i.location?, i.name?))).collect();
        Contract { bindings: interface(&module).bindings, attributes }
    })
}

/// The first difference between two flattened layouts, in words; `None` if they agree (names aside).
fn layout_difference(expected: &BindingInfo, found: &BindingInfo) -> Option<String> {
    let describe = |m: &MemberInfo| format!("`{}: {}` at byte {}", m.path, m.type_name, m.offset);
    for (i, want) in expected.members.iter().enumerate() {
        match found.members.get(i) {
            None => return Some(format!("{} is missing", describe(want))),
            Some(got) if got.offset != want.offset || got.type_name != want.type_name => {
                return Some(format!("expected {}, found {}", describe(want), describe(got)));
            }
            Some(_) => {}
        }
    }
    if let Some(extra) = found.members.get(expected.members.len()) {
        return Some(format!("{} is not in the contract", describe(extra)));
    }
    (expected.size != found.size)
        .then(|| format!("the block is {} bytes, the contract's is {}", found.size, expected.size))
}

/// The attribute types the renderer's `Float32x3` vertex buffers can be read as.
fn readable_as_float3(type_name: &str) -> bool {
    matches!(type_name, "vec3<f32>" | "vec4<f32>")
}

/// Checks `found` against the student contract; an empty list means it conforms.
pub fn check_interface(found: &Interface) -> Vec<InterfaceProblem> {
    let contract = contract();
    let mut problems = Vec::new();

    let mut stage_entry = |name: &str, stage: Stage| match found.entry_point(name) {
        None => {
            problems.push(InterfaceProblem::MissingEntryPoint { name: name.into(), stage });
            None
        }
        Some(ep) if ep.stage != stage => {
            problems.push(InterfaceProblem::WrongStage { name: name.into(), expected: stage, found: ep.stage });
            None
        }
        Some(ep) => Some(ep),
    };
    let vertex = stage_entry(VERTEX_ENTRY, Stage::Vertex);
    let fragment = stage_entry(FRAGMENT_ENTRY, Stage::Fragment);

    for want in &contract.bindings {
        let (group, binding, block) = (want.group, want.binding, want.type_name.clone());
        match found.binding(group, binding) {
            None => problems.push(InterfaceProblem::MissingUniform { group, binding, block }),
            Some(got) if got.space != "uniform" => {
                problems.push(InterfaceProblem::NotUniform { group, binding, block, found: got.space.clone() })
            }
            Some(got) => {
                if let Some(detail) = layout_difference(want, got) {
                    problems.push(InterfaceProblem::WrongLayout { group, binding, block, detail });
                }
            }
        }
    }
    for got in &found.bindings {
        if !contract.bindings.iter().any(|b| (b.group, b.binding) == (got.group, got.binding)) {
            let (group, binding, type_name) = (got.group, got.binding, got.type_name.clone());
            problems.push(InterfaceProblem::UnexpectedBinding { group, binding, type_name });
        }
    }

    if let Some(vertex) = vertex {
        let read = |location: u32| vertex.inputs.iter().find(|i| i.location == Some(location));
        for (location, attribute) in &contract.attributes {
            match read(*location) {
                None => problems
                    .push(InterfaceProblem::MissingAttribute { location: *location, attribute: attribute.clone() }),
                Some(got) if !readable_as_float3(&got.type_name) => {
                    problems.push(InterfaceProblem::WrongAttributeType {
                        location: *location,
                        attribute: attribute.clone(),
                        found: got.type_name.clone(),
                    })
                }
                Some(_) => {}
            }
        }
        for got in vertex.inputs.iter().filter(|i| i.location.is_some()) {
            let location = got.location.unwrap_or_default();
            if !contract.attributes.iter().any(|(l, _)| *l == location) {
                problems.push(InterfaceProblem::UnexpectedAttribute { location, type_name: got.type_name.clone() });
            }
        }
        if !vertex.outputs.iter().any(|o| o.builtin.as_deref() == Some("position")) {
            problems.push(InterfaceProblem::MissingClipPosition);
        }
    }

    if let Some(fragment) = fragment {
        if let Some(vertex) = vertex {
            for input in fragment.inputs.iter().filter(|i| i.location.is_some()) {
                let written = vertex.outputs.iter().find(|o| o.location == input.location);
                if written.is_none_or(|w| w.type_name != input.type_name) {
                    problems.push(InterfaceProblem::VaryingMismatch {
                        location: input.location.unwrap_or_default(),
                        fragment: input.type_name.clone(),
                        vertex: written.map(|w| w.type_name.clone()),
                    });
                }
            }
        }
        let colour = fragment.outputs.iter().find(|o| o.location == Some(0));
        if colour.is_none_or(|c| c.type_name != "vec4<f32>") {
            problems.push(InterfaceProblem::WrongColourOutput { found: colour.map(|c| c.type_name.clone()) });
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate;

    fn problems(source: &str) -> Vec<InterfaceProblem> {
        let v = validate(source, "student.wgsl").unwrap_or_else(|e| panic!("{e}"));
        check_interface(&interface(&v.module))
    }

    /// The reference Phong shader with `from` replaced by `to` (exactly once).
    fn phong_with(from: &str, to: &str) -> String {
        assert_eq!(crate::PHONG_WGSL.matches(from).count(), 1, "`{from}` must occur once in phong.wgsl");
        crate::PHONG_WGSL.replace(from, to)
    }

    #[test]
    fn reference_shaders_conform() {
        for (path, source) in [(crate::GOURAUD_PATH, crate::GOURAUD_WGSL), (crate::PHONG_PATH, crate::PHONG_WGSL)] {
            let v = validate(source, path).unwrap();
            let problems = check_interface(&interface(&v.module));
            assert!(problems.is_empty(), "{path}: {problems:#?}");
        }
    }

    #[test]
    fn reflection_lists_entry_points_bindings_and_attributes() {
        let v = validate(crate::GOURAUD_WGSL, crate::GOURAUD_PATH).unwrap();
        let i = interface(&v.module);
        let stages: Vec<_> = i.entry_points.iter().map(|e| (e.name.as_str(), e.stage)).collect();
        assert_eq!(stages, [("vs_main", Stage::Vertex), ("fs_main", Stage::Fragment)]);
        let bindings: Vec<_> = i.bindings.iter().map(|b| (b.group, b.binding, b.type_name.as_str(), b.size)).collect();
        assert_eq!(bindings, [(0, 0, "Transforms", 176), (0, 1, "Lighting", 272), (0, 2, "Material", 48)]);
        let lighting = i.binding(0, 1).unwrap();
        let m = lighting.members.iter().find(|m| m.path == "lights[2].diffuse").unwrap();
        assert_eq!((m.offset, m.type_name.as_str()), (16 + 2 * 64 + 16, "vec3<f32>"));
        let attributes: Vec<_> = i.vertex_inputs().iter().map(|a| (a.location, a.type_name.clone())).collect();
        assert_eq!(attributes, [(Some(0), "vec3<f32>".to_string()), (Some(1), "vec3<f32>".to_string())]);
    }

    #[test]
    fn a_shader_without_the_normal_attribute_is_told_so() {
        let source = phong_with("    @location(1) normal: vec3<f32>,    // object space, unit length\n", "");
        let source = source.replace("vertex.normal", "vertex.position");
        let problems = problems(&source);
        assert_eq!(problems, [InterfaceProblem::MissingAttribute { location: 1, attribute: "normal".into() }]);
        let text = problems[0].to_string();
        assert!(text.contains("per-vertex normal attribute at @location(1)"), "{text}");
        assert!(text.contains("ARRAY BUFFER"), "{text}");
    }

    #[test]
    fn layout_and_binding_mistakes_are_named() {
        // Material's fields in another order: the layout differs.
        let source = phong_with(
            "    ambient: vec3<f32>,   // C\n    diffuse: vec3<f32>,   // C_m,d\n",
            "    shininess_first: f32,\n    ambient: vec3<f32>,   // C\n    diffuse: vec3<f32>,   // C_m,d\n",
        );
        let p = problems(&source);
        assert!(matches!(&p[..], [InterfaceProblem::WrongLayout { binding: 2, .. }]), "{p:#?}");
        println!("{}", p[0]);

        let source = phong_with("@group(0) @binding(2)", "@group(1) @binding(2)");
        let p = problems(&source);
        assert!(
            p.contains(&InterfaceProblem::MissingUniform { group: 0, binding: 2, block: "Material".into() }),
            "{p:#?}"
        );
        assert!(
            p.iter().any(|x| matches!(x, InterfaceProblem::UnexpectedBinding { group: 1, binding: 2, .. })),
            "{p:#?}"
        );
    }

    #[test]
    fn varyings_and_outputs_are_checked() {
        let source = phong_with("fn fs_main(in: Varyings) -> @location(0) vec4<f32> {\n    // Interpolation shortens the normal between the vertices: renormalize before lighting.\n    return vec4<f32>(shade(in.eye_position, normalize(in.normal)), 1.0);",
            "fn fs_main(@location(2) extra: vec2<f32>) -> @location(0) vec3<f32> {\n    return vec3<f32>(extra, 1.0);");
        let p = problems(&source);
        assert_eq!(
            p,
            [
                InterfaceProblem::VaryingMismatch { location: 2, fragment: "vec2<f32>".into(), vertex: None },
                InterfaceProblem::WrongColourOutput { found: Some("vec3<f32>".into()) },
            ]
        );
        let entry = phong_with("@vertex\nfn vs_main", "@vertex\nfn vertex_main");
        let p = problems(&entry);
        assert_eq!(p, [InterfaceProblem::MissingEntryPoint { name: "vs_main".into(), stage: Stage::Vertex }]);
        assert!(p[0].to_string().contains("@vertex fn vs_main"));
    }
}
