//! Stage 2, triangle setup: snapping, back-face culling, the integer edge functions with the top-left
//! fill rule, the depth plane, and the float edge functions for attribute interpolation.
//!
//! Input: three [`ScreenVertex`]es in index order. Output: its [`Class`] (facing), and for a drawn
//! triangle or one whose facing is unstable a [`Triangle`].
//!
//! # Conventions
//! Window space: x right, y **down**, in pixels; pixel (px, py) has its centre at (px + ½, py + ½).
//! Snapped positions are integers in units of 1/256 pixel ([`SUBPIXELS`]); the centre of pixel
//! (px, py) is the sample (256·px + 128, 256·py + 128), exact in those units.
//!
//! After setup the vertices are in *raster order*: the snapped signed area
//! `A = (X₁−X₀)(Y₂−Y₀) − (X₂−X₀)(Y₁−Y₀)` is ≥ 0 in window space. A front face (counter-clockwise in NDC,
//! y up = `FrontFace::Ccw`) has A < 0 in index order, since flipping y flips the sign, so its vertices 1
//! and 2 are swapped. Edge k is opposite vertex k: it runs from vertex i = k+1 to j = k+2 (mod 3), and
//! `E_k(X, Y) = (X_j − X_i)(Y − Y_i) − (Y_j − Y_i)(X − X_i)` is > 0 on the triangle's side,
//! with `E_k(vertex k) = A`.

use crate::vertex::ScreenVertex;

/// Subpixel units per pixel: positions are snapped to 1/256 pixel, the 8 subpixel bits lavapipe
/// reports (Vulkan's `subPixelPrecisionBits`); NVIDIA's are also 8.
pub(crate) const SUBPIXELS: i64 = 256;
/// Half a pixel in subpixel units: the offset of a pixel centre.
const HALF_PIXEL: i64 = SUBPIXELS / 2;

/// Snapped window coordinates beyond ±2²⁹ subpixels (±2²¹ = 2 097 152 pixels) are refused. The bound
/// keeps every edge function value within i64: |ΔX| ≤ 2³⁰ and |X − X_i| ≤ 2³⁰ + 2²² give |E| < 2⁶²
/// for images up to [`crate::MAX_DIMENSION`] pixels. Real GPUs have a guard band of this order.
pub(crate) const GUARD_BAND_SUBPIXELS: i64 = 1 << 29;

/// Half-width, in subpixels along the edge's major axis, of the band around a discontinuous edge in
/// which a pixel is exempt from comparison ([`framebuffer::Exemption::Coverage`]).
///
/// A GPU computes vertex positions in f32 and we in f64; the two differ by ~1e-7 relative, so the
/// snapped positions agree except where a value lies within that distance of a rounding boundary,
/// and then they differ by one subpixel in one coordinate. Moving an endpoint by one subpixel moves
/// the edge by at most one subpixel along its major axis (|E| / max(|ΔX|, |ΔY|) changes by ≤ 1), so
/// only a centre within one such unit of the edge can change coverage.
pub const COVERAGE_MARGIN_SUBPIXELS: i64 = 1;

/// How the setup classified a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Facing {
    /// Front-facing with non-zero snapped area: rasterized.
    Front,
    /// Back-facing: culled.
    Back,
    /// Zero snapped area: not drawn.
    Degenerate,
}

/// What the rasterizer needs of a triangle, all in window space.
#[derive(Clone, Debug)]
pub(crate) struct Triangle {
    /// Whether it produces fragments (front-facing, non-zero area). Others are kept only as mask
    /// candidates, when their facing is unstable.
    pub drawn: bool,
    /// The vertex indices in raster order.
    pub vertices: [u32; 3],
    /// Integer edge functions `E_k(X, Y) = a_k X + b_k Y + c_k` (subpixel units).
    pub a: [i64; 3],
    pub b: [i64; 3],
    pub c: [i64; 3],
    /// A sample is covered iff `E_k ≥ cover_min[k]` for every k: 0 on a top or left edge (a sample
    /// exactly on it is covered), 1 otherwise (it is not).
    pub cover_min: [i64; 3],
    /// [`COVERAGE_MARGIN_SUBPIXELS`] in E units: `margin_k · max(|ΔX|, |ΔY|)`.
    pub margin: [i64; 3],
    /// Edges across which the image may be discontinuous (set by the edge-sharing analysis).
    pub discontinuous: [bool; 3],
    /// The snapped area is so small that a one-subpixel change of any vertex could flip the facing:
    /// a conforming GPU may draw this triangle where we do not, or not draw it where we do, so every
    /// pixel it might touch is a coverage candidate.
    pub unstable_facing: bool,
    /// Inclusive pixel bounding box of the samples within the margin, clamped to the image
    /// (empty if `x0 > x1` or `y0 > y1`).
    pub x0: i64,
    pub x1: i64,
    pub y0: i64,
    pub y1: i64,
    /// The depth plane from the unsnapped positions: z(x, y) = z_0 + z_x (x − x_0) + z_y (y − y_0).
    pub depth: DepthPlane,
    /// Float window positions (unsnapped) in raster order and 1/w: the float edge functions for
    /// perspective-correct barycentrics.
    pub fx: [f64; 3],
    pub fy: [f64; 3],
    pub inv_w: [f64; 3],
}

/// A depth plane z(x, y) = z₀ + z_x (x − x₀) + z_y (y − y₀): screen-space linear interpolation of the
/// vertex depths (window space is where a GPU interpolates depth; no perspective correction).
#[derive(Clone, Copy, Debug)]
pub(crate) struct DepthPlane {
    pub x0: f64,
    pub y0: f64,
    pub z0: f64,
    pub zx: f64,
    pub zy: f64,
    /// For a triangle that is not drawn (a mask candidate only): the smallest vertex depth, a
    /// conservative stand-in for its depth anywhere.
    pub z_min: f32,
}

impl DepthPlane {
    /// The depth at window position (x, y), rounded to f32 and clamped to the depth range [0, 1] as a
    /// Depth32Float target stores it (the clamp only matters for samples a hair outside the unsnapped
    /// triangle). −0 is returned as +0 so depth bits order like the values.
    pub fn at(&self, x: f64, y: f64) -> f32 {
        let z = self.z0 + self.zx * (x - self.x0) + self.zy * (y - self.y0);
        (z as f32).clamp(0.0, 1.0) + 0.0
    }
}

impl Triangle {
    /// Whether some sample needs the margin test (a discontinuous edge or unstable facing).
    pub fn needs_margin(&self) -> bool {
        self.unstable_facing || self.discontinuous.iter().any(|&d| d)
    }

    /// The float edge function e_k at window position (x, y) (unsnapped positions): proportional
    /// to the screen-space barycentric λ_k = e_k / (e₀ + e₁ + e₂).
    #[inline]
    pub fn float_edge(&self, k: usize, x: f64, y: f64) -> f64 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        (self.fx[j] - self.fx[i]) * (y - self.fy[i]) - (self.fy[j] - self.fy[i]) * (x - self.fx[i])
    }
}

/// The sample coordinate (in subpixels) of pixel `p`'s centre.
#[inline]
pub(crate) fn sample(p: i64) -> i64 {
    p * SUBPIXELS + HALF_PIXEL
}

/// ⌈n / d⌉ for d > 0.
#[inline]
pub(crate) fn ceil_div(n: i64, d: i64) -> i64 {
    -(-n).div_euclid(d)
}

/// ⌊n / d⌋ for d > 0.
#[inline]
pub(crate) fn floor_div(n: i64, d: i64) -> i64 {
    n.div_euclid(d)
}

/// The inclusive range of pixels whose centre lies in [lo, hi] (subpixels), clamped to [0, size).
fn pixel_range(lo: i64, hi: i64, size: u32) -> (i64, i64) {
    let first = ceil_div(lo - HALF_PIXEL, SUBPIXELS).max(0);
    let last = floor_div(hi - HALF_PIXEL, SUBPIXELS).min(i64::from(size) - 1);
    (first, last)
}

/// The snapped signed area A of three snapped positions (window space, y down).
fn snapped_area(p: [(i64, i64); 3]) -> i64 {
    (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1)
}

/// How setup classifies a triangle before doing any work on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Class {
    pub facing: Facing,
    /// See [`Triangle::unstable_facing`].
    pub unstable_facing: bool,
}

impl Class {
    /// Whether the triangle needs a [`Triangle`]: it is drawn, or it is a mask candidate.
    pub fn needs_setup(self) -> bool {
        self.facing == Facing::Front || self.unstable_facing
    }
}

/// The snapped positions of `v` in index order.
fn snapped(v: [u32; 3], verts: &[ScreenVertex]) -> [(i64, i64); 3] {
    v.map(|i| (verts[i as usize].sx, verts[i as usize].sy))
}

/// Classifies the triangle with vertex indices `v` (index order) by its snapped area A: front if
/// A < 0, back if A > 0, degenerate if 0; and whether a one-subpixel change of any vertex coordinate
/// could change the sign of A. That changes A by at most 2 (|ΔX₁| + |ΔY₁| + |ΔX₂| + |ΔY₂|) + 8 (the
/// differences from vertex 0 each move by up to 2).
pub(crate) fn classify(v: [u32; 3], verts: &[ScreenVertex]) -> Class {
    let s = snapped(v, verts);
    let area = snapped_area(s);
    let facing = match area {
        a if a < 0 => Facing::Front,
        a if a > 0 => Facing::Back,
        _ => Facing::Degenerate,
    };
    let (d1x, d1y, d2x, d2y) = (s[1].0 - s[0].0, s[1].1 - s[0].1, s[2].0 - s[0].0, s[2].1 - s[0].1);
    let flip_bound = 2 * (d1x.abs() + d1y.abs() + d2x.abs() + d2y.abs()) + 8;
    Class { facing, unstable_facing: area.abs() <= flip_bound }
}

/// Sets up the triangle with vertex indices `v` (index order), classified as `class`. The vertices
/// must be fault-free.
pub(crate) fn setup(v: [u32; 3], class: Class, verts: &[ScreenVertex], width: u32, height: u32) -> Triangle {
    let drawn = class.facing == Facing::Front;
    // Raster order: non-negative area.
    let order = if drawn { [v[0], v[2], v[1]] } else { v };
    let p = order.map(|i| &verts[i as usize]);
    let (sx, sy) = (p.map(|q| q.sx), p.map(|q| q.sy));
    let area = snapped_area(snapped(order, verts));

    let mut t = Triangle {
        drawn,
        vertices: order,
        a: [0; 3],
        b: [0; 3],
        c: [0; 3],
        cover_min: [0; 3],
        margin: [0; 3],
        discontinuous: [false; 3],
        unstable_facing: class.unstable_facing,
        x0: 0,
        x1: -1,
        y0: 0,
        y1: -1,
        depth: DepthPlane { x0: 0.0, y0: 0.0, z0: 0.0, zx: 0.0, zy: 0.0, z_min: 0.0 },
        fx: p.map(|q| q.x),
        fy: p.map(|q| q.y),
        inv_w: p.map(|q| q.inv_w),
    };
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (dx, dy) = (sx[j] - sx[i], sy[j] - sy[i]);
        t.a[k] = -dy;
        t.b[k] = dx;
        t.c[k] = dy * sx[i] - dx * sy[i];
        // Top-left rule. With E > 0 inside: a horizontal edge (dy = 0) has the triangle below it
        // (larger y, y down) iff dx > 0 — a top edge; the triangle lies to the right of an edge
        // (E grows with X, ∂E/∂X = −dy > 0) iff dy < 0 — a left edge.
        let top = dy == 0 && dx > 0;
        let left = dy < 0;
        t.cover_min[k] = if top || left { 0 } else { 1 };
        t.margin[k] = COVERAGE_MARGIN_SUBPIXELS * dx.abs().max(dy.abs());
    }

    let (xmin, xmax) = (sx.iter().min().unwrap(), sx.iter().max().unwrap());
    let (ymin, ymax) = (sy.iter().min().unwrap(), sy.iter().max().unwrap());
    (t.x0, t.x1) = pixel_range(xmin - COVERAGE_MARGIN_SUBPIXELS, xmax + COVERAGE_MARGIN_SUBPIXELS, width);
    (t.y0, t.y1) = pixel_range(ymin - COVERAGE_MARGIN_SUBPIXELS, ymax + COVERAGE_MARGIN_SUBPIXELS, height);

    // Float area; if the unsnapped positions are degenerate although the snapped ones are not, fall
    // back to the snapped positions so the barycentrics stay finite.
    let float_area =
        |fx: &[f64; 3], fy: &[f64; 3]| (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
    let mut fa = float_area(&t.fx, &t.fy);
    if !(fa.is_finite() && fa != 0.0) && area != 0 {
        t.fx = sx.map(|s| s as f64 / SUBPIXELS as f64);
        t.fy = sy.map(|s| s as f64 / SUBPIXELS as f64);
        fa = float_area(&t.fx, &t.fy);
    }
    let inv_area = 1.0 / fa;
    let z = p.map(|q| q.z);
    let (e1x, e1y, e1z) = (t.fx[1] - t.fx[0], t.fy[1] - t.fy[0], z[1] - z[0]);
    let (e2x, e2y, e2z) = (t.fx[2] - t.fx[0], t.fy[2] - t.fy[0], z[2] - z[0]);
    t.depth = DepthPlane {
        x0: t.fx[0],
        y0: t.fy[0],
        z0: z[0],
        zx: (e1z * e2y - e2z * e1y) * inv_area,
        zy: (e2z * e1x - e1z * e2x) * inv_area,
        z_min: z.iter().fold(f64::INFINITY, |m, &v| m.min(v)) as f32,
    };
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::screen_vertex;
    use glam::DVec4;

    /// A vertex at window position (x, y) (pixels, y down) and depth z in an 8×8 framebuffer.
    fn at(x: f64, y: f64, z: f64) -> ScreenVertex {
        screen_vertex(DVec4::new(x / 4.0 - 1.0, 1.0 - y / 4.0, z, 1.0), 8, 8)
    }

    fn covered(t: &Triangle, px: i64, py: i64) -> bool {
        (0..3).all(|k| t.a[k] * sample(px) + t.b[k] * sample(py) + t.c[k] >= t.cover_min[k])
    }

    #[test]
    fn ccw_in_ndc_is_front_and_gets_raster_order() {
        // Window (y down): (1,1) → (1,7) → (7,1) is counter-clockwise in NDC (y up).
        let verts = [at(1.0, 1.0, 0.5), at(1.0, 7.0, 0.5), at(7.0, 1.0, 0.5)];
        let class = classify([0, 1, 2], &verts);
        assert_eq!(class, Class { facing: Facing::Front, unstable_facing: false });
        let t = setup([0, 1, 2], class, &verts, 8, 8);
        assert_eq!(t.vertices, [0, 2, 1]);
        assert!(covered(&t, 2, 2));
        assert!(!covered(&t, 6, 6));
        assert!(!classify([0, 2, 1], &verts).needs_setup());
        // A sliver: vertex 2 lies one subpixel off the line through vertices 0 and 1.
        let sliver = [at(1.0, 1.0, 0.5), at(7.0, 7.0, 0.5), at(4.0 + 1.0 / 256.0, 4.0, 0.5)];
        let class = classify([0, 1, 2], &sliver);
        assert!(class.unstable_facing && class.needs_setup());
    }

    #[test]
    fn top_left_classification() {
        // Right triangle with a horizontal top edge y = 1.5, a vertical left edge x = 1.5 and the
        // hypotenuse on the bottom right.
        let verts = [at(1.5, 1.5, 0.5), at(1.5, 6.5, 0.5), at(6.5, 1.5, 0.5)];
        let t = setup([0, 1, 2], classify([0, 1, 2], &verts), &verts, 8, 8);
        // Corner pixel (1, 1): on the top and on the left edge — covered.
        assert!(covered(&t, 1, 1));
        // On the hypotenuse x + y = 8 (centres (k + ½, 7 − k − ½)): a right/bottom edge — not covered.
        assert!(!covered(&t, 3, 4));
        assert!(covered(&t, 3, 3));
        // The depth plane is flat.
        assert_eq!(t.depth.at(3.5, 3.5), 0.5);
    }

    #[test]
    fn helpers() {
        assert_eq!((ceil_div(7, 2), ceil_div(-7, 2), floor_div(7, 2), floor_div(-7, 2)), (4, -3, 3, -4));
        assert_eq!(pixel_range(128, 128 + 256, 8), (0, 1));
        assert_eq!(pixel_range(129, 128 + 255, 8), (1, 0));
        assert_eq!(pixel_range(-5000, 5000, 8), (0, 7));
    }
}
