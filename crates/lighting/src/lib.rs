//! The lecture's lighting formulas ("Sombreamento e Iluminação") as small scalar functions, generic over
//! precision: instantiated with glam's `DVec3`/`DMat3` (f64) for the reference, and with `Vec3`/`Mat3`
//! (f32) for the precision study.
//!
//! # Conventions
//! - Column vectors, column-major matrices (glam's).
//! - All shading vectors live in **eye space**: the camera at the origin looking down −z.
//! - `l` (L) points **from the surface to the light**; `e` (E) points **from the surface to the eye**;
//!   `n` (N) is the unit surface normal. All three are unit length where a function says so
//!   (checked with `debug_assert!`).
//! - A directional light is given by the direction its light **travels**, so L = normalize(−direction),
//!   as in the student contract.
//! - Colours are linear RGB triples; products of colours are per channel (⊙).

mod light;
mod normal;
mod normal_matrix;
mod real;
mod reflect;
mod reflection;
mod shade;
mod vector;

pub use light::{attenuation, Light, LightSource, Material};
pub use normal::{face_normal, normalize, normalize_or_zero, vertex_normals, Degenerate, NormalWeighting};
pub use normal_matrix::{normal_matrix, SingularMatrix, SINGULARITY_THRESHOLD};
pub use real::Real;
pub use reflect::{ambient, blinn_phong_specular, lambert, phong_specular, reflect_about};
pub use reflection::ReflectionModel;
pub use shade::{robust_length, shade, Terms};
pub use vector::{Matrix3, Vector3};
