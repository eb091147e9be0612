//! The ways a module can break the student contract, as plain data with the lecture's words.

use super::contract::contract;
use super::Stage;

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
    /// A field of a contract block has the contract's type and offset but another name: `found` is
    /// where the contract has `expected`. `found_belongs_at`: the byte offset where the contract puts a
    /// field called `found`, if it has one (two fields in each other's place).
    WrongMemberName {
        group: u32,
        binding: u32,
        block: String,
        offset: u32,
        expected: String,
        found: String,
        found_belongs_at: Option<u32>,
    },
    /// A field of a contract block is where the contract has it, with another type.
    WrongMemberType { group: u32, binding: u32, block: String, member: String, expected: String, found: String },
    /// A contract uniform is not bound, but declared at module scope in another way (e.g. as a `const`):
    /// the renderer's values never reach it.
    UniformNotBound { group: u32, binding: u32, block: String, name: String, kind: String },
    /// The fragment shader returns its colour at another `@location` than 0.
    ColourAtWrongLocation { location: u32, type_name: String },
}

impl InterfaceProblem {
    /// A stable identifier of the kind of problem (the key of its translated message).
    pub fn id(&self) -> &'static str {
        match self {
            InterfaceProblem::MissingEntryPoint { .. } => "missing-entry-point",
            InterfaceProblem::WrongStage { .. } => "wrong-stage",
            InterfaceProblem::MissingUniform { .. } => "missing-uniform",
            InterfaceProblem::NotUniform { .. } => "not-uniform",
            InterfaceProblem::WrongLayout { .. } => "wrong-layout",
            InterfaceProblem::UnexpectedBinding { .. } => "unexpected-binding",
            InterfaceProblem::MissingAttribute { .. } => "missing-attribute",
            InterfaceProblem::WrongAttributeType { .. } => "wrong-attribute-type",
            InterfaceProblem::UnexpectedAttribute { .. } => "unexpected-attribute",
            InterfaceProblem::MissingClipPosition => "missing-clip-position",
            InterfaceProblem::VaryingMismatch { vertex: None, .. } => "varying-not-written",
            InterfaceProblem::VaryingMismatch { vertex: Some(_), .. } => "varying-type-mismatch",
            InterfaceProblem::WrongColourOutput { .. } => "wrong-colour-output",
            InterfaceProblem::WrongMemberName { .. } => "wrong-member-name",
            InterfaceProblem::WrongMemberType { .. } => "wrong-member-type",
            InterfaceProblem::UniformNotBound { .. } => "uniform-not-bound",
            InterfaceProblem::ColourAtWrongLocation { .. } => "colour-at-wrong-location",
        }
    }
}

impl InterfaceProblem {
    /// The lecture's words for the contract field the problem is about, as the contract's comment gives
    /// them (e.g. "C_l of the diffuse term" for `lights[0].diffuse`): for a misnamed field, the field
    /// the contract has there; for a mistyped one, that field. `None` for other problems and for a
    /// field the contract says nothing about.
    pub fn meaning(&self) -> Option<&'static str> {
        match self {
            InterfaceProblem::WrongMemberName { binding, expected, .. } => contract().meaning(*binding, expected),
            InterfaceProblem::WrongMemberType { binding, member, .. } => contract().meaning(*binding, member),
            _ => None,
        }
    }

    /// The name the contract gives the uniform variable at the problem's binding (`material`,
    /// `lighting`, `transforms`), for a problem about a contract uniform.
    pub fn contract_variable(&self) -> Option<&'static str> {
        match self {
            InterfaceProblem::UniformNotBound { binding, .. }
            | InterfaceProblem::MissingUniform { binding, .. }
            | InterfaceProblem::NotUniform { binding, .. }
            | InterfaceProblem::WrongLayout { binding, .. }
            | InterfaceProblem::WrongMemberName { binding, .. }
            | InterfaceProblem::WrongMemberType { binding, .. } => {
                contract().variables.get(binding).map(String::as_str)
            }
            _ => None,
        }
    }
}

/// ` (the lecture's words)` for a field of the contract block at `binding`, or nothing.
fn meaning(binding: u32, path: &str) -> String {
    contract().meaning(binding, path).map(|m| format!(" ({m})")).unwrap_or_default()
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
            InterfaceProblem::WrongMemberName { group, binding, block, offset, expected, found, found_belongs_at } => {
                let wanted = meaning(*binding, expected);
                match found_belongs_at {
                    Some(there) => write!(
                        f,
                        "in the uniform `{block}` at @group({group}) @binding({binding}), byte {offset} holds \
                         `{found}`, but the contract puts `{expected}`{wanted} there and `{found}` at byte {there}: \
                         `{expected}` and `{found}` are in each other's place (copy the struct from \
                         shaders/contract.wgsl)"
                    ),
                    None => write!(
                        f,
                        "in the uniform `{block}` at @group({group}) @binding({binding}), the field at byte \
                         {offset} must be called `{expected}`{wanted}, not `{found}` (copy the struct from \
                         shaders/contract.wgsl)"
                    ),
                }
            }
            InterfaceProblem::WrongMemberType { group, binding, block, member, expected, found } => write!(
                f,
                "in the uniform `{block}` at @group({group}) @binding({binding}), `{member}`{} must be \
                 `{expected}`, not `{found}`: the renderer writes it as `{expected}` (copy the struct from \
                 shaders/contract.wgsl)",
                meaning(*binding, member)
            ),
            InterfaceProblem::UniformNotBound { group, binding, block, name, kind } => write!(
                f,
                "`{name}` is declared as a `{kind}`, so the values the renderer sets for each scene never reach \
                 it: the {} must be the uniform `@group({group}) @binding({binding}) var<uniform> {}: {block}` \
                 (copy the declaration from shaders/contract.wgsl)",
                block.to_lowercase(),
                contract().variables.get(binding).map_or(name.as_str(), String::as_str)
            ),
            InterfaceProblem::ColourAtWrongLocation { location, type_name } => write!(
                f,
                "the fragment shader returns its colour at @location({location}) (`{type_name}`), but the \
                 renderer reads the colour only from @location(0): declare it as `-> @location(0) vec4<f32>`"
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
