//! The mask: which pixels a conforming GPU may legitimately decide differently.
//!
//! Two inputs: the edge-sharing analysis ([`discontinuous_edges`], after setup), and what the
//! visibility pass records (per pixel the winning depth; as sparse lists, the depths of competing
//! fragments and of fragments near a discontinuous edge). Output: [`framebuffer::Mask`] flags.
//!
//! - [`Exemption::Coverage`]: a fragment whose sample lies within [`crate::COVERAGE_MARGIN_SUBPIXELS`] of
//!   an edge across which the image is discontinuous could be covered or not on a GPU, and it would
//!   be visible (its depth is not behind the winner's). An edge is continuous only where it is shared,
//!   by the same two vertices traversed in opposite directions, by exactly two drawn triangles: then both
//!   sides interpolate the same vertex values, and which side covers a sample does not matter. Vertices
//!   are the same when their position and normal are bit-identical ([`vertex_ids`]), whatever their
//!   indices, so a seam of duplicated vertices is continuous. Boundary and silhouette edges (one drawn
//!   triangle) and creases (positions duplicated to split normals) are discontinuous.
//! - [`Exemption::Depth`]: the winner's depth and the nearest competitor's (another covering fragment, or
//!   the clear value 1.0) are within [`DEPTH_MARGIN_ULPS`].

use std::collections::HashMap;

use framebuffer::Exemption;
use scene::MeshData;

use crate::setup::Triangle;

/// Two depths closer than this many f32 steps (ulps, at their magnitude) could be ordered the other
/// way by a GPU. A GPU's depth comes from its f32 vertex stage (z and w each within ~2 ulps, so z/w
/// within ~5) and f32 plane interpolation (~1–2 ulps); the two fragments' errors add, so a difference
/// under ~8 ulps is not a decision the reference can make for it.
pub const DEPTH_MARGIN_ULPS: u32 = 8;

/// Counts from the edge-sharing analysis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct EdgeCounts {
    /// Edges of drawn triangles shared (by vertex identity) with exactly one other drawn triangle.
    pub shared: usize,
    /// Edges of drawn triangles that are not (boundary, silhouette, crease or non-manifold).
    pub discontinuous: usize,
}

/// Each vertex's identity for the edge-sharing analysis: the first index whose position and normal are
/// bit-identical to its own. Two such vertices are the same vertex to every stage (the same f32 inputs
/// give the same snapped position and the same varyings), so a seam that duplicates them (an OBJ split
/// at a texture seam) is as continuous as one that shares indices. Copies that differ in any bit (a
/// crease: split normals) stay distinct. Linear time.
pub(crate) fn vertex_ids(mesh: &MeshData) -> Vec<u32> {
    let mut first: HashMap<([u32; 3], [u32; 3]), u32> = HashMap::with_capacity(mesh.positions.len());
    let bits = |v: &[f32; 3]| v.map(f32::to_bits);
    mesh.positions
        .iter()
        .zip(&mesh.normals)
        .enumerate()
        .map(|(i, (p, n))| *first.entry((bits(p), bits(n))).or_insert(i as u32))
        .collect()
}

/// The [`Triangle::discontinuous`] flags of every triangle's edges. An edge {i, j} (vertex identities,
/// `ids` of [`vertex_ids`]) is continuous iff exactly two drawn triangles have it, once as i→j and once as
/// j→i (raster order flips every drawn triangle the same way, so opposite directions put them on opposite
/// sides of the edge). Triangles that are not drawn keep all edges discontinuous. Linear time: edges are
/// bucketed by their smaller vertex identity.
pub(crate) fn discontinuous_edges(tris: &[Triangle], ids: &[u32]) -> (Vec<[bool; 3]>, EdgeCounts) {
    let vertex_count = ids.len();
    let edge = |t: &Triangle, k: usize| (ids[t.vertices[(k + 1) % 3] as usize], ids[t.vertices[(k + 2) % 3] as usize]);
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
    let mut discontinuous = vec![[true; 3]; tris.len()];
    let mut counts = EdgeCounts::default();
    for v in 0..vertex_count {
        let bucket = &mut entries[start[v] as usize..start[v + 1] as usize];
        bucket.sort_unstable_by_key(|e| e.0);
        for group in bucket.chunk_by(|a, b| a.0 == b.0) {
            let forward = group.iter().filter(|e| e.1).count();
            let continuous = group.len() == 2 && forward == 1;
            for &(_, _, n, k) in group {
                discontinuous[n as usize][k as usize] = !continuous;
            }
            if continuous {
                counts.shared += 1;
            } else {
                counts.discontinuous += group.len();
            }
        }
    }
    (discontinuous, counts)
}

/// The depth buffer's clear value: a competitor of every fragment.
pub(crate) const CLEAR_DEPTH: f32 = 1.0;

/// Whether a fragment at depth `near_edge`, within the margin of a discontinuous edge (covered or not),
/// makes a pixel whose final depth is `best` (the winner's, or [`CLEAR_DEPTH`]) a coverage exemption:
/// it does unless it is behind the winner. If it is the winner, losing its coverage changes the pixel;
/// if it is in front, gaining coverage does.
#[inline]
pub(crate) fn coverage_exempt(near_edge: f32, best: f32) -> bool {
    near_edge <= best
}

/// Whether a competitor at depth `other` (a losing or displaced fragment, or the clear value) is so
/// close behind the winning depth `best` that a GPU could order them the other way. Depths are ≥ +0
/// (see `DepthPlane::at`), where f32 bits order like the values, and `other ≥ best`.
#[inline]
pub(crate) fn depth_exempt(best: f32, other: f32) -> bool {
    other.to_bits().saturating_sub(best.to_bits()) <= DEPTH_MARGIN_ULPS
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
    fn exemption_rules() {
        assert!(coverage_exempt(0.5, 0.5) && coverage_exempt(0.4, 0.5) && !coverage_exempt(0.6, 0.5));
        assert!(coverage_exempt(0.9, CLEAR_DEPTH) && !coverage_exempt(f32::INFINITY, CLEAR_DEPTH));
        let close = f32::from_bits(0.5f32.to_bits() + DEPTH_MARGIN_ULPS);
        let far = f32::from_bits(0.5f32.to_bits() + DEPTH_MARGIN_ULPS + 1);
        assert!(depth_exempt(0.5, 0.5) && depth_exempt(0.5, close) && !depth_exempt(0.5, far));
        assert!(
            !depth_exempt(0.5, CLEAR_DEPTH) && depth_exempt(f32::from_bits(CLEAR_DEPTH.to_bits() - 3), CLEAR_DEPTH)
        );
        for why in [Exemption::Coverage, Exemption::Depth] {
            let mut m = framebuffer::Mask::none(1, 1);
            m.exempt(0, 0, why);
            assert_eq!(m.flags[0], bit(why), "{why:?}");
        }
    }
}
