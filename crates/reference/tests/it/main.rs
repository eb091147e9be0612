//! The reference crate's integration tests, one module per subject
//! (one test binary for the crate: each binary links the whole dependency tree once, so one is
//! built and linked instead of one per file).

mod adversarial;
mod common;
mod mask;
mod raster;
mod reflection;
mod shading;
mod specialisation;
mod threads;
mod watertight;
