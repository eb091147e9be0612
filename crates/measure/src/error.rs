//! What can stop a measurement.

/// Why a sweep, a timing or a written file failed.
#[derive(Debug, thiserror::Error)]
pub enum MeasureError {
    #[error("the catalog did not load: {0}")]
    Catalog(#[from] scene::SceneError),
    #[error("{scene} at {side}² × tessellation {tessellation}: {reason}")]
    Variant { scene: String, side: u32, tessellation: f64, reason: String },
    #[error("{what}: the CPU reference could not render it: {source}")]
    Reference { what: String, source: reference::RenderError },
    #[error("{what} on {adapter}: {reason}")]
    Gpu { what: String, adapter: String, reason: String },
    #[error("{what}: {source}")]
    Compare { what: String, source: compare::CompareError },
    #[error("the mistake {0} no longer applies to its model answer: update crates/grade/src/mistakes.rs")]
    Mistake(String),
    #[error("no GPU adapter found; on Debian, `apt-get install mesa-vulkan-drivers` provides Vulkan lavapipe")]
    NoAdapter,
    #[error("the sweep is empty: {0}")]
    Empty(String),
    #[error("running `{command}`: {reason}")]
    Process { command: String, reason: String },
    #[error("the plot: {0}")]
    Plot(String),
    #[error("writing JSON: {0}")]
    Json(#[from] serde_json::Error),
    #[error(transparent)]
    Png(#[from] framebuffer::PngError),
    #[error(transparent)]
    File(#[from] files::FileError),
}
