//! Per-invocation memory: the variables every vertex or pixel holds for itself. A driver allocates
//! them for every invocation in flight, so a big one exhausts memory while the pipeline is built
//! (`var big: array<f32, 100000000>` in a function took lavapipe to 6.2 GB and a crash, even unused).

use naga::{AddressSpace, Expression, Function, Handle, Module, Span, Type, TypeInner};

/// The bytes of per-invocation memory a shader may use: for the `var`s of one function together, and
/// for the module's `var<private>`s together. These are WGSL's own limits ("Maximum combined
/// byte-size of all variables instantiated in the function address space that are declared in a
/// single function", and the same for the private address space: 8192 each, WGSL §Limits): the
/// most every implementation must accept, so a shader within them is portable, and a lighting shader
/// needs a few hundred bytes.
pub const PRIVATE_MEMORY_BUDGET: u64 = 8192;

/// A group of variables over the budget.
pub(super) struct OverBudget {
    /// Their bytes together.
    pub bytes: u64,
    /// The name of the largest one.
    pub largest: String,
    /// Where it is declared.
    pub span: Span,
}

/// The size of `ty` in bytes; a type too large for naga to size counts as larger than any budget.
fn size(module: &Module, ty: Handle<Type>) -> u64 {
    module.types[ty].inner.try_size(module.to_ctx()).map_or(u64::MAX, u64::from)
}

/// The sum and the largest of `items` (name, bytes, span), if the sum is over the budget.
fn over_budget(items: impl Iterator<Item = (String, u64, Span)>) -> Option<OverBudget> {
    let mut bytes = 0u64;
    let mut largest: Option<(String, u64, Span)> = None;
    for (name, size, span) in items {
        bytes = bytes.saturating_add(size);
        if largest.as_ref().is_none_or(|(_, most, _)| size > *most) {
            largest = Some((name, size, span));
        }
    }
    let (largest, _, span) = largest?;
    (bytes > PRIVATE_MEMORY_BUDGET).then_some(OverBudget { bytes, largest, span })
}

/// `function`'s local variables (used or not) and the array values it names with `let`
/// (`let a = array<f32, N>();`, which a backend materializes in the same memory), if together they
/// are over the budget. A value that only initializes or is stored into a variable is not counted
/// again.
pub(super) fn function_over_budget(module: &Module, function: &Function) -> Option<OverBudget> {
    let variables = function.local_variables.iter().map(|(handle, var)| {
        let name = var.name.clone().unwrap_or_else(|| "?".into());
        (name, size(module, var.ty), function.local_variables.get_span(handle))
    });
    let values = function.named_expressions.iter().filter_map(|(&handle, name)| {
        let ty = match function.expressions[handle] {
            Expression::ZeroValue(ty) | Expression::Compose { ty, .. } => ty,
            _ => return None,
        };
        matches!(module.types[ty].inner, TypeInner::Array { .. })
            .then(|| (name.clone(), size(module, ty), function.expressions.get_span(handle)))
    });
    over_budget(variables.chain(values))
}

/// The module's `var<private>` variables, if together they are over the budget.
pub(super) fn private_over_budget(module: &Module) -> Option<OverBudget> {
    over_budget(module.global_variables.iter().filter(|(_, var)| var.space == AddressSpace::Private).map(
        |(handle, var)| {
            let name = var.name.clone().unwrap_or_else(|| "?".into());
            (name, size(module, var.ty), module.global_variables.get_span(handle))
        },
    ))
}
