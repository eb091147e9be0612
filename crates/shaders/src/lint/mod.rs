//! Static checks of a validated module that protect the GPU, before any pipeline is built: a loop
//! that can never end, or that runs more than [`LOOP_ITERATION_BUDGET`] times for one vertex or pixel
//! (or whose bound cannot be proven), would hang a real GPU (software rasterizers cut loops short, so
//! it would even pass), and a huge private array crashes drivers while they compile the pipeline.
//!
//! Each problem is plain data: a stable [`LintProblem::id`], its arguments as fields (for translated
//! messages) and an English `Display` in words a student understands.

mod bounds;
mod dataflow;
mod interval;
mod loops;
mod memory;
mod privates;
mod trips;

use crate::{Location, Validated};

pub use bounds::LOOP_ITERATION_BUDGET;
pub use memory::PRIVATE_MEMORY_BUDGET;

/// A reason not to hand a module to a GPU.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LintProblem {
    /// A `loop`, `while` or `for` that nothing can leave: no reachable `break` of its own, `break if`,
    /// `return` or `discard`. `location` is the loop's first keyword.
    LoopNeverEnds { location: Location, function: String },
    /// A loop that may run `iterations` times for one vertex or pixel, over `limit`
    /// ([`LOOP_ITERATION_BUDGET`]): the product of its bound and those of the loops around it (and of
    /// the loops in the functions it calls). `location` is the loop's first keyword, the innermost
    /// loop where the product goes over.
    LoopTooLong { location: Location, function: String, iterations: u64, limit: u64 },
    /// A loop whose number of iterations cannot be shown to stay within `limit`: its condition is not
    /// a counter stepped by a constant and compared with a known value (a constant, an `override`'s
    /// default, `lighting.count`). `location` is the loop's first keyword.
    LoopBoundUnknown { location: Location, function: String, limit: u64 },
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
            LintProblem::LoopTooLong { .. } => "loop-too-long",
            LintProblem::LoopBoundUnknown { .. } => "loop-bound-unknown",
            LintProblem::FunctionMemoryTooLarge { .. } => "function-memory-too-large",
            LintProblem::PrivateMemoryTooLarge { .. } => "private-memory-too-large",
            LintProblem::OverrideWithoutValue { .. } => "override-without-value",
        }
    }

    /// The problem's fields as named message arguments, its location aside (`function`, `variable`,
    /// `bytes`, `limit`, `iterations`, `name`): what a translated message is built from.
    pub fn args(&self) -> Vec<(&'static str, String)> {
        match self {
            LintProblem::LoopNeverEnds { function, .. } => vec![("function", function.clone())],
            LintProblem::LoopTooLong { function, iterations, limit, .. } => vec![
                ("function", function.clone()),
                ("iterations", iterations.to_string()),
                ("limit", limit.to_string()),
            ],
            LintProblem::LoopBoundUnknown { function, limit, .. } => {
                vec![("function", function.clone()), ("limit", limit.to_string())]
            }
            LintProblem::FunctionMemoryTooLarge { function, variable, bytes, limit, .. } => vec![
                ("function", function.clone()),
                ("variable", variable.clone()),
                ("bytes", bytes.to_string()),
                ("limit", limit.to_string()),
            ],
            LintProblem::PrivateMemoryTooLarge { variable, bytes, limit, .. } => {
                vec![("variable", variable.clone()), ("bytes", bytes.to_string()), ("limit", limit.to_string())]
            }
            LintProblem::OverrideWithoutValue { name, .. } => vec![("name", name.clone())],
        }
    }

    /// Where in the source the problem is.
    pub fn location(&self) -> &Location {
        match self {
            LintProblem::LoopNeverEnds { location, .. }
            | LintProblem::LoopTooLong { location, .. }
            | LintProblem::LoopBoundUnknown { location, .. }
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
            LintProblem::LoopTooLong { location, function, iterations, limit } => write!(
                f,
                "{location}: this loop can run up to {iterations} times for every vertex or pixel (counting the \
                 loops around it and those in the functions it calls), but a shader may run at most {limit}, so \
                 on a real GPU `{function}` would take far too long (a software renderer cuts such loops short, \
                 so the images may even look right); loop only over the lights in use: \
                 `for (var j = 0u; j < lighting.count; j++)`"
            ),
            LintProblem::LoopBoundUnknown { location, function, limit } => write!(
                f,
                "{location}: shadecheck cannot tell how many times this loop runs, so on a real GPU `{function}` \
                 might never finish; write it as `for (var j = 0u; j < lighting.count; j++)`: a counter changed \
                 only by its own step (`j++`), compared with a constant or `lighting.count`, so that shadecheck \
                 can see it runs at most {limit} times for every vertex or pixel"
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
    lint_module(&validated.module, &|span: naga::Span| {
        let offset = span.to_range().map_or(0, |r| r.start);
        Location::at(&validated.path, &validated.source, offset)
    })
}

/// [`lint`] of a naga module from any front end, `at` turning its spans into places in the file the
/// person wrote (the GLSL front end's module maps into the student's GLSL, not into its translation).
pub fn lint_module(module: &naga::Module, at: &dyn Fn(naga::Span) -> Location) -> Vec<LintProblem> {
    let functions = module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|ep| &ep.function))
        .map(|f| (f.name.clone().unwrap_or_else(|| "?".into()), f));
    let mut bounds = bounds::Bounds::new(module);
    let mut problems = Vec::new();
    for (name, function) in functions {
        for span in loops::never_ending(module, function) {
            problems.push(LintProblem::LoopNeverEnds { location: at(span), function: name.clone() });
        }
        for found in bounds.check(function) {
            let (location, function, limit) = (at(found.span), name.clone(), LOOP_ITERATION_BUDGET);
            problems.push(match found.iterations {
                Some(iterations) => LintProblem::LoopTooLong { location, function, iterations, limit },
                None => LintProblem::LoopBoundUnknown { location, function, limit },
            });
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
