//! The check of a reflected interface against the student contract.

use std::collections::HashSet;

use super::contract::contract;
use super::*;

/// The first difference between two flattened layouts in where their fields are, in words; `None` if
/// every field is at the contract's offset and the block has its size (names and types are compared by
/// `member_problems`, field by field). A field of another size moves the fields after it, and is
/// reported here.
fn layout_difference(expected: &BindingInfo, found: &BindingInfo) -> Option<String> {
    let describe = |m: &MemberInfo| format!("`{}: {}` at byte {}", m.path, m.type_name, m.offset);
    for (i, want) in expected.members.iter().enumerate() {
        match found.members.get(i) {
            None => return Some(format!("{} is missing", describe(want))),
            Some(got) if got.offset != want.offset => {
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

/// `lights[2].diffuse` → `lights[].diffuse`: one problem per field of an array of structs, not one per
/// element.
fn without_indices(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut in_index = false;
    for c in path.chars() {
        match c {
            '[' => in_index = true,
            ']' => in_index = false,
            _ if in_index => continue,
            _ => {}
        }
        out.push(c);
    }
    out
}

/// The names and types of a block whose offsets agree with the contract's: each field must be the
/// contract's (a swap of two fields of one type keeps every offset and type, and changes the colours).
fn member_problems(want: &BindingInfo, got: &BindingInfo, problems: &mut Vec<InterfaceProblem>) {
    let (group, binding, block) = (want.group, want.binding, want.type_name.clone());
    let mut reported = HashSet::new();
    for (expected, found) in want.members.iter().zip(&got.members) {
        if !reported.insert((without_indices(&expected.path), without_indices(&found.path))) {
            continue;
        }
        if expected.type_name != found.type_name && expected.path == found.path {
            problems.push(InterfaceProblem::WrongMemberType {
                group,
                binding,
                block: block.clone(),
                member: expected.path.clone(),
                expected: expected.type_name.clone(),
                found: found.type_name.clone(),
            });
        } else if expected.type_name != found.type_name {
            let detail = format!(
                "expected `{}: {}` at byte {}, found `{}: {}`",
                expected.path, expected.type_name, expected.offset, found.path, found.type_name
            );
            problems.push(InterfaceProblem::WrongLayout { group, binding, block: block.clone(), detail });
        } else if expected.path != found.path {
            let found_belongs_at = want.members.iter().find(|m| m.path == found.path).map(|m| m.offset);
            problems.push(InterfaceProblem::WrongMemberName {
                group,
                binding,
                block: block.clone(),
                offset: expected.offset,
                expected: expected.path.clone(),
                found: found.path.clone(),
                found_belongs_at,
            });
        }
    }
}

/// The problem of a contract uniform that is not bound: declared otherwise at module scope (by the
/// contract's variable name or of the block's type), or missing.
fn unbound(found: &Interface, want: &BindingInfo) -> InterfaceProblem {
    let (group, binding, block) = (want.group, want.binding, want.type_name.clone());
    let name = contract().variables.get(&binding);
    let declared = found.declarations.iter().find(|d| Some(&d.name) == name || d.type_name == block);
    match declared {
        Some(d) => {
            InterfaceProblem::UniformNotBound { group, binding, block, name: d.name.clone(), kind: d.kind.clone() }
        }
        None => InterfaceProblem::MissingUniform { group, binding, block },
    }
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
            None => problems.push(unbound(found, want)),
            Some(got) if got.space != "uniform" => {
                problems.push(InterfaceProblem::NotUniform { group, binding, block, found: got.space.clone() })
            }
            Some(got) => match layout_difference(want, got) {
                Some(detail) => problems.push(InterfaceProblem::WrongLayout { group, binding, block, detail }),
                None => member_problems(want, got, &mut problems),
            },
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
        let elsewhere = fragment.outputs.iter().find(|o| o.location.is_some());
        match (colour, elsewhere) {
            (None, Some(other)) => problems.push(InterfaceProblem::ColourAtWrongLocation {
                location: other.location.unwrap_or_default(),
                type_name: other.type_name.clone(),
            }),
            (Some(c), _) if c.type_name == "vec4<f32>" => {}
            (colour, _) => {
                problems.push(InterfaceProblem::WrongColourOutput { found: colour.map(|c| c.type_name.clone()) })
            }
        }
    }
    problems
}
