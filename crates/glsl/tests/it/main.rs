//! The glsl crate's integration tests, one module per subject
//! (one test binary for the crate: each binary links the whole dependency tree once, so one is
//! built and linked instead of one per file).

mod front_end;
mod interfaces;
mod model_answers;
mod places;
