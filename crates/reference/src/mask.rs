//! The mask: which pixels a conforming GPU may legitimately decide differently.
//!
//! Two inputs: the edge-sharing analysis ([`mark_discontinuous_edges`], after setup), and the
//! per-pixel record the visibility pass keeps (winning depth, the nearest losing depth, the nearest
//! depth of a fragment near a discontinuous edge). Output: one [`framebuffer::Mask`] flag per pixel.
//!
//! - [`Exemption::Coverage`]: a fragment whose sample lies within [`crate::COVERAGE_MARGIN_SUBPIXELS`] of
//!   an edge across which the image is discontinuous could be covered or not on a GPU, and it would
//!   be visible (its depth is not behind the winner's). An edge is continuous only where it is shared,
//!   by the same two vertex *indices* traversed in opposite directions, by exactly two drawn triangles:
//!   then both sides interpolate the same vertex values, and which side covers a sample does not matter.
//!   Boundary and silhouette edges (one drawn triangle) and creases (vertices duplicated to split
//!   normals) are discontinuous.
//! - [`Exemption::Depth`]: the winner's depth and the nearest competitor's (another covering fragment, or
//!   the clear value 1.0) are within [`DEPTH_MARGIN_ULPS`].

use framebuffer::Exemption;

use crate::setup::Triangle;

/// Two depths closer than this many f32 steps (ulps, at their magnitude) could be ordered the other
/// way by a GPU. A GPU's depth comes from its f32 vertex stage (z and w each within ~2 ulps, so z/w
/// within ~5) and f32 plane interpolation (~1–2 ulps); the two fragments' errors add, so a difference
/// under ~8 ulps is not a decision the reference can make for it.
pub const DEPTH_MARGIN_ULPS: u32 = 8;

/// Counts from the edge-sharing analysis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct EdgeCounts {
    /// Edges of drawn triangles shared by index with exactly one other drawn triangle.
    pub shared: usize,
    /// Edges of drawn triangles that are not (boundary, silhouette, crease or non-manifold).
    pub discontinuous: usize,
}

/// Sets [`Triangle::discontinuous`] for every drawn triangle's edges. An edge {i, j} is continuous iff
/// exactly two drawn triangles have it, once as i→j and once as j→i (raster order flips every drawn
/// triangle the same way, so opposite directions put them on opposite sides of the edge). Triangles
/// that are not drawn keep all edges discontinuous. Linear time: edges are bucketed by their smaller
/// vertex index.
pub(crate) fn mark_discontinuous_edges(tris: &mut [Triangle], vertex_count: usize) -> EdgeCounts {
    let edge = |t: &Triangle, k: usize| (t.vertices[(k + 1) % 3], t.vertices[(k + 2) % 3]);
    let mut start = vec![0u32; vertex_count + 1];
    for t in tris.iter().filter(|t| t.drawn) {
        for k in 0..3 {
            let (i, j) = edge(t, k);
            start[i.min(j) as usize + 1] += 1;
        }
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    // Entry: (the larger vertex index, forward = (i < j), triangle position, edge number).
    let mut fill = start.clone();
    let mut entries = vec![(0u32, false, 0u32, 0u8); *start.last().unwrap_or(&0) as usize];
    for (n, t) in tris.iter().enumerate().filter(|(_, t)| t.drawn) {
        for k in 0..3 {
            let (i, j) = edge(t, k);
            let slot = &mut fill[i.min(j) as usize];
            entries[*slot as usize] = (i.max(j), i < j, n as u32, k as u8);
            *slot += 1;
        }
    }
    for t in tris.iter_mut() {
        t.discontinuous = [true; 3];
    }
    let mut counts = EdgeCounts::default();
    for v in 0..vertex_count {
        let bucket = &mut entries[start[v] as usize..start[v + 1] as usize];
        bucket.sort_unstable_by_key(|e| e.0);
        for group in bucket.chunk_by(|a, b| a.0 == b.0) {
            let forward = group.iter().filter(|e| e.1).count();
            let continuous = group.len() == 2 && forward == 1;
            for &(_, _, n, k) in group {
                tris[n as usize].discontinuous[k as usize] = !continuous;
            }
            if continuous {
                counts.shared += 1;
            } else {
                counts.discontinuous += group.len();
            }
        }
    }
    counts
}

/// What the visibility pass knows about one pixel when it is done.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PixelRecord {
    /// The winner's depth, or 1.0 (the clear value) if nothing was drawn.
    pub best: f32,
    /// The nearest other competitor: a losing covering fragment, or 1.0 when a fragment won; +∞ if none.
    pub second: f32,
    /// The smallest depth of a fragment (covered or not) within the margin of a discontinuous edge, or of
    /// a triangle with unstable facing; +∞ if none.
    pub near_edge: f32,
}

/// The exemption flags (as [`framebuffer::Mask::flags`] bits) of a pixel.
pub(crate) fn flags(r: &PixelRecord) -> u8 {
    let mut f = 0;
    // A fragment near a discontinuous edge matters if it is not behind the winner: if it is the
    // winner, losing its coverage changes the pixel; if it is in front, gaining coverage does.
    if r.near_edge <= r.best {
        f |= bit(Exemption::Coverage);
    }
    // Depths are ≥ +0 (see DepthPlane::at), where f32 bits order like the values.
    if r.second.to_bits().saturating_sub(r.best.to_bits()) <= DEPTH_MARGIN_ULPS {
        f |= bit(Exemption::Depth);
    }
    f
}

/// The flag bit of `why`, as [`framebuffer::Mask::flags`] documents it.
pub(crate) const fn bit(why: Exemption) -> u8 {
    match why {
        Exemption::Coverage => 1,
        Exemption::Depth => 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flag_rules() {
        let r = |best, second, near_edge| flags(&PixelRecord { best, second, near_edge });
        assert_eq!(r(0.5, f32::INFINITY, f32::INFINITY), 0);
        assert_eq!(r(0.5, 1.0, 0.5), bit(Exemption::Coverage));
        assert_eq!(r(0.5, 1.0, 0.6), 0);
        assert_eq!(r(1.0, f32::INFINITY, 0.9), bit(Exemption::Coverage));
        let close = f32::from_bits(0.5f32.to_bits() + DEPTH_MARGIN_ULPS);
        assert_eq!(r(0.5, close, f32::INFINITY), bit(Exemption::Depth));
        let far = f32::from_bits(0.5f32.to_bits() + DEPTH_MARGIN_ULPS + 1);
        assert_eq!(r(0.5, far, f32::INFINITY), 0);
        for why in [Exemption::Coverage, Exemption::Depth] {
            let mut m = framebuffer::Mask::none(1, 1);
            m.exempt(0, 0, why);
            assert_eq!(m.flags[0], bit(why), "{why:?}");
        }
    }
}
