//! Loops whose work has no proven bound. llvmpipe and lavapipe stop any loop after a fixed number of
//! iterations, so a loop that would keep a real GPU busy for minutes
//! (`for (var i = 0u; i < 2000000000u + lighting.count; i++)`) passes every scene there. Over naga's
//! IR, this proves for every loop an upper bound on the number of times its body starts
//! ([`super::trips`], from the values [`super::dataflow`] finds), and multiplies the bounds along the
//! nesting, into the functions a loop calls too: a loop nest over [`LOOP_ITERATION_BUDGET`] for one
//! vertex or pixel, and a loop with no bound it can prove, are reported. Loops one after the other
//! are not added up: the budget is for one nest.

use std::collections::HashMap;
use std::sync::OnceLock;

use naga::{AddressSpace, Function, GlobalVariable, Handle, Module, Scalar, Span, TypeInner};

use super::dataflow::Walk;

/// The most iterations one invocation (one vertex or one pixel) may run in one loop nest: the product
/// of the trip counts of nested loops, through the functions they call. A lighting shader loops over
/// at most 4 lights; 1024 leaves room for small fixed loops (a 16×16 kernel, 8 samples × 4 lights ×
/// a few steps) and is far below what keeps a real GPU busy past a watchdog (the loops run
/// 10^9 times).
pub const LOOP_ITERATION_BUDGET: u64 = 1024;

/// The most lights `lighting.count` can say are in use: the contract's `count: u32, // lights in use,
/// 0..=4`, one per slot of its `array<Light, 4>` (a scene file with more lights is refused).
pub(super) const LIGHT_COUNT_MAX: u32 = 4;

/// A loop that runs too long, or whose bound cannot be proven. `span` is the loop statement's.
pub(super) struct Finding {
    pub span: Span,
    /// The bound of the nest at this loop, over [`LOOP_ITERATION_BUDGET`]; `None`: no bound proven.
    pub iterations: Option<u64>,
}

/// The loop bounds of one module's functions, with each function's own work for its callers.
pub(super) struct Bounds<'a> {
    module: &'a Module,
    count: Option<LightCount>,
    /// The largest loop nest of each function called so far (at least 1).
    weights: HashMap<Handle<Function>, u64>,
    /// What the module's integer `var<private>` variables can hold.
    privates: HashMap<Handle<GlobalVariable>, super::interval::Value>,
}

impl<'a> Bounds<'a> {
    pub fn new(module: &'a Module) -> Self {
        let count = light_count(module);
        Bounds { module, count, weights: HashMap::new(), privates: super::privates::private_values(module, count) }
    }

    /// The loops of `function` over the budget or without a proven bound, outermost first. A loop that
    /// never ends ([`super::loops`]) is left to that check.
    pub fn check(&mut self, function: &'a Function) -> Vec<Finding> {
        let tree = self.loops(function);
        let mut findings = Vec::new();
        self.report(&tree, 1, None, false, &mut findings);
        findings
    }

    fn loops(&self, function: &'a Function) -> Vec<Node> {
        let mut walk = Walk::new(self.module, function, self.count);
        walk.never_ending = super::loops::never_ending(self.module, function);
        walk.privates = self.privates.clone();
        let mut env = walk.entry();
        walk.block(&function.body, &mut env)
    }

    /// The largest loop nest of the function `handle`, for a call inside a loop.
    fn weight(&mut self, handle: Handle<Function>) -> u64 {
        if let Some(&w) = self.weights.get(&handle) {
            return w;
        }
        // WGSL forbids recursion; should a cycle reach here, it counts once.
        self.weights.insert(handle, 1);
        let module = self.module;
        let tree = self.loops(&module.functions[handle]);
        let w = self.report(&tree, 1, None, false, &mut Vec::new());
        self.weights.insert(handle, w);
        w
    }

    /// Multiplies the bounds of `nodes` into `outer` (the product of the loops around them) and
    /// records where a nest first goes over the budget; returns the largest product reached.
    /// `innermost`: the loop around `nodes`; `over`: a loop around them is already reported.
    fn report(
        &mut self,
        nodes: &[Node],
        outer: u64,
        innermost: Option<Span>,
        over: bool,
        findings: &mut Vec<Finding>,
    ) -> u64 {
        let mut most = outer;
        for node in nodes {
            match node {
                Node::Call(handle) => {
                    let own = self.weight(*handle);
                    let times = outer.saturating_mul(own);
                    // A callee over the budget on its own is reported there.
                    if let Some(span) = innermost.filter(|_| times > LOOP_ITERATION_BUDGET && !over) {
                        if own <= LOOP_ITERATION_BUDGET && findings.iter().all(|f| f.span != span) {
                            findings.push(Finding { span, iterations: Some(times) });
                        }
                    }
                    most = most.max(times);
                }
                Node::Loop { span, bound, body } => {
                    let (times, over) = match *bound {
                        Bound::Proven(n) => {
                            let times = outer.saturating_mul(n);
                            if times > LOOP_ITERATION_BUDGET && !over {
                                findings.push(Finding { span: *span, iterations: Some(times) });
                            }
                            (times, over || times > LOOP_ITERATION_BUDGET)
                        }
                        Bound::Unknown => {
                            findings.push(Finding { span: *span, iterations: None });
                            (outer, over)
                        }
                        Bound::Elsewhere => (outer, over),
                    };
                    most = most.max(self.report(body, times, Some(*span), over, findings));
                }
            }
        }
        most
    }
}

/// The contract's light count in a module: the `u32` member at `count`'s offset of the uniform block
/// at the contract's `lighting` binding.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) struct LightCount {
    pub variable: Handle<GlobalVariable>,
    pub member: u32,
}

/// `(group, binding)` of the contract's `Lighting` block and the byte offset of its `count`.
fn contract_count() -> (u32, u32, u32) {
    static AT: OnceLock<(u32, u32, u32)> = OnceLock::new();
    *AT.get_or_init(|| {
        let module = naga::front::wgsl::parse_str(crate::CONTRACT_WGSL).expect("shaders/contract.wgsl parses");
        let found = module.global_variables.iter().find_map(|(_, var)| {
            let at = var.binding.as_ref()?;
            let TypeInner::Struct { members, .. } = &module.types[var.ty].inner else { return None };
            let count = members.iter().find(|m| m.name.as_deref() == Some("count"))?;
            Some((at.group, at.binding, count.offset))
        });
        found.expect("shaders/contract.wgsl declares `count` in a uniform block")
    })
}

/// Where `module` reads the light count: the renderer writes it at the contract's place, whatever the
/// member is called.
fn light_count(module: &Module) -> Option<LightCount> {
    let (group, binding, offset) = contract_count();
    module.global_variables.iter().find_map(|(variable, var)| {
        let at = var.binding.as_ref()?;
        if (at.group, at.binding) != (group, binding) || var.space != AddressSpace::Uniform {
            return None;
        }
        let TypeInner::Struct { members, .. } = &module.types[var.ty].inner else { return None };
        let member = members
            .iter()
            .position(|m| m.offset == offset && module.types[m.ty].inner == TypeInner::Scalar(Scalar::U32))?;
        Some(LightCount { variable, member: u32::try_from(member).ok()? })
    })
}

/// A loop and what it contains, or a call (whose callee's loops multiply into the loops around it).
pub(super) enum Node {
    Loop { span: Span, bound: Bound, body: Vec<Node> },
    Call(Handle<Function>),
}

#[derive(Clone, Copy)]
pub(super) enum Bound {
    /// The body starts at most this many times each time the loop is reached.
    Proven(u64),
    Unknown,
    /// Left to another check: the loop never ends ([`super::loops`]), or its bound is an `override`
    /// without a value.
    Elsewhere,
}
