//! Loops that can never end, found by following naga's control flow: a loop ends only through a
//! reachable `break` of its own, a `break if` that is not constantly false, or a `return` or `discard`
//! anywhere inside it. Branches whose condition is a constant are followed one way only, so `while
//! true {}` (which naga lowers to `loop { if true {} else { break; } }`) is caught.

use naga::{Block, Expression, Function, Handle, Literal, Module, Span, Statement};

/// The spans of the loops of `function` that never end, in source order. Unreachable code is not
/// searched: a loop that never starts cannot hang.
pub(super) fn never_ending(module: &Module, function: &Function) -> Vec<Span> {
    let mut walk = Walk { module, function, never_ending: Vec::new() };
    walk.block(&function.body, BreakTarget::Loop);
    walk.never_ending
}

/// What a `break` in the block being walked leaves.
#[derive(Clone, Copy, PartialEq, Eq)]
enum BreakTarget {
    Loop,
    Switch,
}

/// The ways control can leave a block.
#[derive(Clone, Copy, Default)]
struct Flow {
    /// Control can reach the end of the block.
    falls_through: bool,
    /// A `break` of the innermost loop can be reached.
    breaks_loop: bool,
    /// A `break` of the innermost `switch` can be reached.
    breaks_switch: bool,
    /// A `continue` can be reached.
    continues: bool,
    /// A `return` or `discard` can be reached: it leaves every loop.
    leaves_function: bool,
}

impl Flow {
    /// Adds the exits of a block nested in this one (not its falling through).
    fn absorb(&mut self, inner: Flow) {
        self.breaks_loop |= inner.breaks_loop;
        self.breaks_switch |= inner.breaks_switch;
        self.continues |= inner.continues;
        self.leaves_function |= inner.leaves_function;
    }
}

struct Walk<'a> {
    module: &'a Module,
    function: &'a Function,
    never_ending: Vec<Span>,
}

impl Walk<'_> {
    fn block(&mut self, block: &Block, target: BreakTarget) -> Flow {
        let mut flow = Flow::default();
        let mut reachable = true;
        for (statement, span) in block.span_iter() {
            if !reachable {
                break;
            }
            match statement {
                Statement::Break => {
                    match target {
                        BreakTarget::Loop => flow.breaks_loop = true,
                        BreakTarget::Switch => flow.breaks_switch = true,
                    }
                    reachable = false;
                }
                Statement::Continue => {
                    flow.continues = true;
                    reachable = false;
                }
                Statement::Return { .. } | Statement::Kill => {
                    flow.leaves_function = true;
                    reachable = false;
                }
                Statement::Block(inner) => {
                    let inner = self.block(inner, target);
                    flow.absorb(inner);
                    reachable = inner.falls_through;
                }
                Statement::If { condition, accept, reject } => {
                    let branches = match self.constant_bool(*condition) {
                        Some(true) => [Some(accept), None],
                        Some(false) => [None, Some(reject)],
                        None => [Some(accept), Some(reject)],
                    };
                    reachable = false;
                    for branch in branches.into_iter().flatten() {
                        let inner = self.block(branch, target);
                        flow.absorb(inner);
                        reachable |= inner.falls_through;
                    }
                }
                Statement::Switch { cases, .. } => {
                    reachable = false;
                    for case in cases {
                        let inner = self.block(&case.body, BreakTarget::Switch);
                        // A `break` here leaves the switch, not the loop around it.
                        flow.continues |= inner.continues;
                        flow.leaves_function |= inner.leaves_function;
                        reachable |= inner.breaks_switch || (inner.falls_through && !case.fall_through);
                    }
                }
                Statement::Loop { body, continuing, break_if } => {
                    let (breaks, leaves_function) = self.r#loop(body, continuing, *break_if, *span);
                    flow.leaves_function |= leaves_function;
                    reachable = breaks;
                }
                _ => {}
            }
        }
        flow.falls_through = reachable;
        flow
    }

    /// Walks one loop, records it if it never ends, and returns whether it can break and whether it
    /// can leave the function.
    fn r#loop(
        &mut self,
        body: &Block,
        continuing: &Block,
        break_if: Option<Handle<Expression>>,
        span: Span,
    ) -> (bool, bool) {
        let inner = self.block(body, BreakTarget::Loop);
        let mut breaks = inner.breaks_loop;
        let mut leaves_function = inner.leaves_function;
        if inner.falls_through || inner.continues {
            let tail = self.block(continuing, BreakTarget::Loop);
            leaves_function |= tail.leaves_function;
            let break_if_can_exit = break_if.is_some_and(|c| self.constant_bool(c) != Some(false));
            breaks |= tail.falls_through && break_if_can_exit;
        }
        if !breaks && !leaves_function {
            self.never_ending.push(span);
        }
        (breaks, leaves_function)
    }

    /// The value of a boolean condition that is a constant (a literal or a `const`), if it is one.
    fn constant_bool(&self, expression: Handle<Expression>) -> Option<bool> {
        let literal = |e: &Expression| match e {
            Expression::Literal(Literal::Bool(b)) => Some(*b),
            _ => None,
        };
        match &self.function.expressions[expression] {
            Expression::Constant(c) => literal(&self.module.global_expressions[self.module.constants[*c].init]),
            other => literal(other),
        }
    }
}
