//! Static checks of a validated module that protect the GPU, before any pipeline is built: a loop
//! that can never end would hang a real GPU (software rasterizers often drop it, so it would even
//! pass), and a huge private array crashes drivers while they compile the pipeline.
//!
//! Each problem is plain data: a stable [`LintProblem::id`], its arguments as fields (for translated
//! messages) and an English `Display` in words a student understands.

mod loops;
mod memory;

use crate::{Location, Validated};

pub use memory::PRIVATE_MEMORY_BUDGET;

/// A reason not to hand a module to a GPU.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LintProblem {
    /// A `loop`, `while` or `for` that nothing can leave: no reachable `break` of its own, `break if`,
    /// `return` or `discard`. `location` is the loop's first keyword.
    LoopNeverEnds { location: Location, function: String },
    /// The variables of one function (`var` in the function, and array values it builds) take more
    /// than [`PRIVATE_MEMORY_BUDGET`] bytes for every vertex or pixel. `location` is the largest one.
    FunctionMemoryTooLarge { location: Location, function: String, variable: String, bytes: u64, limit: u64 },
    /// The module's `var<private>` variables take more than [`PRIVATE_MEMORY_BUDGET`] bytes for every
    /// vertex or pixel. `location` is the largest one.
    PrivateMemoryTooLarge { location: Location, variable: String, bytes: u64, limit: u64 },
    /// An `override` declared without a value: the renderer sets no pipeline constants for a
    /// submission, so its pipeline could not be built. `location` is the declaration.
    OverrideWithoutValue { location: Location, name: String },
}

impl LintProblem {
    /// A stable identifier of the kind of problem (the key of its translated message).
    pub fn id(&self) -> &'static str {
        match self {
            LintProblem::LoopNeverEnds { .. } => "loop-never-ends",
            LintProblem::FunctionMemoryTooLarge { .. } => "function-memory-too-large",
            LintProblem::PrivateMemoryTooLarge { .. } => "private-memory-too-large",
            LintProblem::OverrideWithoutValue { .. } => "override-without-value",
        }
    }

    /// Where in the source the problem is.
    pub fn location(&self) -> &Location {
        match self {
            LintProblem::LoopNeverEnds { location, .. }
            | LintProblem::FunctionMemoryTooLarge { location, .. }
            | LintProblem::PrivateMemoryTooLarge { location, .. }
            | LintProblem::OverrideWithoutValue { location, .. } => location,
        }
    }
}

impl std::fmt::Display for LintProblem {
    /// `path:line:column: what is wrong; what to do`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LintProblem::LoopNeverEnds { location, function } => write!(
                f,
                "{location}: this loop never ends: nothing in it leaves the loop (no `break`, `break if`, \
                 `return` or `discard` can be reached), so on a GPU `{function}` would never finish; \
                 give the loop a condition that becomes false"
            ),
            LintProblem::FunctionMemoryTooLarge { location, function, variable, bytes, limit } => write!(
                f,
                "{location}: the variables of `{function}` take {bytes} bytes for every vertex or pixel \
                 (`{variable}` is the largest), but a shader may use at most {limit}; make the array smaller"
            ),
            LintProblem::PrivateMemoryTooLarge { location, variable, bytes, limit } => write!(
                f,
                "{location}: the `var<private>` variables take {bytes} bytes for every vertex or pixel \
                 (`{variable}` is the largest), but a shader may use at most {limit}; make the array smaller"
            ),
            LintProblem::OverrideWithoutValue { location, name } => write!(
                f,
                "{location}: `override {name}` has no value, and the renderer sets none, so the shader could \
                 not run; give it one (`override {name}: u32 = 4u;`) or make it a `const`"
            ),
        }
    }
}

/// Every [`LintProblem`] of `validated`, in source order; empty: safe to hand to a GPU.
pub fn lint(validated: &Validated) -> Vec<LintProblem> {
    let module = &validated.module;
    let at = |span: naga::Span| {
        let offset = span.to_range().map_or(0, |r| r.start);
        Location::at(&validated.path, &validated.source, offset)
    };
    let functions = module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|ep| &ep.function))
        .map(|f| (f.name.clone().unwrap_or_else(|| "?".into()), f));
    let mut problems = Vec::new();
    for (name, function) in functions {
        for span in loops::never_ending(module, function) {
            problems.push(LintProblem::LoopNeverEnds { location: at(span), function: name.clone() });
        }
        if let Some(over) = memory::function_over_budget(module, function) {
            problems.push(LintProblem::FunctionMemoryTooLarge {
                location: at(over.span),
                function: name.clone(),
                variable: over.largest,
                bytes: over.bytes,
                limit: PRIVATE_MEMORY_BUDGET,
            });
        }
    }
    if let Some(over) = memory::private_over_budget(module) {
        problems.push(LintProblem::PrivateMemoryTooLarge {
            location: at(over.span),
            variable: over.largest,
            bytes: over.bytes,
            limit: PRIVATE_MEMORY_BUDGET,
        });
    }
    for (handle, o) in module.overrides.iter() {
        if o.init.is_none() {
            let name = o.name.clone().unwrap_or_else(|| "?".into());
            problems.push(LintProblem::OverrideWithoutValue { location: at(module.overrides.get_span(handle)), name });
        }
    }
    problems.sort_by_key(|p| (p.location().line, p.location().column));
    problems
}

#[cfg(test)]
mod tests;
