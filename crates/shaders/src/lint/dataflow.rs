//! One function's walk in execution order: the values every integer expression can take where naga
//! emits it, and the function's loops and calls as a tree ([`super::bounds::Node`]).
//!
//! Values ([`Value`], [`super::interval`]) come from literals, `const`s, `override`s (their default:
//! the renderer sets none for a submission), the contract's light count (`lighting.count`,
//! `0..=`[`LIGHT_COUNT_MAX`]), local variables whose last store is known, and arithmetic on these;
//! anything else (another uniform, an argument, a vertex input, a float) is unknown. A loop forgets
//! the variables it writes, in every iteration and after it; an `if` keeps what both branches agree on.

use std::collections::{HashMap, HashSet};

use naga::{
    BinaryOperator, Block, Expression, Function, GlobalVariable, Handle, Literal, LocalVariable, MathFunction, Module,
    Scalar, Span, Statement, Type, TypeInner, UnaryOperator,
};

use super::bounds::{Bound, LightCount, Node, LIGHT_COUNT_MAX};
use super::interval::{Int, Value};
use super::trips::continues;

/// What local variables hold at a point: a variable missing is unknown.
pub(super) type Env = HashMap<Handle<LocalVariable>, Value>;

/// One function's walk: the values of its expressions, and its loops as a tree.
pub(super) struct Walk<'a> {
    pub module: &'a Module,
    pub function: &'a Function,
    pub count: Option<LightCount>,
    pub never_ending: Vec<Span>,
    /// The value of each expression emitted so far, as it was where it was emitted.
    pub emitted: HashMap<Handle<Expression>, Option<Value>>,
    /// The values of the function's expressions that depend on no variable (literals, constants).
    pub fixed: HashMap<Handle<Expression>, Option<Value>>,
    /// The values of the module's constant expressions (`const`s, `override` defaults).
    pub globals: HashMap<Handle<Expression>, Option<Value>>,
    /// The values of the module's integer `var<private>` variables ([`super::privates`]).
    pub privates: HashMap<Handle<GlobalVariable>, Value>,
}

/// How deep an expression is followed through constants and operands not emitted on their own.
pub(super) const DEPTH: usize = 64;

impl<'a> Walk<'a> {
    /// A walk of `function` that knows nothing yet (no loops found, no private variable's values).
    pub(super) fn new(module: &'a Module, function: &'a Function, count: Option<LightCount>) -> Self {
        Walk {
            module,
            function,
            count,
            never_ending: Vec::new(),
            emitted: HashMap::new(),
            fixed: HashMap::new(),
            globals: HashMap::new(),
            privates: HashMap::new(),
        }
    }

    /// The value of the module's constant expression `expression` (a `const`, an initializer).
    pub(super) fn constant(&mut self, expression: Handle<Expression>) -> Option<Value> {
        self.global(expression, 0)
    }

    /// The variables at the function's start: their initializer, or zero (WGSL's default).
    pub(super) fn entry(&mut self) -> Env {
        let function = self.function;
        function
            .local_variables
            .iter()
            .filter_map(|(handle, var)| {
                let ty = int_type(self.module, var.ty)?;
                let value = match var.init {
                    Some(init) => self.value(init)?,
                    None => Value::exactly(0, ty)?,
                };
                Some((handle, value))
            })
            .collect()
    }

    /// Walks `block` from `env` (left as it is after the block), and returns its loops and calls.
    pub(super) fn block(&mut self, block: &'a Block, env: &mut Env) -> Vec<Node> {
        let expressions = &self.function.expressions;
        let mut nodes = Vec::new();
        for (statement, span) in block.span_iter() {
            match statement {
                Statement::Emit(range) => {
                    for handle in range.clone() {
                        let value = self.compute(handle, Some(env), 0);
                        self.emitted.insert(handle, value);
                    }
                }
                Statement::Store { pointer, value } => {
                    if let Some(variable) = self.root(*pointer) {
                        let whole = matches!(expressions[*pointer], Expression::LocalVariable(_));
                        match self.value(*value).filter(|_| whole) {
                            Some(value) => env.insert(variable, value),
                            None => env.remove(&variable),
                        };
                    }
                }
                Statement::Call { function, arguments, .. } => {
                    for variable in arguments.iter().filter_map(|a| self.root(*a)) {
                        env.remove(&variable);
                    }
                    nodes.push(Node::Call(*function));
                }
                Statement::Atomic { pointer, .. } => {
                    if let Some(variable) = self.root(*pointer) {
                        env.remove(&variable);
                    }
                }
                Statement::Block(inner) => nodes.extend(self.block(inner, env)),
                Statement::If { condition, accept, reject } => match self.constant_bool(*condition) {
                    // A branch never taken cannot run a loop.
                    Some(true) => nodes.extend(self.block(accept, env)),
                    Some(false) => nodes.extend(self.block(reject, env)),
                    None => {
                        let mut after_accept = env.clone();
                        nodes.extend(self.block(accept, &mut after_accept));
                        let mut after_reject = env.clone();
                        nodes.extend(self.block(reject, &mut after_reject));
                        *env = merge(&after_accept, &after_reject);
                    }
                },
                Statement::Switch { cases, .. } => {
                    // A case may fall through into the next: forget what any case writes first.
                    let mut written = HashSet::new();
                    for case in cases {
                        self.writes(&case.body, &mut |v, _| {
                            written.insert(v);
                        });
                    }
                    env.retain(|v, _| !written.contains(v));
                    for case in cases {
                        nodes.extend(self.block(&case.body, &mut env.clone()));
                    }
                }
                Statement::Loop { body, continuing, break_if } => {
                    let before = env.clone();
                    let mut written = HashSet::new();
                    for part in [body, continuing] {
                        self.writes(part, &mut |v, _| {
                            written.insert(v);
                        });
                    }
                    // In any iteration, and after the loop, what the loop writes is unknown.
                    env.retain(|v, _| !written.contains(v));
                    let mut inner = env.clone();
                    let mut children = self.block(body, &mut inner);
                    // A `continue` reaches `continuing` from the middle of the body.
                    let mut tail = if continues(body) { env.clone() } else { inner };
                    children.extend(self.block(continuing, &mut tail));
                    let bound = if self.never_ending.contains(span) {
                        Bound::Elsewhere
                    } else {
                        self.bound(body, continuing, *break_if, &before)
                    };
                    nodes.push(Node::Loop { span: *span, bound, body: children });
                }
                _ => {}
            }
        }
        nodes
    }

    /// The local variable `expression` loads, if it is `Load` of one.
    pub(super) fn loaded(&self, expression: Handle<Expression>) -> Option<Handle<LocalVariable>> {
        let expressions = &self.function.expressions;
        let Expression::Load { pointer } = expressions[expression] else { return None };
        match expressions[pointer] {
            Expression::LocalVariable(v) => Some(v),
            _ => None,
        }
    }

    /// The local variable a pointer points into (`v`, `v.x`, `v[i]`).
    pub(super) fn root(&self, mut pointer: Handle<Expression>) -> Option<Handle<LocalVariable>> {
        loop {
            match self.function.expressions[pointer] {
                Expression::LocalVariable(v) => return Some(v),
                Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => pointer = base,
                _ => return None,
            }
        }
    }

    /// Calls `found` with each local variable `block` (nested blocks and loops too) may write, and the
    /// statement that writes it: a store, or a call or atomic given a pointer into it.
    pub(super) fn writes(&self, block: &'a Block, found: &mut dyn FnMut(Handle<LocalVariable>, &'a Statement)) {
        for statement in block.iter() {
            match statement {
                Statement::Store { pointer, .. } | Statement::Atomic { pointer, .. } => {
                    if let Some(v) = self.root(*pointer) {
                        found(v, statement);
                    }
                }
                Statement::Call { arguments, .. } => {
                    for v in arguments.iter().filter_map(|a| self.root(*a)) {
                        found(v, statement);
                    }
                }
                Statement::Block(inner) => self.writes(inner, found),
                Statement::If { accept, reject, .. } => {
                    self.writes(accept, found);
                    self.writes(reject, found);
                }
                Statement::Switch { cases, .. } => cases.iter().for_each(|c| self.writes(&c.body, found)),
                Statement::Loop { body, continuing, .. } => {
                    self.writes(body, found);
                    self.writes(continuing, found);
                }
                _ => {}
            }
        }
    }

    /// The value of a boolean condition that is a literal or a `const`, if it is one.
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

    /// The value of `expression` where it is used: as emitted, or (not emitted: a literal, a constant)
    /// what it always is.
    pub(super) fn value(&mut self, expression: Handle<Expression>) -> Option<Value> {
        self.operand(expression, 0)
    }

    fn operand(&mut self, expression: Handle<Expression>, depth: usize) -> Option<Value> {
        if let Some(&value) = self.emitted.get(&expression) {
            return value;
        }
        if let Some(&value) = self.fixed.get(&expression) {
            return value;
        }
        let value = self.compute(expression, None, depth);
        self.fixed.insert(expression, value);
        value
    }

    /// The value of a function expression, with `env` the variables where it is emitted (`None`: an
    /// expression that depends on none).
    fn compute(&mut self, expression: Handle<Expression>, env: Option<&Env>, depth: usize) -> Option<Value> {
        if depth > DEPTH {
            return None;
        }
        let (module, function) = (self.module, self.function);
        let count = Value::new(0, LIGHT_COUNT_MAX.into(), Int::U32);
        match function.expressions[expression] {
            Expression::Load { pointer } => match function.expressions[pointer] {
                Expression::LocalVariable(v) => env?.get(&v).copied(),
                Expression::GlobalVariable(g) => self.privates.get(&g).copied(),
                Expression::AccessIndex { base, index } if self.is_count(base, index) => count,
                _ => None,
            },
            // `let l = lighting;` then `l.count`.
            Expression::AccessIndex { base, index } => match function.expressions[base] {
                Expression::Load { pointer } if self.is_count(pointer, index) => count,
                _ => None,
            },
            Expression::Constant(c) => self.global(module.constants[c].init, depth + 1),
            Expression::Override(o) => self.global(module.overrides[o].init?, depth + 1),
            Expression::ZeroValue(ty) => Value::exactly(0, int_type(module, ty)?),
            ref other => self.combine(other, false, depth),
        }
    }

    /// Whether `base.member`'s member `index` is the light count (`base` the lighting block).
    fn is_count(&self, base: Handle<Expression>, index: u32) -> bool {
        let Expression::GlobalVariable(variable) = self.function.expressions[base] else { return false };
        self.count == Some(LightCount { variable, member: index })
    }

    /// The value of one of the module's constant expressions.
    fn global(&mut self, expression: Handle<Expression>, depth: usize) -> Option<Value> {
        if let Some(&value) = self.globals.get(&expression) {
            return value;
        }
        let module = self.module;
        let value = match module.global_expressions[expression] {
            _ if depth > DEPTH => None,
            Expression::Constant(c) => self.global(module.constants[c].init, depth + 1),
            Expression::Override(o) => module.overrides[o].init.and_then(|init| self.global(init, depth + 1)),
            Expression::ZeroValue(ty) => int_type(module, ty).and_then(|ty| Value::exactly(0, ty)),
            ref other => self.combine(other, true, depth),
        };
        self.globals.insert(expression, value);
        value
    }

    /// Literals and arithmetic, in the function's arena or (`global`) the module's.
    fn combine(&mut self, expression: &Expression, global: bool, depth: usize) -> Option<Value> {
        let of = |walk: &mut Self, h: Handle<Expression>| {
            if global {
                walk.global(h, depth + 1)
            } else {
                walk.operand(h, depth + 1)
            }
        };
        match *expression {
            Expression::Literal(literal) => literal_value(literal),
            Expression::Binary { op, left, right } => {
                let (a, b) = (of(self, left)?, of(self, right)?);
                match op {
                    BinaryOperator::Add => a.add(b),
                    BinaryOperator::Subtract => a.sub(b),
                    BinaryOperator::Multiply => a.mul(b),
                    BinaryOperator::Divide => a.div(b),
                    BinaryOperator::Modulo => a.rem(b),
                    BinaryOperator::And => a.and(b),
                    _ => None,
                }
            }
            Expression::Unary { op: UnaryOperator::Negate, expr } => of(self, expr)?.neg(),
            // An unknown operand of `min`, `max` or `clamp` may be any value of the type the known one
            // has (their operands share one), so `min(u32(x), 8u)` or `min(n, MAX)` is still bounded.
            Expression::Math { fun, arg, arg1, arg2, .. } => {
                let x = of(self, arg);
                let (b, c) = (arg1.and_then(|h| of(self, h)), arg2.and_then(|h| of(self, h)));
                let known = x.or(b).or(c)?;
                let any = |v: Option<Value>| v.or_else(|| Value::any(known.ty));
                match (fun, arg1, arg2) {
                    (MathFunction::Min, Some(_), _) => any(x)?.min(any(b)?),
                    (MathFunction::Max, Some(_), _) => any(x)?.max(any(b)?),
                    (MathFunction::Clamp, Some(_), Some(_)) => any(x)?.max(any(b)?)?.min(any(c)?),
                    _ => None,
                }
            }
            // A conversion gives some value of its integer type: exactly the operand's where it fits,
            // else (a float, a value the cast wraps, an unknown one) any (WGSL clamps a float to the range).
            Expression::As { expr, kind, convert } => {
                let x = of(self, expr);
                let width = convert.unwrap_or(match x.map(|x| x.ty) {
                    Some(Int::U64 | Int::I64) => 8,
                    _ => 4,
                });
                let target = Int::of(Scalar { kind, width })?;
                x.and_then(|x| x.cast(target)).or_else(|| Value::any(target))
            }
            Expression::Select { accept, reject, .. } => of(self, accept)?.hull(of(self, reject)?),
            _ => None,
        }
    }
}

/// The variables both states know, each with the values of either.
fn merge(a: &Env, b: &Env) -> Env {
    a.iter().filter_map(|(v, x)| Some((*v, x.hull(*b.get(v)?)?))).collect()
}

pub(super) fn int_type(module: &Module, ty: Handle<Type>) -> Option<Int> {
    match module.types[ty].inner {
        TypeInner::Scalar(scalar) => Int::of(scalar),
        _ => None,
    }
}

fn literal_value(literal: Literal) -> Option<Value> {
    match literal {
        Literal::U32(v) => Value::exactly(v.into(), Int::U32),
        Literal::I32(v) => Value::exactly(v.into(), Int::I32),
        Literal::U64(v) => Value::exactly(v.into(), Int::U64),
        Literal::I64(v) => Value::exactly(v.into(), Int::I64),
        Literal::AbstractInt(v) => Value::exactly(v.into(), Int::Abstract),
        _ => None,
    }
}
