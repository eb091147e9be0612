//! What a render hands back: the image, its mask, and counts.

use framebuffer::{Image, Mask};

/// The result of [`crate::render`].
#[derive(Clone, Debug, PartialEq)]
pub struct Render {
    /// Linear RGBA f32, row 0 at the top: the colour equation's value where a fragment was written
    /// (alpha 1, colour not clamped, as a float target stores it), (0, 0, 0, 0) elsewhere.
    pub image: Image,
    /// The pixels a conforming GPU may legitimately decide differently; see [`crate::COVERAGE_MARGIN_SUBPIXELS`]
    /// and [`crate::DEPTH_MARGIN_ULPS`].
    pub mask: Mask,
    pub stats: Stats,
    /// (pixel, RGBA) of the other colours a conforming GPU may show on an exempt pixel the reference
    /// covers: another fragment there, shaded at the pixel centre, that could win it instead — one in
    /// front whose edge passes within the margin (it may gain coverage), one tied in depth, or, where
    /// the winner's own edge passes within the margin (it may lose coverage), one behind it. A crease
    /// through a pixel centre gives the face on its other side. Pixel indices are row-major, sorted
    /// (several entries per pixel where several fragments could win). Not part of the golden files.
    pub alternatives: Vec<(u32, [f32; 4])>,
}

/// Counts from one render: what was drawn, how often the depth test ran, and what the mask exempts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Triangles in the index buffer.
    pub triangles: usize,
    /// Front-facing with non-zero snapped area: rasterized.
    pub front: usize,
    /// Back-facing: culled.
    pub back: usize,
    /// Zero snapped area: not drawn.
    pub degenerate: usize,
    /// Triangles (drawn or not) whose facing a one-subpixel change could flip; all their pixels are
    /// coverage candidates.
    pub unstable_facing: usize,
    /// Edges shared by exactly two drawn triangles, by vertex identity (bit-identical position and normal;
    /// continuous, not exempt).
    pub shared_edges: usize,
    /// Edges of drawn triangles across which the image may be discontinuous (boundary, silhouette,
    /// crease, non-manifold), counted once per triangle.
    pub discontinuous_edges: usize,
    /// Covering fragments, i.e. depth tests (≥ `pixels`; equal when nothing overlaps).
    pub fragments: u64,
    /// Pixels with a winning fragment: each shaded exactly once.
    pub pixels: usize,
    /// Pixels exempt for [`framebuffer::Exemption::Coverage`].
    pub coverage_exempt: usize,
    /// Pixels exempt for [`framebuffer::Exemption::Depth`].
    pub depth_exempt: usize,
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} triangles ({} front, {} back, {} degenerate, {} unstable facing), {} shared / {} discontinuous \
             edges, {} fragments, {} pixels, exempt: {} coverage, {} depth",
            self.triangles,
            self.front,
            self.back,
            self.degenerate,
            self.unstable_facing,
            self.shared_edges,
            self.discontinuous_edges,
            self.fragments,
            self.pixels,
            self.coverage_exempt,
            self.depth_exempt
        )
    }
}
