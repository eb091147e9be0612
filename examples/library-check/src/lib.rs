//! A stand-in for a real crate with its own lighting shaders: `shaders/lit.wgsl` is its Phong shader.

/// The crate's Phong shader, as it would ship it.
pub const LIT_WGSL: &str = include_str!("../shaders/lit.wgsl");
