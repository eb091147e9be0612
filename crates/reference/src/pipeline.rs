//! The stages in order, at one shading precision: vertex → setup → edge sharing → binning →
//! per band (visibility, shading, mask).

use framebuffer::{Image, Mask};
use lighting::Vector3;
use rayon::prelude::*;
use scene::Frame;

use crate::setup::{setup, Facing};
use crate::shade_pass::Shader;
use crate::uniforms::ShadeInputs;
use crate::vertex::{self, VertexFault};
use crate::visibility::{rasterize_band, Bins, Visibility, BAND_ROWS, NONE};
use crate::{mask, Options, Render, RenderError, Stats, GUARD_BAND_PIXELS};

/// Triangles per rayon task in setup.
const TRIANGLES_PER_TASK: usize = 256;

/// Checks the index buffer and that every vertex a triangle uses survived the vertex stage; the first
/// problem in index order is the error.
fn validate(frame: &Frame, verts: &[vertex::ScreenVertex]) -> Result<(), RenderError> {
    let indices = &frame.mesh.indices;
    if indices.len() % 3 != 0 {
        return Err(RenderError::IndexCount { len: indices.len() });
    }
    for (triangle, tri) in indices.chunks_exact(3).enumerate() {
        for &vertex in tri {
            let Some(v) = verts.get(vertex as usize) else {
                return Err(RenderError::IndexOutOfRange { triangle, index: vertex, vertices: verts.len() });
            };
            let clip = v.clip;
            match v.fault {
                None => {}
                Some(VertexFault::DepthRange) => return Err(RenderError::OutsideDepthRange { triangle, vertex, clip }),
                Some(VertexFault::NonFinite) => return Err(RenderError::NonFinite { triangle, vertex, clip }),
                Some(VertexFault::GuardBand) => {
                    let (x, y, limit) = (v.x, v.y, GUARD_BAND_PIXELS);
                    return Err(RenderError::OutsideGuardBand { triangle, vertex, x, y, limit });
                }
            }
        }
    }
    Ok(())
}

/// Renders `frame` with shading arithmetic in `V` (the caller has checked the image size).
pub(crate) fn run<V: Vector3>(frame: &Frame, options: &Options) -> Result<Render, RenderError> {
    let mesh = &frame.mesh;
    if mesh.positions.len() != mesh.normals.len() {
        return Err(RenderError::NormalCount { positions: mesh.positions.len(), normals: mesh.normals.len() });
    }
    let inputs = ShadeInputs::<V>::new(frame, options.all_terms)?;
    let (width, height) = (frame.width, frame.height);
    let (verts, varyings) = vertex::run(frame, &inputs, options.model, options.phong_normal);
    validate(frame, &verts)?;

    let set_up: Vec<_> = mesh
        .indices
        .par_chunks_exact(3)
        .with_min_len(TRIANGLES_PER_TASK)
        .map(|v| setup([v[0], v[1], v[2]], &verts, width, height))
        .collect();
    let mut stats = Stats { triangles: set_up.len(), ..Stats::default() };
    for (facing, _) in &set_up {
        match facing {
            Facing::Front => stats.front += 1,
            Facing::Back => stats.back += 1,
            Facing::Degenerate => stats.degenerate += 1,
        }
    }
    let mut tris: Vec<_> = set_up.into_iter().filter_map(|(_, t)| t).collect();
    stats.unstable_facing = tris.iter().filter(|t| t.unstable_facing).count();
    let edges = mask::mark_discontinuous_edges(&mut tris, verts.len());
    (stats.shared_edges, stats.discontinuous_edges) = (edges.shared, edges.discontinuous);

    let mut image = Image::new(width, height, [0.0; 4]);
    let mut mask = Mask::none(width, height);
    if width == 0 || height == 0 {
        return Ok(Render { image, mask, stats });
    }
    let band_len = BAND_ROWS as usize * width as usize;
    let bins = Bins::new(&tris, height.div_ceil(BAND_ROWS) as usize);
    let shader = Shader { inputs: &inputs, varyings: &varyings, model: options.model, phong_normal: options.phong_normal };
    let bands: Vec<Stats> = image
        .pixels
        .par_chunks_mut(band_len)
        .zip(mask.flags.par_chunks_mut(band_len))
        .enumerate()
        .map_init(Visibility::default, |vis, (b, (pixels, flags))| {
            let y0 = b as u32 * BAND_ROWS;
            vis.reset(pixels.len());
            let rows = (pixels.len() / width as usize) as i64;
            rasterize_band(&tris, bins.band(b), i64::from(y0), rows, width as usize, vis);
            let mut s = Stats { fragments: vis.fragments, ..Stats::default() };
            for (i, (pixel, flag)) in pixels.iter_mut().zip(flags.iter_mut()).enumerate() {
                let n = vis.winner[i];
                if n != NONE {
                    let (x, y) = (i as u32 % width, y0 + i as u32 / width);
                    *pixel = shader.colour(&tris[n as usize], x, y);
                    s.pixels += 1;
                }
                *flag = mask::flags(&vis.record(i));
                s.coverage_exempt += usize::from(*flag & mask::bit(framebuffer::Exemption::Coverage) != 0);
                s.depth_exempt += usize::from(*flag & mask::bit(framebuffer::Exemption::Depth) != 0);
            }
            s
        })
        .collect();
    for s in bands {
        stats.fragments += s.fragments;
        stats.pixels += s.pixels;
        stats.coverage_exempt += s.coverage_exempt;
        stats.depth_exempt += s.depth_exempt;
    }
    Ok(Render { image, mask, stats })
}
