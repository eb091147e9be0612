//! A module's interface as plain data (entry points, uniforms, attributes, varyings), and its check
//! against the student contract, with problems worded as the lecture words them.

mod check;
mod contract;
mod problem;
#[cfg(test)]
mod tests;

pub use check::check_interface;
pub use problem::InterfaceProblem;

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

/// A module-scope declaration without `@group @binding`: a `const`, an `override` or a `var` in the
/// private or workgroup address space.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeclarationInfo {
    /// Its name, e.g. `material`.
    pub name: String,
    /// How it is declared: `const`, `override`, `var<private>`, `var<workgroup>`.
    pub kind: String,
    /// The WGSL type name, e.g. `Material`.
    pub type_name: String,
}

/// What a module shows the pipeline: its entry points and its bindings (and, to explain a missing
/// binding, its other module-scope declarations).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Interface {
    pub entry_points: Vec<EntryPointInfo>,
    pub bindings: Vec<BindingInfo>,
    /// The named `const`s, `override`s and unbound `var`s at module scope, in declaration order.
    pub declarations: Vec<DeclarationInfo>,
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

/// The most fields [`BindingInfo::members`] lists: the contract's blocks have 46, and a hostile
/// `array<S, 100000000>` must not expand into a hundred million entries.
const MAX_MEMBERS: usize = 4096;

fn flatten(module: &Module, ty: Handle<Type>, base: u32, path: String, out: &mut Vec<MemberInfo>) {
    if out.len() >= MAX_MEMBERS {
        return;
    }
    match &module.types[ty].inner {
        TypeInner::Struct { members, .. } => {
            for m in members {
                let name = m.name.clone().unwrap_or_else(|| "?".into());
                let path = if path.is_empty() { name } else { format!("{path}.{name}") };
                flatten(module, m.ty, base.saturating_add(m.offset), path, out);
            }
        }
        TypeInner::Array { base: element, size: naga::ArraySize::Constant(n), stride }
            if matches!(module.types[*element].inner, TypeInner::Struct { .. }) =>
        {
            for i in 0..n.get() {
                if out.len() >= MAX_MEMBERS {
                    return;
                }
                let offset = base.saturating_add(i.saturating_mul(*stride));
                flatten(module, *element, offset, format!("{path}[{i}]"), out);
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
                // A module that did not validate may hold a type too large to size: call it the largest.
                size: module.types[var.ty].inner.try_size(module.to_ctx()).unwrap_or(u32::MAX),
                members,
            })
        })
        .collect();
    bindings.sort_by_key(|b| (b.group, b.binding));
    Interface { entry_points, bindings, declarations: declarations(module) }
}

/// The named module-scope declarations that are not bindings.
fn declarations(module: &Module) -> Vec<DeclarationInfo> {
    let declaration = |name: &Option<String>, kind: String, ty: Handle<Type>| {
        name.as_ref().map(|name| DeclarationInfo { name: name.clone(), kind, type_name: type_name(module, ty) })
    };
    let constants = module.constants.iter().filter_map(|(_, c)| declaration(&c.name, "const".into(), c.ty));
    let overrides = module.overrides.iter().filter_map(|(_, o)| declaration(&o.name, "override".into(), o.ty));
    let variables = module.global_variables.iter().filter(|(_, v)| v.binding.is_none()).filter_map(|(_, v)| {
        let space = address_space_str(v.space).0.unwrap_or("handle");
        declaration(&v.name, format!("var<{space}>"), v.ty)
    });
    constants.chain(overrides).chain(variables).collect()
}
