//! Integer intervals: every value a scalar integer expression can take, as `lo..=hi` with its type.
//! An operation whose result could leave its type's range (and so wrap on a GPU) has no interval:
//! the loop bounds ([`super::bounds`]) treat it as unknown, never as a smaller number.

use naga::{Scalar, ScalarKind};

/// The integer types WGSL (and naga's IR) computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Int {
    U32,
    I32,
    U64,
    I64,
    /// A literal or `const` not given a type yet (`4`); it takes the type of what it meets.
    Abstract,
}

impl Int {
    /// The integer type of `scalar`, if it is one.
    pub fn of(scalar: Scalar) -> Option<Int> {
        match (scalar.kind, scalar.width) {
            (ScalarKind::Uint, 4) => Some(Int::U32),
            (ScalarKind::Sint, 4) => Some(Int::I32),
            (ScalarKind::Uint, 8) => Some(Int::U64),
            (ScalarKind::Sint, 8) => Some(Int::I64),
            (ScalarKind::AbstractInt, _) => Some(Int::Abstract),
            _ => None,
        }
    }

    /// The smallest and the largest value of the type.
    pub fn range(self) -> (i128, i128) {
        match self {
            Int::U32 => (0, u32::MAX.into()),
            Int::I32 => (i32::MIN.into(), i32::MAX.into()),
            Int::U64 => (0, u64::MAX.into()),
            Int::I64 | Int::Abstract => (i64::MIN.into(), i64::MAX.into()),
        }
    }

    /// The type of an operation on `self` and `other`: an abstract operand takes the other's type.
    fn meet(self, other: Int) -> Int {
        if self == Int::Abstract {
            other
        } else {
            self
        }
    }
}

/// The values `lo..=hi` (both inclusive) of type `ty`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Value {
    pub lo: i128,
    pub hi: i128,
    pub ty: Int,
}

impl Value {
    /// `lo..=hi` of `ty`, if it is not empty and within the type's range.
    pub fn new(lo: i128, hi: i128, ty: Int) -> Option<Value> {
        let (min, max) = ty.range();
        (min <= lo && lo <= hi && hi <= max).then_some(Value { lo, hi, ty })
    }

    /// Any value of `ty`: what an integer nothing more is known of may be.
    pub fn any(ty: Int) -> Option<Value> {
        let (lo, hi) = ty.range();
        Value::new(lo, hi, ty)
    }

    /// The one value `v`.
    pub fn exactly(v: i128, ty: Int) -> Option<Value> {
        Value::new(v, v, ty)
    }

    /// The smallest and the largest of `f` over the corners of `self` × `other`.
    fn corners(self, other: Value, f: impl Fn(i128, i128) -> i128) -> Option<Value> {
        let all = [f(self.lo, other.lo), f(self.lo, other.hi), f(self.hi, other.lo), f(self.hi, other.hi)];
        let (lo, hi) = (all.into_iter().min()?, all.into_iter().max()?);
        Value::new(lo, hi, self.ty.meet(other.ty))
    }

    pub fn add(self, other: Value) -> Option<Value> {
        Value::new(self.lo + other.lo, self.hi + other.hi, self.ty.meet(other.ty))
    }

    pub fn sub(self, other: Value) -> Option<Value> {
        Value::new(self.lo - other.hi, self.hi - other.lo, self.ty.meet(other.ty))
    }

    /// Products of values within 64 bits fit in an `i128`.
    pub fn mul(self, other: Value) -> Option<Value> {
        self.corners(other, |a, b| a * b)
    }

    /// WGSL's integer division truncates towards zero; a divisor that may be 0 (WGSL then gives the
    /// dividend) has no interval.
    pub fn div(self, other: Value) -> Option<Value> {
        if other.lo <= 0 && other.hi >= 0 {
            return None;
        }
        self.corners(other, |a, b| a / b)
    }

    /// Only a dividend ≥ 0 and a divisor ≥ 1: then the remainder is in `0..divisor`.
    pub fn rem(self, other: Value) -> Option<Value> {
        (self.lo >= 0 && other.lo >= 1)
            .then(|| Value::new(0, self.hi.min(other.hi - 1), self.ty.meet(other.ty)))
            .flatten()
    }

    /// Only operands ≥ 0: then `a & b` is at most either.
    pub fn and(self, other: Value) -> Option<Value> {
        (self.lo >= 0 && other.lo >= 0).then(|| Value::new(0, self.hi.min(other.hi), self.ty.meet(other.ty))).flatten()
    }

    pub fn neg(self) -> Option<Value> {
        Value::new(-self.hi, -self.lo, self.ty)
    }

    pub fn min(self, other: Value) -> Option<Value> {
        Value::new(self.lo.min(other.lo), self.hi.min(other.hi), self.ty.meet(other.ty))
    }

    pub fn max(self, other: Value) -> Option<Value> {
        Value::new(self.lo.max(other.lo), self.hi.max(other.hi), self.ty.meet(other.ty))
    }

    /// The smallest interval holding both.
    pub fn hull(self, other: Value) -> Option<Value> {
        Value::new(self.lo.min(other.lo), self.hi.max(other.hi), self.ty.meet(other.ty))
    }

    /// The same values in type `ty`: a conversion between integer types keeps a value its target can
    /// hold, and wraps any other (then: no interval).
    pub fn cast(self, ty: Int) -> Option<Value> {
        Value::new(self.lo, self.hi, ty)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn u(lo: i128, hi: i128) -> Value {
        Value::new(lo, hi, Int::U32).unwrap()
    }

    fn i(lo: i128, hi: i128) -> Value {
        Value::new(lo, hi, Int::I32).unwrap()
    }

    #[test]
    fn arithmetic_that_could_wrap_has_no_interval() {
        assert_eq!(u(2_000_000_000, 2_000_000_000).add(u(0, 4)), Some(u(2_000_000_000, 2_000_000_004)));
        assert_eq!(u(4_000_000_000, 4_000_000_000).add(u(0, 4_000_000_000)), None);
        assert_eq!(u(0, 4).sub(u(1, 1)), None, "0u - 1u wraps");
        assert_eq!(i(0, 4).sub(i(1, 1)), Some(i(-1, 3)));
        assert_eq!(i(-3, 2).mul(i(-4, 5)), Some(i(-15, 12)));
        assert_eq!(i(i32::MIN.into(), 0).neg(), None, "-i32::MIN wraps");
        assert_eq!(i(-1, -1).cast(Int::U32), None, "u32(-1) wraps");
        assert_eq!(u(0, 4).cast(Int::I32), Some(i(0, 4)));
    }

    #[test]
    fn division_remainder_min_max_and_abstract_operands() {
        assert_eq!(i(-7, 9).div(i(2, 3)), Some(i(-3, 4)));
        assert_eq!(u(1, 9).div(u(0, 3)), None, "a divisor that may be 0");
        assert_eq!(u(0, 1000).rem(u(8, 8)), Some(u(0, 7)));
        assert_eq!(i(-5, 5).rem(i(8, 8)), None);
        assert_eq!(u(0, 1000).and(u(3, 3)), Some(u(0, 3)));
        assert_eq!(u(0, 4).min(u(4, 4)), Some(u(0, 4)));
        assert_eq!(u(0, 4).max(u(2, 9)), Some(u(2, 9)));
        let four = Value::exactly(4, Int::Abstract).unwrap();
        assert_eq!(four.add(u(0, 4)).map(|v| v.ty), Some(Int::U32));
    }
}
