//! The workspace's integration tests (the binary, conformance, goldens, grading), one module per subject
//! (one test binary for the crate: each binary links the whole dependency tree once, so one is
//! built and linked instead of one per file).

mod adversarial_gpu;
mod architecture;
mod assignment;
mod cache;
mod catalog_traps;
mod cli;
mod common;
mod conformance;
mod examples;
mod glsl_cli;
mod golden_repair;
mod goldens;
mod grade_cli;
mod hostile;
mod integrity;
mod output_paths;
mod pages;
mod platforms;
mod pool;
mod quick;
mod specialisation_gpu;
mod stability;
mod templates;
