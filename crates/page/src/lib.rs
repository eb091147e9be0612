//! A WebGL page's own computations, judged against the lecture rather than through its pictures: the
//! normals it uploads (the lecture's N = N1 + N2 + … at a shared vertex, normalized) and the normal
//! matrix K = (M⁻¹)ᵀ it sets before each draw (the textbook computes it in JavaScript with its
//! matrix library and uploads it with `uniformMatrix4fv(uNMatrix, …)`). A page whose K is M itself, M⁻¹
//! without the transpose, Mᵀ, the identity, or one computed once and never updated after M changed can
//! still look right on the scene it draws; this crate says which it is, from the uniforms of each draw
//! as a browser captured them.
//!
//! Plain data in, plain data out: the capture (a browser's instrumentation of WebGL calls) is another
//! stage's; the verdicts carry `outcome::Message`s, so every text a student reads is a Fluent message.

#![warn(missing_docs)]

pub mod capture;
pub mod drawn;
mod findings;
pub mod function;
mod normal_matrix;
mod normals;

pub use capture::{instrumentation, Capture};
pub use findings::{findings, MeshNormals, PageFindings, PageNames, PICTURE_VERTICES, SMOOTH_ANGLE_DEGREES};
pub use outcome::page::PictureVertex;

pub use normal_matrix::{check_normal_matrices, Draw, NormalMatrixCheck, NormalMatrixMistake, NORMAL_MATRIX_TOLERANCE};
pub use normals::{check_normals, check_normals_as, NormalsCheck, NormalsMistake, Reading, Sharing, NORMALS_TOLERANCE};
