//! Stage 3, the visibility pass: per band of rows, which fragment wins each pixel.
//!
//! Input: the [`Triangle`]s (draw order) and the band's bin. Output: a [`Visibility`] buffer for the
//! band — per pixel the winning triangle, and the depths the mask needs. Colour is not computed here;
//! the shading pass runs once per pixel on the winner only, so overdraw costs no shading.
//!
//! The depth test is Depth32Float with `CompareFunction::Less` against a buffer cleared to 1.0: a
//! fragment wins if its f32 depth is strictly less than the stored one, so at equal depth the earlier
//! triangle (in index order) keeps the pixel. Applying the fragments in draw order and keeping the
//! nearest is exactly what a GPU's depth-tested, unblended colour writes leave behind.

use crate::mask::CLEAR_DEPTH;
use crate::setup::{ceil_div, floor_div, sample, Triangle, SUBPIXELS};

/// Rows per band, the unit of parallel work of [`crate::render`]. A 512-row image is 32 bands, enough
/// to balance a few threads by work stealing, and at 512 wide a band's image rows, mask rows and
/// visibility buffers (≈200 KiB) stay in L2.
pub const BAND_ROWS: u32 = 16;

/// "No triangle" in [`Visibility::winner`].
pub(crate) const NONE: u32 = u32::MAX;

/// The triangle positions (into the triangle list) touching each band, in draw order, flattened:
/// band b's are `tris[start[b]..start[b + 1]]`.
pub(crate) struct Bins {
    start: Vec<usize>,
    tris: Vec<u32>,
}

impl Bins {
    /// Bins every triangle with a non-empty bounding box into the bands its rows touch.
    pub fn new(tris: &[Triangle], bands: usize) -> Self {
        let band_of = |y: i64| (y / i64::from(BAND_ROWS)) as usize;
        let rows = |t: &Triangle| {
            if t.x0 <= t.x1 && t.y0 <= t.y1 {
                band_of(t.y0)..band_of(t.y1) + 1
            } else {
                0..0
            }
        };
        let mut start = vec![0usize; bands + 1];
        for t in tris {
            for b in rows(t) {
                start[b + 1] += 1;
            }
        }
        for b in 0..bands {
            start[b + 1] += start[b];
        }
        let mut fill = start.clone();
        let mut list = vec![0u32; start[bands]];
        for (n, t) in tris.iter().enumerate() {
            for b in rows(t) {
                list[fill[b]] = n as u32;
                fill[b] += 1;
            }
        }
        Bins { start, tris: list }
    }

    /// Band `b`'s triangles, in draw order.
    pub fn band(&self, b: usize) -> &[u32] {
        &self.tris[self.start[b]..self.start[b + 1]]
    }
}

thread_local! {
    /// Each worker thread's band buffers, reused across bands and renders (no allocation per band).
    pub(crate) static SCRATCH: std::cell::RefCell<Visibility> = std::cell::RefCell::default();
}

/// The result of the visibility pass over one band: per pixel (row-major within the band) the winner
/// and its depth; as sparse lists, what the mask needs.
#[derive(Default)]
pub(crate) struct Visibility {
    /// The winning triangle's position in the triangle list, or [`NONE`].
    pub winner: Vec<u32>,
    /// The winner's depth, or the clear value 1.0.
    pub best: Vec<f32>,
    /// (pixel, depth, triangle) of every fragment that lost the depth test or was displaced by a nearer one.
    pub competitors: Vec<(u32, f32, u32)>,
    /// (pixel, depth, triangle) of every fragment, covered or not, within the margin of a discontinuous
    /// edge or of a triangle with unstable facing.
    pub near_edge: Vec<(u32, f32, u32)>,
    /// Covering fragments (each depth test counts one).
    pub fragments: u64,
}

impl Visibility {
    /// Clears the buffers for `len` pixels: no winner, depth 1.0, no competitor.
    pub fn reset(&mut self, len: usize) {
        self.winner.clear();
        self.winner.resize(len, NONE);
        self.best.clear();
        self.best.resize(len, CLEAR_DEPTH);
        self.competitors.clear();
        self.near_edge.clear();
        self.fragments = 0;
    }

    /// Applies fragment (triangle `n`, depth `z`) to pixel `i`: with `depth_test`, it wins if strictly
    /// nearer; without (a convex mesh: at most one front face covers a sample), it overwrites, as a
    /// pipeline without a depth buffer does. Its depth is still kept, for the mask.
    #[inline]
    fn apply(&mut self, i: usize, n: u32, z: f32, depth_test: bool) {
        self.fragments += 1;
        if !depth_test || z < self.best[i] {
            if self.winner[i] != NONE {
                self.competitors.push((i as u32, self.best[i], self.winner[i]));
            }
            self.best[i] = z;
            self.winner[i] = n;
        } else {
            self.competitors.push((i as u32, z, n));
        }
    }
}

/// Rasterizes the band of rows `y0..y0 + rows` (of an image `width` pixels wide) into `vis`, which the
/// caller has reset. `bin` lists the positions in `tris` to draw, in draw order.
/// `depth_test`: see [`Visibility::apply`].
pub(crate) fn rasterize_band(
    tris: &[Triangle],
    bin: &[u32],
    y0: i64,
    rows: i64,
    width: usize,
    depth_test: bool,
    vis: &mut Visibility,
) {
    for &n in bin {
        let t = &tris[n as usize];
        let margin = t.needs_margin();
        // Row spans are solved for E_k ≥ span_min[k]: the covered samples, or with the margin the samples
        // of the triangle grown by it (those within the margin of an edge, and the covered ones).
        let span_min: [i64; 3] = std::array::from_fn(|k| if margin { -t.margin[k] } else { t.cover_min[k] });
        let sx0 = sample(t.x0);
        'rows: for py in t.y0.max(y0)..=t.y1.min(y0 + rows - 1) {
            let sy = sample(py);
            let (mut lo, mut hi) = (t.x0, t.x1);
            let mut e = [0i64; 3];
            for k in 0..3 {
                e[k] = t.a[k] * sx0 + t.b[k] * sy + t.c[k];
                let step = t.a[k] * SUBPIXELS;
                // E_k(x0 + d) = e + step · d ≥ span_min.
                if step > 0 {
                    lo = lo.max(t.x0 + ceil_div(span_min[k] - e[k], step));
                } else if step < 0 {
                    hi = hi.min(t.x0 + floor_div(e[k] - span_min[k], -step));
                } else if e[k] < span_min[k] {
                    continue 'rows;
                }
            }
            if lo > hi {
                continue;
            }
            let row = (py - y0) as usize * width;
            let yc = py as f64 + 0.5;
            if !margin {
                // Every sample in the span is covered.
                for px in lo..=hi {
                    vis.apply(row + px as usize, n, t.depth.at(px as f64 + 0.5, yc), depth_test);
                }
                continue;
            }
            let steps: [i64; 3] = std::array::from_fn(|k| t.a[k] * SUBPIXELS);
            for k in 0..3 {
                e[k] += steps[k] * (lo - t.x0);
            }
            for px in lo..=hi {
                let covered = t.drawn && (0..3).all(|k| e[k] >= t.cover_min[k]);
                let near = t.unstable_facing || (0..3).any(|k| t.discontinuous[k] && e[k] <= t.margin[k]);
                if covered || near {
                    let i = row + px as usize;
                    let z = if t.drawn { t.depth.at(px as f64 + 0.5, yc) } else { t.depth.z_min };
                    if covered {
                        vis.apply(i, n, z, depth_test);
                    }
                    if near {
                        vis.near_edge.push((i as u32, z, n));
                    }
                }
                for k in 0..3 {
                    e[k] += steps[k];
                }
            }
        }
    }
}
