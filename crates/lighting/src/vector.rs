//! The two traits that let every formula be written once for glam's f32 and f64 types.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Mul, Neg, Sub};

use glam::{DMat3, DVec3, Mat3, Vec3};

use crate::Real;

/// A 3-vector of [`Real`]s: glam's `Vec3` or `DVec3`. `a * b` is the per-channel product (⊙).
pub trait Vector3:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + AddAssign
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<Output = Self>
    + Mul<<Self as Vector3>::Real, Output = Self>
{
    type Real: Real;
    const ZERO: Self;
    fn new(x: Self::Real, y: Self::Real, z: Self::Real) -> Self;
    fn to_array(self) -> [Self::Real; 3];
    fn dot(self, other: Self) -> Self::Real;
    fn cross(self, other: Self) -> Self;
    /// Euclidean length, computed naively (may overflow or underflow; see [`crate::normalize`]).
    fn length(self) -> Self::Real {
        self.dot(self).sqrt()
    }
    fn from_f64s(v: [f64; 3]) -> Self {
        Self::new(Self::Real::from_f64(v[0]), Self::Real::from_f64(v[1]), Self::Real::from_f64(v[2]))
    }
}

/// A 3×3 matrix of [`Real`]s: glam's `Mat3` or `DMat3`, stored by columns.
pub trait Matrix3: Copy + Debug + PartialEq + Send + Sync + 'static {
    type Vector: Vector3;
    fn from_cols(x: Self::Vector, y: Self::Vector, z: Self::Vector) -> Self;
    fn col(&self, i: usize) -> Self::Vector;
    /// `self * v`.
    fn transform(&self, v: Self::Vector) -> Self::Vector;
}

macro_rules! impl_vector {
    ($v:ty, $m:ty, $t:ty) => {
        impl Vector3 for $v {
            type Real = $t;
            const ZERO: Self = <$v>::ZERO;
            #[inline]
            fn new(x: $t, y: $t, z: $t) -> Self {
                <$v>::new(x, y, z)
            }
            #[inline]
            fn to_array(self) -> [$t; 3] {
                <$v>::to_array(&self)
            }
            #[inline]
            fn dot(self, other: Self) -> $t {
                <$v>::dot(self, other)
            }
            #[inline]
            fn cross(self, other: Self) -> Self {
                <$v>::cross(self, other)
            }
        }

        impl Matrix3 for $m {
            type Vector = $v;
            #[inline]
            fn from_cols(x: $v, y: $v, z: $v) -> Self {
                <$m>::from_cols(x, y, z)
            }
            #[inline]
            fn col(&self, i: usize) -> $v {
                <$m>::col(self, i)
            }
            #[inline]
            fn transform(&self, v: $v) -> $v {
                *self * v
            }
        }
    };
}

impl_vector!(Vec3, Mat3, f32);
impl_vector!(DVec3, DMat3, f64);
