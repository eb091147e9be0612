//! Why a frame cannot be rendered. Every malformed input is one of these; nothing panics.

/// A frame the reference refuses to render, naming the offending triangle or vertex.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("the mesh has {positions} positions but {normals} normals; every vertex needs exactly one normal")]
    NormalCount { positions: usize, normals: usize },
    #[error("the index buffer holds {len} indices, not a multiple of 3 (a triangle list)")]
    IndexCount { len: usize },
    #[error("triangle {triangle}: index {index} is out of range (the mesh has {vertices} vertices)")]
    IndexOutOfRange { triangle: usize, index: u32, vertices: usize },
    #[error(
        "triangle {triangle}, vertex {vertex}: clip position {clip:?} is outside the depth range (it needs \
         w > 0 and 0 <= z <= w); geometry crossing the near or far plane is not clipped, so keep it inside \
         the view volume's depth range"
    )]
    OutsideDepthRange { triangle: usize, vertex: u32, clip: [f64; 4] },
    #[error("triangle {triangle}, vertex {vertex}: clip position {clip:?} is not finite")]
    NonFinite { triangle: usize, vertex: u32, clip: [f64; 4] },
    #[error(
        "triangle {triangle}, vertex {vertex}: window position ({x}, {y}) lies beyond the guard band of \
         ±{limit} pixels; move the geometry closer to the view"
    )]
    OutsideGuardBand { triangle: usize, vertex: u32, x: f64, y: f64, limit: f64 },
    #[error(
        "the uniform `{field}` holds {value}, which is not finite; every uniform a conforming shader reads \
         must be (scene files are validated so; a frame built by hand must be too)"
    )]
    NonFiniteUniform { field: String, value: f32 },
    #[error("lighting.count = {count}, but there are only 4 light slots")]
    LightCount { count: u32 },
    #[error("the image size {width}x{height} exceeds the limit of {limit} pixels on a side")]
    ImageTooLarge { width: u32, height: u32, limit: u32 },
    #[error("could not build a thread pool of {threads} threads: {source}")]
    ThreadPool { threads: usize, source: rayon::ThreadPoolBuildError },
}
