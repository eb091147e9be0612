use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A floating-point scalar the reference can be instantiated with: f32 or f64.
pub trait Real:
    Copy
    + Debug
    + PartialOrd
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    const ZERO: Self;
    const ONE: Self;
    const TWO: Self;
    /// Machine epsilon of the type.
    const EPSILON: Self;
    /// Rounds an f64 to this type (exact for f64).
    fn from_f64(x: f64) -> Self;
    /// Widens to f64 (exact).
    fn to_f64(self) -> f64;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn powf(self, n: Self) -> Self;
    fn is_finite(self) -> bool;
    /// The larger of the two; `max(NaN, x)` is x, as in IEEE maxNum.
    fn max(self, other: Self) -> Self;
    /// The smaller of the two.
    fn min(self, other: Self) -> Self;
    /// arccos, for the angle-weighted vertex normal.
    fn acos(self) -> Self;
    /// The exponent e of |self| = m · 2^e with 1 ≤ m < 2, for finite non-zero `self` (subnormals
    /// included); 0 for zero, NaN and ±∞.
    fn exponent(self) -> i32;
    /// self · 2ⁿ, applied in steps whose factors are each representable, so the result is exact
    /// wherever it is a normal number (the scalings here only ever move values towards 1).
    fn scale_pow2(self, n: i32) -> Self;
}

macro_rules! impl_real {
    ($t:ty, $bits:ty, $mantissa:expr, $bias:expr, $step:expr) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const EPSILON: Self = <$t>::EPSILON;
            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline]
            fn powf(self, n: Self) -> Self {
                <$t>::powf(self, n)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            #[inline]
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            #[inline]
            fn acos(self) -> Self {
                <$t>::acos(self)
            }
            #[inline]
            fn exponent(self) -> i32 {
                if self == 0.0 || !self.is_finite() {
                    return 0;
                }
                let biased = (self.abs().to_bits() >> $mantissa) as i32;
                if biased == 0 {
                    // Subnormal: scale into the normal range first (exact).
                    (self * <$t>::from_bits((($bias + $mantissa) as $bits) << $mantissa)).exponent() - $mantissa
                } else {
                    biased - $bias
                }
            }
            #[inline]
            fn scale_pow2(self, n: i32) -> Self {
                let (mut x, mut n) = (self, n);
                while n != 0 {
                    let k = n.clamp(-$step, $step);
                    x *= <$t>::from_bits((($bias + k) as $bits) << $mantissa);
                    n -= k;
                }
                x
            }
        }
    };
}

// (type, its bits, mantissa bits, exponent bias, largest step 2^step that is a normal number both ways)
impl_real!(f32, u32, 23, 127, 126);
impl_real!(f64, u64, 52, 1023, 1022);

#[cfg(test)]
mod tests {
    use super::Real;

    #[test]
    fn exponent_and_exact_scaling() {
        assert_eq!(1.0f64.exponent(), 0);
        assert_eq!(3.0f32.exponent(), 1);
        assert_eq!(0.75f64.exponent(), -1);
        assert_eq!((-1e30f32).exponent(), 99);
        assert_eq!(f32::from_bits(1).exponent(), -149);
        assert_eq!(f64::from_bits(1).exponent(), -1074);
        assert_eq!(f64::MAX.exponent(), 1023);
        assert_eq!(0.0f64.exponent(), 0);
        assert_eq!(f32::NAN.exponent(), 0);
        assert_eq!(f32::from_bits(1).scale_pow2(149), 1.0);
        assert_eq!(f32::MAX.scale_pow2(-127), f32::MAX / 2f32.powi(127));
        assert_eq!(1e-300f64.scale_pow2(2000).scale_pow2(-2000), 1e-300);
    }
}
