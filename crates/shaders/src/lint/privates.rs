//! The values a module's integer `var<private>` variables can hold: what the GLSL front end makes of
//! a uniform the lowering sets once (`uNumLights = int(lighting.count)` at the start of `main`), so a
//! loop `i < uNumLights` is bounded by the light count as it would be in WGSL.
//!
//! A private variable holds its initializer (or zero) until a store, so its values are the hull of
//! that and of every value stored to it anywhere in the module, each evaluated where it is stored
//! without what local variables hold there. One unknown store, or a store through anything but the
//! variable itself, makes it unknown.

use std::collections::HashMap;

use naga::{AddressSpace, Block, Expression, Function, GlobalVariable, Handle, Module, Statement};

use super::bounds::LightCount;
use super::dataflow::{int_type, Walk};
use super::interval::Value;

/// Each integer `var<private>` of `module` with its values; a variable missing is unknown.
pub(super) fn private_values(module: &Module, count: Option<LightCount>) -> HashMap<Handle<GlobalVariable>, Value> {
    let mut known: HashMap<Handle<GlobalVariable>, Option<Value>> = HashMap::new();
    for (handle, var) in module.global_variables.iter() {
        if var.space != AddressSpace::Private {
            continue;
        }
        let Some(ty) = int_type(module, var.ty) else { continue };
        let nowhere = Function::default();
        let start = match var.init {
            None => Value::exactly(0, ty),
            Some(init) => Walk::new(module, &nowhere, count).constant(init),
        };
        known.insert(handle, start);
    }
    if known.is_empty() {
        return HashMap::new();
    }
    let functions = module.functions.iter().map(|(_, f)| f).chain(module.entry_points.iter().map(|ep| &ep.function));
    for function in functions {
        let mut walk = Walk::new(module, function, count);
        stores(&function.body, function, &mut walk, &mut known);
    }
    known.into_iter().filter_map(|(h, v)| Some((h, v?))).collect()
}

/// Folds every store of `block` (and the blocks inside it) into `known`.
fn stores(
    block: &Block,
    function: &Function,
    walk: &mut Walk<'_>,
    known: &mut HashMap<Handle<GlobalVariable>, Option<Value>>,
) {
    for statement in block.iter() {
        match statement {
            Statement::Store { pointer, value } => {
                let Some(global) = stored_global(function, *pointer) else { continue };
                if let Some(entry) = known.get_mut(&global) {
                    let stored = walk.value(*value);
                    *entry = entry.and_then(|v| v.hull(stored?));
                }
            }
            Statement::Block(b) => stores(b, function, walk, known),
            Statement::If { accept, reject, .. } => {
                stores(accept, function, walk, known);
                stores(reject, function, walk, known);
            }
            Statement::Switch { cases, .. } => cases.iter().for_each(|c| stores(&c.body, function, walk, known)),
            Statement::Loop { body, continuing, .. } => {
                stores(body, function, walk, known);
                stores(continuing, function, walk, known);
            }
            // A call's result, an atomic or a pointer passed on: the variable may change in ways not
            // followed here.
            Statement::Call { arguments, .. } => {
                for a in arguments {
                    if let Some(global) = stored_global(function, *a) {
                        known.insert(global, None);
                    }
                }
            }
            _ => {}
        }
    }
}

/// The variable `pointer` stores into: itself, or one of its elements or members.
fn stored_global(function: &Function, pointer: Handle<Expression>) -> Option<Handle<GlobalVariable>> {
    match function.expressions[pointer] {
        Expression::GlobalVariable(g) => Some(g),
        Expression::AccessIndex { base, .. } | Expression::Access { base, .. } => stored_global(function, base),
        _ => None,
    }
}
