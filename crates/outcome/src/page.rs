//! What running a student's WebGL page in a browser showed, beside its shaders' scenes: how the run
//! ended, the JavaScript errors and refused requests, and each of the page's own computations judged
//! (the normals it uploads, the normal matrix at each draw). The checks' verdicts are
//! [`crate::SceneResult`]s named `page-…` among the scenes, so every report and platform format
//! carries them; this is their detail, for the report's pictures and for another process.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::Location;

/// The names of the page's checks among a [`crate::Graded`]'s scenes.
pub const PAGE_CHECKS: [&str; 5] =
    ["page-runs", "page-normals", "page-normals-function", "page-normal-matrix", "page-canvas"];

/// Whether `scene` is one of a page's checks rather than a rendered scene.
pub fn is_page_check(scene: &str) -> bool {
    PAGE_CHECKS.contains(&scene)
}

/// A page's run and its computations judged.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct PageResult {
    /// The page graded, relative to its folder (`index.html`).
    pub entry: String,
    /// `first-frame`, `second-frame` (an animated page, after two frames), `no-draw`, `timed-out`,
    /// `crashed`, `closed`.
    pub ending: String,
    /// Browser start to the capture, seconds.
    pub seconds: f64,
    /// Draw calls recorded, made in all, and animation frames run before the capture.
    pub draws: usize,
    pub draws_seen: u64,
    pub frames: u32,
    /// The canvas after the first frame (a PNG), when images were written.
    pub canvas: Option<PathBuf>,
    /// Uncaught exceptions and unhandled rejections, where they were thrown.
    pub errors: Vec<PageError>,
    /// Requests the page made that were refused: `url — why`.
    pub refused: Vec<String>,
    /// Dialogs and pop-ups the page opened (dismissed).
    pub dialogs: Vec<String>,
    /// Each mesh's normals, judged.
    pub normals: Vec<PageNormals>,
    /// Each draw's normal matrix, judged.
    pub normal_matrices: Vec<PageMatrix>,
}

/// A JavaScript error of the page.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PageError {
    pub text: String,
    /// The page's file, line and column (and that line), when the browser said.
    pub location: Option<Location>,
}

/// One mesh's normals held to N = N1 + N2 + … (normalized) of the faces around each vertex.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PageNormals {
    /// The first draw (1-based) that drew it.
    pub draw: usize,
    pub vertices: usize,
    pub triangles: usize,
    /// `by-index` (the index buffer's vertices share) or `by-position` (separate triangles of a smooth
    /// surface: the vertices at one position share).
    pub sharing: String,
    pub passed: bool,
    /// `unit-face-normals` or `area-weighted`, the reading it matched.
    pub reading: Option<String>,
    /// The vertex (0-based) farthest from the reference, and by how much (largest component).
    pub worst_vertex: Option<usize>,
    pub worst: f64,
    /// The usual mistake: `not-normalized`, `inwards`, `one-face-per-vertex`, `not-merged`, `other`.
    pub mistake: Option<String>,
    /// The vertices as uploaded, those off the reference marked, for the report's picture.
    pub picture: Vec<PictureVertex>,
}

/// A vertex in a mesh's picture: its position and normal as the page uploaded them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PictureVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub wrong: bool,
}

/// One draw's normal matrix N held to K = (M⁻¹)ᵀ of its model-view matrix M.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PageMatrix {
    /// The draw, 1-based.
    pub draw: usize,
    pub passed: bool,
    /// max|N − K| / max|K|.
    pub error: f64,
    /// K's 3×3 by rows (`None`: M is singular), and N's.
    pub expected: Option<[[f64; 3]; 3]>,
    pub found: [[f64; 3]; 3],
    /// `model-view`, `inverse-not-transposed`, `transpose-only`, `identity`, `stale`, `unchanged`, `other`.
    pub mistake: Option<String>,
}
