//! The stages in order, at one shading precision: vertex → setup → edge sharing and binning →
//! per band (visibility, shading, mask).

use std::mem::MaybeUninit;

use framebuffer::{Exemption, Image, Mask};
use lighting::Vector3;
use rayon::prelude::*;
use scene::Frame;

use crate::setup::{classify, setup, Class, Facing, Triangle};
use crate::shade_pass::{Shader, Surface};
use crate::uniforms::ShadeInputs;
use crate::vertex::{self, ScreenVertex, VertexFault};
use crate::visibility::{rasterize_band, Bins, Visibility, BAND_ROWS, NONE, SCRATCH};
use crate::{mask, Options, Render, RenderError, Stats, GUARD_BAND_PIXELS};

/// Fragments interpolated before any is lit (see [`Draw::band`]).
const SHADE_BATCH: usize = 16;

/// A band's (pixel, RGBA) alternatives; see [`Render::alternatives`].
type Alternatives = Vec<(u32, [f32; 4])>;

/// Triangles per rayon task in validation, classification and setup.
const TRIANGLES_PER_TASK: usize = 256;

/// The first problem of triangle `triangle` (vertex indices `tri`): an index out of range, or a vertex
/// the vertex stage could not place.
fn check(triangle: usize, tri: &[u32], verts: &[ScreenVertex]) -> Option<RenderError> {
    tri.iter().find_map(|&vertex| {
        let Some(v) = verts.get(vertex as usize) else {
            return Some(RenderError::IndexOutOfRange { triangle, index: vertex, vertices: verts.len() });
        };
        let clip = v.clip;
        Some(match v.fault? {
            VertexFault::DepthRange => RenderError::OutsideDepthRange { triangle, vertex, clip },
            VertexFault::NonFinite => RenderError::NonFinite { triangle, vertex, clip },
            VertexFault::GuardBand => {
                let (x, y, limit) = (v.x, v.y, GUARD_BAND_PIXELS);
                RenderError::OutsideGuardBand { triangle, vertex, x, y, limit }
            }
        })
    })
}

/// Checks the index buffer and that every vertex a triangle uses survived the vertex stage; the first
/// problem in index order is the error.
fn validate(frame: &Frame, verts: &[ScreenVertex]) -> Result<(), RenderError> {
    let indices = &frame.mesh.indices;
    if !indices.chunks_exact(3).remainder().is_empty() {
        return Err(RenderError::IndexCount { len: indices.len() });
    }
    match indices
        .par_chunks_exact(3)
        .with_min_len(TRIANGLES_PER_TASK)
        .enumerate()
        .find_map_first(|(triangle, tri)| check(triangle, tri, verts))
    {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// Renders `frame` with shading arithmetic in `V` (the caller has checked the image size).
pub(crate) fn run<V: Vector3>(frame: &Frame, options: &Options) -> Result<Render, RenderError> {
    let mesh = &frame.mesh;
    if mesh.positions.len() != mesh.normals.len() {
        return Err(RenderError::NormalCount { positions: mesh.positions.len(), normals: mesh.normals.len() });
    }
    let spec = frame.specialisation().union(options.force);
    let inputs = ShadeInputs::<V>::new(frame, &spec, options.reflection)?;
    let (width, height) = (frame.width, frame.height);
    let (verts, varyings) = vertex::run(frame, &inputs, options.model, options.phong_normal);
    validate(frame, &verts)?;

    let triangle = |n: usize| [mesh.indices[3 * n], mesh.indices[3 * n + 1], mesh.indices[3 * n + 2]];
    let count = mesh.indices.len() / 3;
    let classes: Vec<Class> =
        (0..count).into_par_iter().with_min_len(TRIANGLES_PER_TASK).map(|n| classify(triangle(n), &verts)).collect();
    let mut stats = Stats { triangles: count, ..Stats::default() };
    let mut kept = Vec::new();
    for (n, class) in classes.iter().enumerate() {
        match class.facing {
            Facing::Front => stats.front += 1,
            Facing::Back => stats.back += 1,
            Facing::Degenerate => stats.degenerate += 1,
        }
        if class.needs_setup() {
            kept.push(n);
        }
    }
    let mut tris: Vec<Triangle> = kept
        .par_iter()
        .with_min_len(TRIANGLES_PER_TASK)
        .map(|&n| setup(triangle(n), classes[n], &verts, width, height))
        .collect();
    stats.unstable_facing = tris.iter().filter(|t| t.unstable_facing).count();

    // Binning needs only the bounding boxes, so it runs beside the edge-sharing analysis.
    let bands = height.div_ceil(BAND_ROWS) as usize;
    let ((discontinuous, edges), bins) =
        rayon::join(|| mask::discontinuous_edges(&tris, &mask::vertex_ids(mesh)), || Bins::new(&tris, bands));
    for (t, d) in tris.iter_mut().zip(discontinuous) {
        t.discontinuous = d;
    }
    (stats.shared_edges, stats.discontinuous_edges) = (edges.shared, edges.discontinuous);

    let shader =
        Shader { inputs: &inputs, varyings: &varyings, model: options.model, phong_normal: options.phong_normal };
    let draw = Draw { tris: &tris, bins: &bins, shader: &shader, width, depth_test: spec.depth_test };
    let len = width as usize * height as usize;
    let mut mask = Mask::none(width, height);
    let mut pixels: Vec<[f32; 4]> = Vec::with_capacity(len);
    let band_stats: Vec<(Stats, Alternatives)> = if len == 0 {
        Vec::new()
    } else {
        let band_len = BAND_ROWS as usize * width as usize;
        pixels.spare_capacity_mut()[..len]
            .par_chunks_mut(band_len)
            .zip(mask.flags.par_chunks_mut(band_len))
            .enumerate()
            .map(|(b, (pixels, flags))| SCRATCH.with_borrow_mut(|vis| draw.band(b, pixels, flags, vis)))
            .collect()
    };
    // SAFETY: `Draw::band` initializes every element of its chunk, and the chunks cover 0..len, all of
    // which lies within the capacity. (Should a band panic, the panic propagates before this line.)
    unsafe { pixels.set_len(len) };
    let mut alternatives = Vec::new();
    for (s, alt) in band_stats {
        stats.fragments += s.fragments;
        stats.pixels += s.pixels;
        stats.coverage_exempt += s.coverage_exempt;
        stats.depth_exempt += s.depth_exempt;
        alternatives.extend(alt);
    }
    Ok(Render { image: Image { width, height, pixels }, mask, stats, alternatives })
}

/// What every band reads: the set-up triangles, the bins, the shader, the image width.
struct Draw<'a, V: Vector3> {
    tris: &'a [Triangle],
    bins: &'a Bins,
    shader: &'a Shader<'a, V>,
    width: u32,
    /// Whether fragments are depth-tested, or (a convex mesh) each simply overwrites the pixel.
    depth_test: bool,
}

impl<V: Vector3> Draw<'_, V> {
    /// Band `b` from start to finish: visibility, then one shade per pixel with a winner, then the
    /// mask and the alternatives. `pixels` (not yet initialized) and `flags` are the band's rows of the
    /// image and mask; every pixel is written, (0, 0, 0, 0) where no fragment won. `vis` is scratch
    /// space. Returns the band's counts and its alternatives (image-wide pixel indices, sorted).
    fn band(
        &self,
        b: usize,
        pixels: &mut [MaybeUninit<[f32; 4]>],
        flags: &mut [u8],
        vis: &mut Visibility,
    ) -> (Stats, Alternatives) {
        let (tris, shader, w) = (self.tris, self.shader, self.width as usize);
        let y0 = b as u32 * BAND_ROWS;
        vis.reset(pixels.len());
        rasterize_band(tris, self.bins.band(b), i64::from(y0), (pixels.len() / w) as i64, w, self.depth_test, vis);
        let mut s = Stats { fragments: vis.fragments, ..Stats::default() };
        let (coverage, depth) = (mask::bit(Exemption::Coverage), mask::bit(Exemption::Depth));

        // Fragments are interpolated a batch at a time, then lit: the batch's interpolations are
        // independent, so the CPU overlaps their division and square-root latencies.
        let mut batch = [(0usize, Surface { p: V::ZERO, n: V::ZERO }); SHADE_BATCH];
        let mut len = 0;
        let flush = |batch: &[(usize, Surface<V>)], pixels: &mut [MaybeUninit<[f32; 4]>]| {
            for &(i, surface) in batch {
                pixels[i].write(shader.colour(surface));
            }
        };
        for (r, row) in vis.winner.chunks_exact(w).enumerate() {
            for (x, &n) in row.iter().enumerate() {
                let i = r * w + x;
                if n == NONE {
                    pixels[i].write([0.0; 4]);
                    continue;
                }
                batch[len] = (i, shader.interpolate(&tris[n as usize], x as u32, y0 + r as u32));
                len += 1;
                if len == SHADE_BATCH {
                    flush(&batch, pixels);
                    len = 0;
                }
                s.pixels += 1;
                // The clear value competes with every winner.
                if mask::depth_exempt(vis.best[i], mask::CLEAR_DEPTH) {
                    flags[i] |= depth;
                }
            }
        }
        flush(&batch[..len], pixels);

        // (pixel, triangle) of the fragments other than the winner that a GPU may show on a covered
        // exempt pixel: one in front within an edge's margin (it may gain coverage), one tied in depth,
        // and, where the winner itself is within an edge's margin (it may lose coverage), those behind it.
        let mut others: Vec<(u32, u32)> = Vec::new();
        let mut winner_near_edge: Vec<u32> = Vec::new();
        for &(i, z, n) in &vis.near_edge {
            if mask::coverage_exempt(z, vis.best[i as usize]) {
                flags[i as usize] |= coverage;
                if n == vis.winner[i as usize] {
                    winner_near_edge.push(i);
                } else {
                    others.push((i, n));
                }
            }
        }
        winner_near_edge.sort_unstable();
        for &(i, z, n) in &vis.competitors {
            if mask::depth_exempt(vis.best[i as usize], z) {
                flags[i as usize] |= depth;
                others.push((i, n));
            } else if winner_near_edge.binary_search(&i).is_ok() {
                others.push((i, n));
            }
        }
        for &f in flags.iter() {
            s.coverage_exempt += usize::from(f & coverage != 0);
            s.depth_exempt += usize::from(f & depth != 0);
        }
        (s, self.alternatives(y0, others, vis))
    }

    /// The colours of `others` ((pixel, triangle) within the band starting at row `y0`) on pixels a
    /// fragment won, each fragment shaded at the pixel centre as if it covered it (the interpolation
    /// extends its plane a fraction of a pixel past its edge); sorted by pixel, then triangle. A triangle
    /// that is not drawn (a back face whose facing could flip) has no interpolation set up and is left
    /// out. See [`Render::alternatives`].
    fn alternatives(&self, y0: u32, mut others: Vec<(u32, u32)>, vis: &Visibility) -> Alternatives {
        let w = self.width as usize;
        others.sort_unstable();
        others.dedup();
        others
            .into_iter()
            .filter(|&(i, n)| vis.winner[i as usize] != NONE && self.tris[n as usize].drawn)
            .map(|(i, n)| {
                let (x, y) = ((i as usize % w) as u32, y0 + (i as usize / w) as u32);
                let colour = self.shader.colour(self.shader.interpolate(&self.tris[n as usize], x, y));
                (y0 * self.width + i, colour)
            })
            .collect()
    }
}
