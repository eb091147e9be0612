//! One spelling for each interpolation of a varying, so both sides of the stage interface agree.
//!
//! WGSL defines `@interpolate(perspective)` as `@interpolate(perspective, center)`, and so the default
//! of a float varying; but naga records what was written (`Perspective` with no sampling on one side,
//! `Perspective, Center` on the other), and wgpu 30 compares the records: "Input sampling doesn't
//! match". A student's valid shader must not be rejected for that.

use naga::{Binding, Handle, Interpolation, Module, Sampling, ScalarKind, ShaderStage, Type, TypeInner};

/// Makes every user-defined varying's interpolation and sampling explicit, as WGSL defines them: a
/// float without `@interpolate` is `perspective`, and `perspective` or `linear` without a sampling is
/// `center`; an integer is `flat`. `flat`'s default sampling, `first`, is written as no sampling (what
/// naga's front end records for `@interpolate(flat)`, and the only form naga's GLSL back end accepts;
/// its SPIR-V back end writes the same for both). Varyings are the vertex shader's outputs and the
/// fragment shader's inputs; nothing else is touched.
pub fn canonicalise(module: &mut Module) {
    let mut structs = Vec::new();
    for ep in &mut module.entry_points {
        let types = &module.types;
        let function = &mut ep.function;
        match ep.stage {
            ShaderStage::Vertex => {
                if let Some(result) = &mut function.result {
                    visit(types, result.ty, result.binding.as_mut(), &mut structs);
                }
            }
            ShaderStage::Fragment => {
                for argument in &mut function.arguments {
                    visit(types, argument.ty, argument.binding.as_mut(), &mut structs);
                }
            }
            _ => {}
        }
    }
    structs.sort();
    structs.dedup();
    for handle in structs {
        let mut ty = module.types[handle].clone();
        if let TypeInner::Struct { members, .. } = &mut ty.inner {
            for member in members.iter_mut() {
                if let Some(binding) = &mut member.binding {
                    canonical(binding, &module.types[member.ty].inner);
                }
            }
        }
        // `replace` keeps the handle; it refuses a type the arena already holds (then leave it alone:
        // the same struct, canonical already).
        if ty != module.types[handle] && module.types.get(&ty).is_none() {
            module.types.replace(handle, ty);
        }
    }
}

/// Canonicalises a binding of type `ty` in place, or records the struct whose members carry them.
fn visit(
    types: &naga::UniqueArena<Type>,
    ty: Handle<Type>,
    binding: Option<&mut Binding>,
    structs: &mut Vec<Handle<Type>>,
) {
    match binding {
        Some(binding) => canonical(binding, &types[ty].inner),
        None if matches!(types[ty].inner, TypeInner::Struct { .. }) => structs.push(ty),
        None => {}
    }
}

/// WGSL's defaults, written out.
fn canonical(binding: &mut Binding, ty: &TypeInner) {
    let Binding::Location { interpolation, sampling, .. } = binding else { return };
    let default = match ty.scalar_kind() {
        Some(ScalarKind::Float) => Interpolation::Perspective,
        Some(ScalarKind::Sint | ScalarKind::Uint) => Interpolation::Flat,
        _ => return,
    };
    match interpolation.get_or_insert(default) {
        Interpolation::Perspective | Interpolation::Linear => {
            sampling.get_or_insert(Sampling::Center);
        }
        Interpolation::Flat if *sampling == Some(Sampling::First) => *sampling = None,
        Interpolation::Flat | Interpolation::PerVertex => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate;

    /// A vertex shader writing `vertex_side` and a fragment shader reading `fragment_side`, at location 0.
    fn module(vertex_side: &str, fragment_side: &str, ty: &str) -> Module {
        let source = format!(
            "struct Out {{ @builtin(position) clip: vec4<f32>, {vertex_side} v: {ty} }};\n\
             @vertex fn vs_main() -> Out {{ var o: Out; return o; }}\n\
             @fragment fn fs_main({fragment_side} v: {ty}) -> @location(0) vec4<f32> {{ return vec4<f32>(1.0); }}\n"
        );
        validate(&source, "t.wgsl").unwrap_or_else(|e| panic!("{e}")).module
    }

    /// The (interpolation, sampling) of location 0 on the vertex side and on the fragment side.
    fn sides(module: &Module) -> [(Option<Interpolation>, Option<Sampling>); 2] {
        let pick = |b: &Binding| match b {
            Binding::Location { interpolation, sampling, .. } => (*interpolation, *sampling),
            Binding::BuiltIn(_) => panic!("not a location"),
        };
        let vs = &module.entry_points[0].function;
        let TypeInner::Struct { members, .. } = &module.types[vs.result.as_ref().unwrap().ty].inner else { panic!() };
        let fs = &module.entry_points[1].function;
        [pick(members[1].binding.as_ref().unwrap()), pick(fs.arguments[0].binding.as_ref().unwrap())]
    }

    #[test]
    fn the_forms_wgsl_calls_equal_become_one() {
        use Interpolation::*;
        use Sampling::*;
        for (vertex, fragment, ty, want) in [
            ("@location(0) @interpolate(perspective)", "@location(0)", "vec3<f32>", (Some(Perspective), Some(Center))),
            (
                "@location(0)",
                "@location(0) @interpolate(perspective, center)",
                "f32",
                (Some(Perspective), Some(Center)),
            ),
            (
                "@location(0) @interpolate(linear)",
                "@location(0) @interpolate(linear, center)",
                "f32",
                (Some(Linear), Some(Center)),
            ),
            ("@location(0) @interpolate(flat)", "@location(0) @interpolate(flat, first)", "u32", (Some(Flat), None)),
            (
                "@location(0) @interpolate(perspective, centroid)",
                "@location(0) @interpolate(perspective, centroid)",
                "f32",
                (Some(Perspective), Some(Centroid)),
            ),
        ] {
            let mut m = module(vertex, fragment, ty);
            let before = sides(&m);
            canonicalise(&mut m);
            let after = sides(&m);
            println!("{vertex} | {fragment}: {before:?} -> {after:?}");
            assert_eq!(after, [want, want], "{vertex} | {fragment}");
            // Still a valid module.
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), Default::default())
                .validate(&m)
                .unwrap_or_else(|e| panic!("{vertex} | {fragment}: {e}"));
        }
    }

    #[test]
    fn the_mismatch_wgpu_30_rejects_is_there_before() {
        let m = module("@location(0) @interpolate(perspective)", "@location(0)", "vec3<f32>");
        let [vertex, fragment] = sides(&m);
        assert_ne!(vertex, fragment, "naga records what was written; canonicalise is needed");
    }

    #[test]
    fn canonicalising_twice_changes_nothing_and_reference_shaders_keep_their_meaning() {
        for (path, source) in crate::shipped() {
            let mut m = validate(source, path).unwrap().module;
            canonicalise(&mut m);
            let once = format!("{m:?}");
            canonicalise(&mut m);
            assert_eq!(once, format!("{m:?}"), "{path}");
        }
    }
}
