//! The student contract as data, parsed once from [`crate::CONTRACT_WGSL`]: its bindings, its vertex
//! attributes, and the lecture's words for each field (the contract's own comments).

use std::collections::HashMap;
use std::sync::OnceLock;

use naga::{Handle, Module, Type, TypeInner};

use super::{interface, io, BindingInfo};

/// The contract's interface.
pub(super) struct Contract {
    pub bindings: Vec<BindingInfo>,
    /// `VertexInput`'s members: (location, attribute name).
    pub attributes: Vec<(u32, String)>,
    /// (binding, flattened member path) → the comment on that field in contract.wgsl.
    meanings: HashMap<(u32, String), String>,
    /// binding → the name of the contract's variable there (`transforms`, `lighting`, `material`).
    pub variables: HashMap<u32, String>,
}

impl Contract {
    /// The lecture's words for the field `path` of the block at `binding` (e.g. "C_l of the diffuse
    /// term" for `lights[2].diffuse` at binding 1), as the contract's comment gives them.
    pub fn meaning(&self, binding: u32, path: &str) -> Option<&str> {
        self.meanings.get(&(binding, path.to_string())).map(String::as_str)
    }
}

/// The contract, parsed on first use.
pub(super) fn contract() -> &'static Contract {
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
        let comments = field_comments(crate::CONTRACT_WGSL);
        let mut meanings = HashMap::new();
        let mut variables = HashMap::new();
        for (_, var) in module.global_variables.iter() {
            let Some(binding) = &var.binding else { continue };
            if let Some(name) = &var.name {
                variables.insert(binding.binding, name.clone());
            }
            let mut fields = Vec::new();
            leaf_fields(&module, var.ty, String::new(), &mut fields);
            for (path, owner, field) in fields {
                if let Some(comment) = comments.get(&(owner, field)) {
                    meanings.insert((binding.binding, path), comment.clone());
                }
            }
        }
        Contract { bindings: interface(&module).bindings, attributes, meanings, variables }
    })
}

/// Every leaf field of `ty` as (flattened path, the struct that declares it, its name), in the order
/// and with the paths of [`super::interface`]'s flattening.
fn leaf_fields(module: &Module, ty: Handle<Type>, path: String, out: &mut Vec<(String, String, String)>) {
    match &module.types[ty].inner {
        TypeInner::Struct { members, .. } => {
            let owner = module.types[ty].name.clone().unwrap_or_default();
            for m in members {
                let name = m.name.clone().unwrap_or_default();
                let path = if path.is_empty() { name.clone() } else { format!("{path}.{name}") };
                let nested = match &module.types[m.ty].inner {
                    TypeInner::Struct { .. } => true,
                    TypeInner::Array { base, .. } => matches!(module.types[*base].inner, TypeInner::Struct { .. }),
                    _ => false,
                };
                if nested {
                    leaf_fields(module, m.ty, path, out);
                } else {
                    out.push((path, owner.clone(), name));
                }
            }
        }
        TypeInner::Array { base, size: naga::ArraySize::Constant(n), .. }
            if matches!(module.types[*base].inner, TypeInner::Struct { .. }) =>
        {
            for i in 0..n.get() {
                leaf_fields(module, *base, format!("{path}[{i}]"), out);
            }
        }
        _ => {}
    }
}

/// (struct, field) → the `//` comment on the field's line, for every `struct` of a WGSL source.
fn field_comments(source: &str) -> HashMap<(String, String), String> {
    let mut comments = HashMap::new();
    let mut owner: Option<String> = None;
    for line in source.lines() {
        let line = line.trim();
        if let Some(rest) = line.strip_prefix("struct ") {
            owner = rest.split([' ', '{']).next().map(str::to_string);
        } else if line.starts_with('}') {
            owner = None;
        } else if let (Some(owner), Some((declaration, comment))) = (&owner, line.split_once("//")) {
            let field = declaration.split(':').next().unwrap_or("").trim();
            let field = field.rsplit(' ').next().unwrap_or(field); // after `@location(n)`
            if !field.is_empty() {
                comments.insert((owner.clone(), field.to_string()), comment.trim().to_string());
            }
        }
    }
    comments
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_contract_field_has_the_lectures_words() {
        let contract = contract();
        assert_eq!(contract.meaning(1, "lights[2].diffuse"), Some("C_l of the diffuse term"));
        assert_eq!(contract.meaning(2, "diffuse"), Some("C_m of the diffuse term"));
        assert_eq!(contract.meaning(1, "count"), Some("lights in use, 0..=4"));
        assert_eq!(contract.meaning(2, "shininess"), Some("n, >= 1"));
        for block in &contract.bindings {
            for m in &block.members {
                assert!(contract.meaning(block.binding, &m.path).is_some(), "no comment on {}", m.path);
            }
        }
        assert_eq!(contract.variables[&2], "material");
    }
}
