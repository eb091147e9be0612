//! The most times a loop's body starts, from its shape in naga's IR.
//!
//! A loop's exit guards are the `if c { ... } else { break; }` / `if c { break; }` at the top of its
//! body where no `continue` can skip them (what naga's WGSL and GLSL front ends make of `for` and
//! `while`; the leaving branch may `return` or `discard` instead), and its `break if`. A guard's
//! condition is bounded if one side of `&&` is (naga lowers a short-circuit `&&` to an `if` before the
//! guard: that is followed too). A comparison bounds the loop when one side is an induction variable
//! (a local variable written only by one `i = i ± step`, in `continuing` or as the body's last
//! statement, with a step that is never 0) and the other a known value, in the direction the variable
//! moves, and the variable cannot wrap around. Its start is what it holds where the loop begins.

use std::collections::{HashMap, HashSet};

use naga::{BinaryOperator, Block, Expression, Handle, Literal, LocalVariable, Statement, UnaryOperator};

use super::bounds::Bound;
use super::dataflow::{int_type, Env, Walk, DEPTH};
use super::interval::{Int, Value};

/// Where a guard is checked in an iteration.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum At {
    /// At the top of the body, before the variable's step; `first`: nothing but emitted expressions
    /// before it, so the iteration it ends does no work.
    Body { first: bool },
    /// `break if`, after the step.
    BreakIf,
}

impl<'a> Walk<'a> {
    /// The loop's bound: the smallest over its guards.
    pub(super) fn bound(
        &mut self,
        body: &'a Block,
        continuing: &'a Block,
        break_if: Option<Handle<Expression>>,
        before: &Env,
    ) -> Bound {
        let mut writes: HashMap<Handle<LocalVariable>, Vec<&'a Statement>> = HashMap::new();
        for part in [body, continuing] {
            self.writes(part, &mut |v, statement| writes.entry(v).or_default().push(statement));
        }
        let top = flatten(body);
        let mut shape = Shape {
            before,
            writes,
            continuing: flatten(continuing),
            last: top.last().copied(),
            continues: continues(body),
            circuits: HashMap::new(),
            guard: 0,
        };
        let mut guards = Vec::new();
        let (mut first, mut may_continue) = (true, false);
        for (index, &statement) in top.iter().enumerate() {
            if let (false, Some((condition, negated))) = (may_continue, guard(statement)) {
                guards.push((condition, negated, At::Body { first }, index));
            }
            match self.short_circuit(statement, &shape) {
                Some((variable, circuit, only_stores)) => {
                    shape.circuits.insert(variable, (index, circuit));
                    // Only computes the condition of the guard after it.
                    first &= only_stores;
                }
                None => first = false,
            }
            may_continue |= continues_in(statement);
        }
        if let Some(condition) = break_if {
            // Evaluated in `continuing`: no short circuit of the body holds there.
            guards.push((condition, true, At::BreakIf, 0));
        }
        let mut best = None;
        for &(condition, negated, at, index) in &guards {
            shape.guard = index;
            let bound = self.guard_bound(condition, negated, at, &shape, &mut HashMap::new(), 0);
            best = best.into_iter().chain(bound).min();
        }
        let mut seen = HashSet::new();
        match best {
            Some(n) => Bound::Proven(n),
            None if guards.iter().any(|g| self.valueless_override(g.0, &mut seen)) => Bound::Elsewhere,
            None => Bound::Unknown,
        }
    }

    /// `a && b` or `a || b` as naga's WGSL front end lowers them (the right side evaluated only when
    /// needed), at the top of a loop's body: `if a { t = b; } else { t = false; }` (`||`:
    /// `if a { t = true; } else { t = b; }`), `t` written nowhere else in the loop. `only_stores`: its
    /// branches do nothing else.
    fn short_circuit(
        &self,
        statement: &'a Statement,
        shape: &Shape<'a, '_>,
    ) -> Option<(Handle<LocalVariable>, Circuit, bool)> {
        let Statement::If { condition, accept, reject } = statement else { return None };
        let (accept, reject) = (flatten(accept), flatten(reject));
        let expressions = &self.function.expressions;
        let store = |s: &Statement| match *s {
            Statement::Store { pointer, value } => match expressions[pointer] {
                Expression::LocalVariable(v) => Some((v, value)),
                _ => None,
            },
            _ => None,
        };
        let is = |value: Handle<Expression>, b: bool| expressions[value] == Expression::Literal(Literal::Bool(b));
        let ((variable, accepted), (other, rejected)) = (store(accept.last()?)?, store(reject.last()?)?);
        if variable != other || shape.writes.get(&variable).map_or(0, Vec::len) != 2 {
            return None;
        }
        let (and, right) = if reject.len() == 1 && is(rejected, false) {
            (true, accepted)
        } else if accept.len() == 1 && is(accepted, true) {
            (false, rejected)
        } else {
            return None;
        };
        Some((variable, Circuit { and, left: *condition, right }, accept.len() == 1 && reject.len() == 1))
    }

    /// Whether `expression` depends on an `override` without a value (reported on its own). `seen`:
    /// the expressions already looked at.
    fn valueless_override(&self, expression: Handle<Expression>, seen: &mut HashSet<Handle<Expression>>) -> bool {
        if !seen.insert(expression) {
            return false;
        }
        let mut on = |h: Handle<Expression>| self.valueless_override(h, seen);
        match self.function.expressions[expression] {
            Expression::Override(o) => self.module.overrides[o].init.is_none(),
            Expression::Binary { left, right, .. } => on(left) || on(right),
            Expression::Unary { expr, .. } | Expression::As { expr, .. } => on(expr),
            Expression::Math { arg, arg1, arg2, .. } => on(arg) || arg1.is_some_and(&mut on) || arg2.is_some_and(on),
            Expression::Select { accept, reject, .. } => on(accept) || on(reject),
            _ => false,
        }
    }

    /// The bound a guard gives: the loop goes on while `condition` (or, `negated`, while it is false).
    /// `memo`: the bounds of the guard's parts already worked out (a condition may share them).
    fn guard_bound(
        &mut self,
        condition: Handle<Expression>,
        negated: bool,
        at: At,
        shape: &Shape<'a, '_>,
        memo: &mut HashMap<(Handle<Expression>, bool), Option<u64>>,
        depth: usize,
    ) -> Option<u64> {
        use BinaryOperator as B;
        if depth > DEPTH {
            return None;
        }
        if let Some(&known) = memo.get(&(condition, negated)) {
            return known;
        }
        let either = |a: Option<u64>, b: Option<u64>| a.into_iter().chain(b).min();
        let mut part = |walk: &mut Self, h, negated| walk.guard_bound(h, negated, at, shape, memo, depth + 1);
        let circuit = self.loaded(condition).and_then(|v| shape.circuits.get(&v)).filter(|(i, _)| *i < shape.guard);
        let function = self.function;
        let bound = match (circuit, &function.expressions[condition]) {
            // Goes on while `a && b`, or while `!(a || b)`: while both sides do.
            (Some(&(_, Circuit { and, left, right })), _) if and != negated => {
                let a = part(self, left, negated);
                either(a, part(self, right, negated))
            }
            (Some(_), _) => None,
            (None, &Expression::Unary { op: UnaryOperator::LogicalNot, expr }) => part(self, expr, !negated),
            (None, &Expression::Binary { op: B::LogicalAnd | B::And, left, right }) if !negated => {
                let a = part(self, left, false);
                either(a, part(self, right, false))
            }
            (None, &Expression::Binary { op: B::LogicalOr | B::InclusiveOr, left, right }) if negated => {
                let a = part(self, left, true);
                either(a, part(self, right, true))
            }
            (None, &Expression::Binary { op, left, right }) => {
                let op = if negated { negate(op) } else { Some(op) };
                match op.and_then(|op| Some((op, mirror(op)?))) {
                    Some((op, mirrored)) => {
                        let a = self.compare(op, left, right, at, shape);
                        either(a, self.compare(mirrored, right, left, at, shape))
                    }
                    None => None,
                }
            }
            _ => None,
        };
        memo.insert((condition, negated), bound);
        bound
    }

    /// The bound of a loop that goes on while `counter op end`, if `counter` is an induction variable.
    fn compare(
        &mut self,
        op: BinaryOperator,
        counter: Handle<Expression>,
        end: Handle<Expression>,
        at: At,
        shape: &Shape<'a, '_>,
    ) -> Option<u64> {
        let variable = self.loaded(counter)?;
        let ty = int_type(self.module, self.function.local_variables[variable].ty)?;
        let step = self.step(variable, shape)?;
        let start = *shape.before.get(&variable)?;
        let end = self.value(end)?;
        trips(op, start, end, step, ty, at)
    }

    /// The step of `variable` if it is the loop's induction variable: written once in the loop, by
    /// `variable = variable ± step` in `continuing` or as the last statement of a body no `continue`
    /// can leave early, with a step that is never 0.
    fn step(&mut self, variable: Handle<LocalVariable>, shape: &Shape<'a, '_>) -> Option<Step> {
        use BinaryOperator as B;
        let &[update] = shape.writes.get(&variable)?.as_slice() else { return None };
        let in_continuing = shape.continuing.iter().any(|s| std::ptr::eq(*s, update));
        let ends_body = shape.last.is_some_and(|s| std::ptr::eq(s, update)) && !shape.continues;
        if !in_continuing && !ends_body {
            return None;
        }
        let Statement::Store { pointer, value } = *update else { return None };
        let expressions = &self.function.expressions;
        if !matches!(expressions[pointer], Expression::LocalVariable(v) if v == variable) {
            return None;
        }
        let Expression::Binary { op, left, right } = expressions[value] else { return None };
        let step = match op {
            B::Add if self.loaded(left) == Some(variable) => Step::of(self.value(right)?),
            B::Add if self.loaded(right) == Some(variable) => Step::of(self.value(left)?),
            B::Subtract if self.loaded(left) == Some(variable) => Step::of(self.value(right)?).back(),
            _ => return None,
        };
        (step.lo >= 1 || step.hi <= -1).then_some(step)
    }
}

/// What an induction variable adds each iteration: `lo..=hi`, negative for a variable going down (a
/// plain range: `i--` on a `u32` adds -1).
#[derive(Clone, Copy, Debug)]
struct Step {
    lo: i128,
    hi: i128,
}

impl Step {
    fn of(value: Value) -> Step {
        Step { lo: value.lo, hi: value.hi }
    }

    /// The step of `i = i - s`.
    fn back(self) -> Step {
        Step { lo: -self.hi, hi: -self.lo }
    }
}

/// What the guards of one loop are checked against, worked out once for the loop.
struct Shape<'a, 'e> {
    /// The variables where the loop begins.
    before: &'e Env,
    /// The statements in the loop (nested ones too) that write each local variable.
    writes: HashMap<Handle<LocalVariable>, Vec<&'a Statement>>,
    /// The statements of `continuing`, and the last of the body ([`flatten`]ed).
    continuing: Vec<&'a Statement>,
    last: Option<&'a Statement>,
    /// Whether the body can `continue` (and so skip its last statement).
    continues: bool,
    /// The short-circuit conditions at the top of the body, by the variable that holds each, with
    /// their position there.
    circuits: HashMap<Handle<LocalVariable>, (usize, Circuit)>,
    /// The position of the guard being bounded in the body (0 for `break if`).
    guard: usize,
}

/// A short-circuit `left && right` (`and`) or `left || right`.
#[derive(Clone, Copy)]
struct Circuit {
    and: bool,
    left: Handle<Expression>,
    right: Handle<Expression>,
}

/// The most times a loop's body starts when it goes on while `counter op end`, the counter starting
/// in `start` and moving by `step` each iteration; `None` if the comparison does not stop a counter
/// moving that way, or the counter could wrap around (then it might never stop).
fn trips(op: BinaryOperator, start: Value, end: Value, step: Step, ty: Int, at: At) -> Option<u64> {
    use BinaryOperator as B;
    let (min, max) = ty.range();
    // `break if` sees the counter after its step.
    let after_step = i128::from(at == At::BreakIf);
    let unit = |s: i128| step.lo == s && step.hi == s;
    // An end that may be any value of its type (an unknown value, converted or capped on one side
    // only) bounds nothing a student wrote: say so, rather than "up to 4294967295 times".
    let open = end.lo != end.hi;
    if open && ((end.hi == max && step.lo >= 1) || (end.lo == min && step.hi <= -1)) {
        return None;
    }
    // The distance the counter covers while the loop goes on, and its smallest step.
    let (distance, stride) = match op {
        B::Less | B::LessEqual | B::NotEqual if step.lo >= 1 => {
            if op == B::NotEqual && !(unit(1) && start.hi + after_step <= end.lo) {
                return None;
            }
            // The largest value that goes on; it and the start must step without wrapping.
            let last = if op == B::LessEqual { end.hi } else { end.hi - 1 };
            if start.hi + step.hi > max || last + step.hi > max {
                return None;
            }
            (last + 1 - start.lo, step.lo)
        }
        B::Greater | B::GreaterEqual | B::NotEqual if step.hi <= -1 => {
            if op == B::NotEqual && !(unit(-1) && start.lo - after_step >= end.hi) {
                return None;
            }
            let last = if op == B::GreaterEqual { end.lo } else { end.lo + 1 };
            if start.lo + step.lo < min || last + step.lo < min {
                return None;
            }
            (start.hi + 1 - last, -step.hi)
        }
        _ => return None,
    };
    let goes_on = ((distance.max(0) + stride - 1) / stride - after_step).max(0);
    // The iteration a guard ends starts too, unless the guard is all it has done.
    let starts = goes_on + i128::from(at != At::Body { first: true });
    Some(u64::try_from(starts).unwrap_or(u64::MAX))
}

/// `!(a op b)` as `a op' b` (integers: no NaN).
fn negate(op: BinaryOperator) -> Option<BinaryOperator> {
    use BinaryOperator as B;
    Some(match op {
        B::Less => B::GreaterEqual,
        B::LessEqual => B::Greater,
        B::Greater => B::LessEqual,
        B::GreaterEqual => B::Less,
        B::Equal => B::NotEqual,
        B::NotEqual => B::Equal,
        _ => return None,
    })
}

/// `a op b` as `b op' a`.
fn mirror(op: BinaryOperator) -> Option<BinaryOperator> {
    use BinaryOperator as B;
    Some(match op {
        B::Less => B::Greater,
        B::LessEqual => B::GreaterEqual,
        B::Greater => B::Less,
        B::GreaterEqual => B::LessEqual,
        B::Equal | B::NotEqual => op,
        _ => return None,
    })
}

/// A statement that ends the loop unless a condition holds: `if c { ... } else { break; }` → `(c,
/// false)`, `if c { break; }` → `(c, true)` (`negated`: the loop goes on while `c` is false). The
/// branch that leaves may do work first, and leave by `return` or `discard` too.
fn guard(statement: &Statement) -> Option<(Handle<Expression>, bool)> {
    let Statement::If { condition, accept, reject } = statement else { return None };
    match (leaves(accept), leaves(reject)) {
        (false, true) => Some((*condition, false)),
        (true, false) => Some((*condition, true)),
        _ => None,
    }
}

/// Whether every way through `block` leaves the loop: it ends with `break`, `return` or `discard`
/// and cannot `continue`.
fn leaves(block: &Block) -> bool {
    let last = flatten(block).last().copied();
    matches!(last, Some(Statement::Break | Statement::Return { .. } | Statement::Kill)) && !continues(block)
}

/// The statements of `block` in order, nested plain blocks opened, `Emit`s left out.
fn flatten(block: &Block) -> Vec<&Statement> {
    let mut out = Vec::new();
    for statement in block.iter() {
        match statement {
            Statement::Emit(_) => {}
            Statement::Block(inner) => out.extend(flatten(inner)),
            other => out.push(other),
        }
    }
    out
}

/// Whether a `continue` of the loop around `block` can be reached in it.
pub(super) fn continues(block: &Block) -> bool {
    block.iter().any(continues_in)
}

fn continues_in(statement: &Statement) -> bool {
    match statement {
        Statement::Continue => true,
        Statement::Block(inner) => continues(inner),
        Statement::If { accept, reject, .. } => continues(accept) || continues(reject),
        Statement::Switch { cases, .. } => cases.iter().any(|c| continues(&c.body)),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn u(lo: i128, hi: i128) -> Value {
        Value::new(lo, hi, Int::U32).unwrap()
    }

    fn up(s: i128) -> Step {
        Step { lo: s, hi: s }
    }

    #[test]
    fn trip_counts_of_counters_going_up_and_down() {
        use BinaryOperator as B;
        let top = At::Body { first: true };
        // for (var i = 0u; i < count; i++), count in 0..=4
        assert_eq!(trips(B::Less, u(0, 0), u(0, 4), up(1), Int::U32, top), Some(4));
        assert_eq!(trips(B::LessEqual, u(0, 0), u(0, 4), up(1), Int::U32, top), Some(5));
        assert_eq!(trips(B::Less, u(0, 0), u(10, 10), up(3), Int::U32, top), Some(4), "0, 3, 6, 9");
        // A guard after other work: the iteration it ends has started.
        assert_eq!(trips(B::Less, u(0, 0), u(4, 4), up(1), Int::U32, At::Body { first: false }), Some(5));
        // loop { ...; continuing { i++; break if i >= 4u; } }: the body runs for 0, 1, 2, 3.
        assert_eq!(trips(B::Less, u(0, 0), u(4, 4), up(1), Int::U32, At::BreakIf), Some(4));
        // A start past the end: no iteration.
        assert_eq!(trips(B::Less, u(9, 9), u(4, 4), up(1), Int::U32, top), Some(0));
        // for (var i = 10; i > 0; i--)
        let i = |lo, hi| Value::new(lo, hi, Int::I32).unwrap();
        assert_eq!(trips(B::Greater, i(10, 10), i(0, 0), up(-1), Int::I32, top), Some(10));
        assert_eq!(trips(B::GreaterEqual, i(10, 10), i(0, 0), up(-2), Int::I32, top), Some(6));
        // `!=` only with a unit step towards the end.
        assert_eq!(trips(B::NotEqual, u(0, 0), u(4, 4), up(1), Int::U32, top), Some(4));
        assert_eq!(trips(B::NotEqual, u(0, 0), u(4, 4), up(2), Int::U32, top), None);
        assert_eq!(trips(B::NotEqual, u(5, 5), u(4, 4), up(1), Int::U32, top), None);
        // The wrong direction, and a counter that wraps (`i >= 0u` holds for every u32).
        assert_eq!(trips(B::Less, u(0, 0), u(4, 4), up(-1), Int::U32, top), None);
        assert_eq!(trips(B::GreaterEqual, u(3, 3), u(0, 0), up(-1), Int::U32, top), None);
        assert_eq!(trips(B::Less, u(0, 0), u(u32::MAX.into(), u32::MAX.into()), up(2), Int::U32, top), None);
    }
}
