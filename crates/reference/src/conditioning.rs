//! Whether a frame is ill-conditioned for f32 evaluation: whether an honest GPU, shading the frame's f32
//! inputs in f32, legitimately differs from this reference (f64 from the same inputs) by more than a
//! tolerance, or moves edges by more than the mask's coverage margin. A grader then reports such a scene
//! as ill-conditioned instead of failing a shader at random on it.
//!
//! # The estimate
//! First-order propagation of one f32 rounding (ε = 2⁻²³, coefficient 1: a typical, not a worst-case,
//! error) of the two quantities whose rounding the shading amplifies, at sample points of the surface
//! (every vertex, a barycentric grid about 3 pixels apart inside each front-facing triangle, and its
//! point nearest each positional light):
//! - the eye-space position p = M·(q, 1): δp = ε ‖|M| |(q, 1)|‖ (row-wise absolute values: the size of
//!   the terms the f32 dot products add, so a large translation t gives δp ≈ ε|t| whatever the object's
//!   size — the cancellation that f64 resolves and f32 cannot);
//! - the normal K·n: δn = ε (1 + ‖|K| |n|‖ / ‖K n‖) (large only where K's columns nearly cancel: a
//!   sheared, near-singular model-view; rotation × scale, however non-uniform, keeps it ≈ 2ε).
//!
//! Each error is applied to the sample — p moved by ±δp along each axis, n turned by ±δn — and the
//! largest change of `lighting::shade` (f64) is its colour error: that captures how a light close to a
//! far surface turns l and changes the attenuation, how a high exponent sharpens the highlight, and a
//! kink within δp (max(n·l, 0) with the light in the surface's plane), where they actually are. Added: the highlight's magnitude rounding — x = r·e ≈ 1 carries an absolute
//! ε that xⁿ multiplies by n, so C_s att n ε per lit light; the specular guard [n·l > 0], whose side
//! rounding decides where |n·l| is within [`GUARD_MARGIN`]× its f32 error (ε + δn + δp/d): the whole
//! specular term there (a light in the plane of a flat surface); and 2ε of the colour for the rest of
//! the arithmetic. The colour error is the worst sample's sum; the position error is the largest δp of a
//! vertex in pixels (the projection's scale at the vertex).
//!
//! Measured on lavapipe and llvmpipe (`tests/it/adversarial_gpu.rs`) the actual error stays below ~1.2×
//! the estimate; a frame is ill-conditioned when the colour estimate reaches 1/[`CONDITIONING_SAFETY`]
//! of the tolerance, or the position estimate half the coverage margin.
//!
//! Not estimated: depth (the mask's depth margin covers f32 depth rounding), and the accuracy WGSL
//! allows builtins beyond correctly rounded arithmetic (the tolerances carry that).

use glam::{DMat3, DMat4, DVec3, DVec4};
use lighting::{normalize_or_zero, LightSource};
use rayon::prelude::*;
use scene::Frame;

use crate::setup::{COVERAGE_MARGIN_SUBPIXELS, SUBPIXELS};
use crate::uniforms::ShadeInputs;

/// The GPU's arithmetic: one f32 rounding, 2⁻²³.
const GPU_EPSILON: f64 = f32::EPSILON as f64;

/// The mask's coverage margin in pixels (1/256): an edge moved by less than this only changes exempt pixels.
pub const COVERAGE_MARGIN_PIXELS: f64 = COVERAGE_MARGIN_SUBPIXELS as f64 / SUBPIXELS as f64;

/// The colour estimate flags a frame once it reaches 1/`CONDITIONING_SAFETY` of the tolerance: it counts
/// one typical rounding per quantity, and the worst of many pixels can run above that. Measured
/// (`tests/it/adversarial_gpu.rs`, 32×32, lavapipe): where the position's rounding dominates, the worst
/// actual error is 0.5–0.8× the estimate (e.g. 9.6e-5 against 1.37e-4, 8.3e-3 against 1.29e-2); at
/// shininess 2000 it is ~0.2×. The catalog's largest estimate, 9.4e-6 (high-shininess, n = 200), stays
/// 2.6× below the flag at the f32 tolerance.
pub const CONDITIONING_SAFETY: f64 = 4.0;

/// Interior samples of a triangle are spaced about this many pixels apart on screen ...
const INTERIOR_SPACING_PX: f64 = 3.0;
/// ... with at most this many steps along an edge (so at most 150 samples per triangle).
const INTERIOR_STEPS: f64 = 16.0;

/// How many times its estimated error away a kink of the colour (max(n·l, 0), max(r·e, 0)) is still
/// taken to be crossable by rounding.
const KINK_REACH: f64 = 8.0;

/// How many times its estimated f32 error |n·l| may be for the specular guard [n·l > 0] to count as
/// decided by rounding: the estimate is a typical error, the worst runs a few times above it.
const GUARD_MARGIN: f64 = 4.0;

/// The position estimate flags a frame once it reaches 1/`COVERAGE_SAFETY` of the coverage margin.
const COVERAGE_SAFETY: f64 = 2.0;

/// Whether f32 evaluation legitimately loses accuracy on a frame, and by how much; see the module
/// documentation for the estimate.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Conditioning {
    /// The colour estimate reaches 1/[`CONDITIONING_SAFETY`] of the tolerance, or the position estimate
    /// half of [`COVERAGE_MARGIN_PIXELS`].
    pub ill_conditioned: bool,
    /// What makes it so, most severe first: every cause whose own estimate reaches its flag (at least
    /// one when ill-conditioned), empty otherwise.
    pub causes: Vec<Cause>,
    /// Estimated largest |f32 GPU − reference| of a colour channel.
    pub estimated_colour_error: f64,
    /// Estimated largest movement of a vertex on screen by f32 rounding, in pixels.
    pub estimated_position_error_px: f64,
}

/// One reason a frame is ill-conditioned, with its share of the estimate.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Cause {
    /// The vertices' f32 eye-space positions (large: a translation far from the eye, or a large scale)
    /// carry a rounding error that moves edges on screen by `error_px`, near the mask's margin.
    Coverage {
        /// Estimated movement of an edge, pixels.
        error_px: f64,
        /// The largest eye-space distance of a vertex, whose rounding it is.
        eye_distance: f64,
    },
    /// The f32 rounding of the eye-space position p changes the colour: typically a positional light
    /// close to a surface far from the eye, whose direction and attenuation the rounding changes. A
    /// light on the surface (distance 0) makes the estimate infinite.
    PositionRounding {
        /// The sample's eye-space distance.
        eye_distance: f64,
        /// The positional light nearest the sample and its distance, if there is one.
        nearest_light: Option<(usize, f64)>,
        /// The colour error this causes.
        colour_error: f64,
    },
    /// K·n nearly cancels (a sheared, near-singular model-view): f32 loses `amplification` ε of the
    /// normal's direction.
    NormalMatrix {
        /// ‖|K| |n|‖ / ‖K n‖ at the worst vertex.
        amplification: f64,
        /// The colour error this causes.
        colour_error: f64,
    },
    /// The Phong exponent multiplies the f32 rounding of r·e at the highlight n-fold.
    Shininess {
        /// n.
        shininess: f64,
        /// The colour error this causes.
        colour_error: f64,
    },
    /// A light lies (nearly) in the plane of the surface: the specular term's guard n·l > 0 is decided
    /// by rounding, and a GPU may switch the highlight off where the reference has it, or on.
    GrazingLight {
        /// The specular term that may switch.
        colour_error: f64,
    },
    /// The frame cannot be shaded at all (see [`crate::RenderError`]); nothing can be estimated.
    Unrenderable {
        /// The render error.
        reason: String,
    },
}

impl Cause {
    /// This cause's estimate as a fraction of the value that flags it.
    fn severity(&self, max_abs: f64) -> f64 {
        match *self {
            Cause::Coverage { error_px, .. } => error_px * COVERAGE_SAFETY / COVERAGE_MARGIN_PIXELS,
            Cause::PositionRounding { colour_error, .. }
            | Cause::NormalMatrix { colour_error, .. }
            | Cause::Shininess { colour_error, .. }
            | Cause::GrazingLight { colour_error } => colour_error * CONDITIONING_SAFETY / max_abs,
            Cause::Unrenderable { .. } => f64::INFINITY,
        }
    }
}

impl std::fmt::Display for Cause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Cause::Coverage { error_px, eye_distance } => write!(
                f,
                "vertices {eye_distance:.3e} from the eye round in f32 by {error_px:.2e} px on screen \
                 (mask margin {COVERAGE_MARGIN_PIXELS} px)"
            ),
            Cause::PositionRounding { eye_distance, nearest_light, colour_error } => {
                write!(f, "f32 rounding of a position {eye_distance:.3e} from the eye")?;
                if let Some((light, distance)) = nearest_light {
                    write!(f, ", {distance:.3e} from light {light},")?;
                }
                write!(f, " changes the colour by ~{colour_error:.2e}")
            }
            Cause::NormalMatrix { amplification, colour_error } => write!(
                f,
                "the normal matrix nearly cancels (K·n amplifies rounding {amplification:.2e}×; colour error ~{colour_error:.2e})"
            ),
            Cause::Shininess { shininess, colour_error } => write!(
                f,
                "shininess {shininess} amplifies the rounding of r·e at the highlight (colour error ~{colour_error:.2e})"
            ),
            Cause::GrazingLight { colour_error } => write!(
                f,
                "a light lies in the plane of the surface, so rounding decides whether the highlight is on (colour error ~{colour_error:.2e})"
            ),
            Cause::Unrenderable { reason } => write!(f, "the frame cannot be shaded: {reason}"),
        }
    }
}

/// The distance from `p` to triangle `abc`.
#[cfg(test)]
fn point_triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    p.distance(closest_point(p, a, b, c))
}

/// The point of triangle `abc` closest to `p` (Ericson, Real-Time Collision Detection §5.1.5).
fn closest_point(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    let closest = a + ab * (vb * denom) + ac * (vc * denom);
    if closest.is_finite() {
        closest
    } else {
        // A degenerate triangle: its nearest vertex.
        [a, b, c].into_iter().min_by(|u, v| p.distance(*u).total_cmp(&p.distance(*v))).unwrap_or(a)
    }
}

fn widen<const N: usize>(v: [f32; N]) -> [f64; N] {
    v.map(f64::from)
}

/// A point of the surface at which the shading's sensitivity is measured.
#[derive(Clone, Copy)]
struct Sample {
    /// Eye space, f64 from the frame's f32 inputs.
    p: DVec3,
    /// normalize(K·n).
    n: DVec3,
    /// δp and δn (see the module documentation).
    dp: f64,
    dn: f64,
}

/// The samples at the vertices, with each vertex's pixels per eye-space unit and window position.
fn vertex_samples(frame: &Frame) -> Vec<(Sample, f64, [f64; 2])> {
    let t = &frame.uniforms.transforms;
    let m = DMat4::from_cols_array_2d(&t.model_view.map(widen));
    let abs_m = DMat4::from_cols_array_2d(&t.model_view.map(|c| widen(c).map(f64::abs)));
    let proj = DMat4::from_cols_array_2d(&t.projection.map(widen));
    let k = DMat3::from_cols_array_2d(&t.normal_matrix.map(widen));
    let abs_k = DMat3::from_cols_array_2d(&t.normal_matrix.map(|c| widen(c).map(f64::abs)));
    let scale = f64::from(frame.width).max(f64::from(frame.height)) / 2.0;
    let px = scale * proj.x_axis.x.abs().max(proj.y_axis.y.abs());
    frame
        .mesh
        .positions
        .iter()
        .zip(&frame.mesh.normals)
        .map(|(q, n)| {
            let q = DVec4::from((DVec3::from_array(widen(*q)), 1.0));
            let p = (m * q).truncate();
            let dp = GPU_EPSILON * (abs_m * q.abs()).truncate().length();
            let n = DVec3::from_array(widen(*n));
            let kn = (k * n).length();
            let amplification = if kn > 0.0 { (abs_k * n.abs()).length() / kn } else { 0.0 };
            let clip = proj * DVec4::from((p, 1.0));
            let ndc = (clip.x / clip.w).abs().max((clip.y / clip.w).abs());
            let px_per_unit = px / clip.w.abs() * (1.0 + ndc);
            let window = [
                (clip.x / clip.w * 0.5 + 0.5) * f64::from(frame.width),
                (0.5 - clip.y / clip.w * 0.5) * f64::from(frame.height),
            ];
            let sample = Sample { p, n: normalize_or_zero(k * n), dp, dn: GPU_EPSILON * (1.0 + amplification) };
            (sample, px_per_unit, window)
        })
        .collect()
}

/// One sample's estimate, split by cause.
#[derive(Clone, Copy, Default)]
struct Estimate {
    position: f64,
    normal: f64,
    highlight: f64,
    grazing: f64,
    rest: f64,
}

impl Estimate {
    fn total(&self) -> f64 {
        let t = self.position + self.normal + self.highlight + self.grazing + self.rest;
        if t.is_nan() {
            f64::INFINITY
        } else {
            t
        }
    }
}

fn max_channel(v: DVec3) -> f64 {
    v.abs().max_element()
}

/// The estimate at one sample: the colour's change when p moves by δp and n turns by δn, the
/// highlight's magnitude rounding, the specular guard, and 2ε of the colour.
fn estimate(inputs: &ShadeInputs<DVec3>, s: &Sample, lights: &[(DVec3, [f64; 3])]) -> Estimate {
    let colour = inputs.shade(s.p, s.n);
    // The colour moved by the rounding itself: p displaced by ±δp along each axis, n turned by ±δn
    // about two tangents. Displacing by the error (not by an infinitesimal step) also catches a kink
    // within it, such as max(n·l, 0) of a light in the surface's plane; a kink up to KINK_REACH× farther
    // counts with the change past it, scaled back (the rounding is typical, the worst few times more).
    let reach = lights.iter().map(|(at, _)| at.distance(s.p)).fold(s.p.length(), f64::min);
    let moved = |p: DVec3, n: DVec3| max_channel(inputs.shade(p, n) - colour);
    let position = if reach > 0.0 {
        let axes = [DVec3::X, DVec3::Y, DVec3::Z, -DVec3::X, -DVec3::Y, -DVec3::Z];
        let at = |scale: f64| axes.iter().map(|&axis| moved(s.p + axis * (s.dp * scale), s.n)).fold(0.0, f64::max);
        at(1.0).max(at(KINK_REACH) / KINK_REACH)
    } else {
        f64::INFINITY
    };
    let normal = if s.n == DVec3::ZERO {
        0.0
    } else {
        let t1 = s.n.any_orthonormal_vector();
        let t2 = s.n.cross(t1);
        let at = |scale: f64| {
            [t1, t2, -t1, -t2].iter().map(|&t| moved(s.p, (s.n + t * (s.dn * scale)).normalize())).fold(0.0, f64::max)
        };
        at(1.0).max(at(KINK_REACH) / KINK_REACH)
    };
    let shininess = inputs.material.shininess;
    let e = normalize_or_zero(-s.p);
    let (mut highlight, mut grazing) = (0.0, 0.0);
    for light in &inputs.lights {
        let (l, att, dl) = match light.source {
            LightSource::Directional { direction } => (normalize_or_zero(-direction), 1.0, GPU_EPSILON),
            LightSource::Positional { position, attenuation: k } => {
                let d = position.distance(s.p);
                let att = if inputs.terms.attenuation { lighting::attenuation(k, d) } else { 1.0 };
                (normalize_or_zero(position - s.p), att, GPU_EPSILON + s.dp / d)
            }
        };
        let c_s = if inputs.terms.specular { max_channel(light.specular * inputs.material.specular) } else { 0.0 };
        let nl = s.n.dot(l);
        if nl > 0.0 {
            highlight += att * c_s * shininess * GPU_EPSILON;
        }
        // The guard [n·l > 0]: within f32's error of n·l a GPU may decide it the other way, and the
        // specular term jumps by its whole value (a light in the plane of a flat surface).
        if s.n != DVec3::ZERO && nl.abs() <= GUARD_MARGIN * (GPU_EPSILON + s.dn + dl) {
            grazing += att * c_s * lighting::reflect_about(l, s.n).dot(e).max(0.0).powf(shininess);
        }
    }
    Estimate { position, normal, highlight, grazing, rest: 2.0 * GPU_EPSILON * max_channel(colour) }
}

/// Estimates whether f32 evaluation of `frame` on a GPU legitimately differs from the reference by
/// more than `max_abs` per colour channel (the tolerance the GPU is held to), or moves edges near the
/// mask's coverage margin; see the module documentation. Triangles with indices out of range are
/// skipped; a frame the reference cannot shade is ill-conditioned ([`Cause::Unrenderable`]).
///
/// The estimate is the contract's Phong equation's; [`conditioning_in`] gives another reflection
/// model's.
pub fn conditioning(frame: &Frame, max_abs: f32) -> Conditioning {
    conditioning_in(frame, max_abs, lighting::ReflectionModel::Phong)
}

/// [`conditioning`] of the colour equation of `reflection`: Lambert's has no highlight, so neither the
/// shininess nor the guard of a light in a surface's plane makes it ill-conditioned; for Blinn–Phong's
/// (a highlight of the same size, a wider lobe) Phong's estimate is a close proxy.
pub fn conditioning_in(frame: &Frame, max_abs: f32, reflection: lighting::ReflectionModel) -> Conditioning {
    let max_abs = f64::from(max_abs);
    let reflection = match reflection {
        lighting::ReflectionModel::Lambert => lighting::ReflectionModel::Lambert,
        _ => lighting::ReflectionModel::Phong,
    };
    let inputs = match ShadeInputs::<DVec3>::new(frame, &frame.specialisation(), reflection) {
        Ok(inputs) => inputs,
        Err(e) => {
            return Conditioning {
                ill_conditioned: true,
                causes: vec![Cause::Unrenderable { reason: e.to_string() }],
                estimated_colour_error: f64::INFINITY,
                estimated_position_error_px: f64::INFINITY,
            }
        }
    };
    let verts = vertex_samples(frame);
    let lights: Vec<(DVec3, [f64; 3])> = inputs
        .lights
        .iter()
        .filter_map(|l| match l.source {
            LightSource::Positional { position, attenuation } => Some((position, attenuation)),
            LightSource::Directional { .. } => None,
        })
        .collect();
    let triangles: Vec<[usize; 3]> = frame
        .mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
        .filter(|t| t.iter().all(|&i| i < verts.len()))
        .collect();
    // The vertices, and each triangle's point nearest each positional light where that is inside it
    // (nearer than its vertices), with the nearest vertex's normal and the triangle's largest δp, δn.
    let mut samples: Vec<Sample> = verts.iter().map(|(s, ..)| *s).collect();
    for t in &triangles {
        let [a, b, c] = t.map(|i| verts[i]);
        // A triangle facing away from the eye is culled: nothing inside it is ever shaded.
        if (b.0.p - a.0.p).cross(c.0.p - a.0.p).dot(-a.0.p) <= 0.0 {
            continue;
        }
        let dp = a.0.dp.max(b.0.dp).max(c.0.dp);
        let dn = a.0.dn.max(b.0.dn).max(c.0.dn);
        // Inside the triangle, a barycentric grid every INTERIOR_SPACING_PX pixels or so on screen (at
        // most INTERIOR_STEPS per edge), with the normal interpolated as Phong does: a light's effect
        // between the vertices of a coarse mesh (a terminator, a highlight) is sampled too.
        let side = [(a.2, b.2), (b.2, c.2), (c.2, a.2)]
            .iter()
            .map(|(u, v)| (u[0] - v[0]).hypot(u[1] - v[1]))
            .fold(0.0, f64::max);
        // Near a positional light the colour varies over the light's distance d, in space rather than on
        // screen (a light at a silhouette, over triangles seen edge-on): also about d apart there.
        let side_3d =
            [(a.0.p, b.0.p), (b.0.p, c.0.p), (c.0.p, a.0.p)].iter().map(|(u, v)| u.distance(*v)).fold(0.0, f64::max);
        let near_light = lights
            .iter()
            .map(|(at, _)| at.distance(closest_point(*at, a.0.p, b.0.p, c.0.p)))
            .fold(f64::INFINITY, f64::min);
        let steps = (side / INTERIOR_SPACING_PX).max(side_3d / near_light).ceil().clamp(1.0, INTERIOR_STEPS) as u32;
        for i in 0..=steps {
            for j in 0..=(steps - i) {
                let k = steps - i - j;
                if i == steps || j == steps || k == steps {
                    continue;
                }
                let w = [i, j, k].map(|x| f64::from(x) / f64::from(steps));
                let p = a.0.p * w[0] + b.0.p * w[1] + c.0.p * w[2];
                let n = normalize_or_zero(a.0.n * w[0] + b.0.n * w[1] + c.0.n * w[2]);
                samples.push(Sample { p, n, dp, dn });
            }
        }
        // The point nearest each positional light, where that is inside the triangle.
        for (at, _) in &lights {
            let closest = closest_point(*at, a.0.p, b.0.p, c.0.p);
            let nearest = [a.0, b.0, c.0].into_iter().min_by(|u, v| u.p.distance(*at).total_cmp(&v.p.distance(*at)));
            if let Some(nearest) = nearest.filter(|v| closest.distance(*at) < v.p.distance(*at)) {
                samples.push(Sample { p: closest, n: nearest.n, dp, dn });
            }
        }
    }
    let estimates: Vec<Estimate> = samples.par_iter().map(|s| estimate(&inputs, s, &lights)).collect();
    let worst = |f: fn(&Estimate) -> f64| {
        estimates.iter().enumerate().map(|(i, e)| (f(e), i)).fold((0.0, 0), |a, b| {
            if b.0 > a.0 || b.0.is_nan() {
                b
            } else {
                a
            }
        })
    };
    let (colour_error, _) = worst(Estimate::total);
    let mut causes = Vec::new();
    let (position, at) = worst(|e| e.position);
    if position > 0.0 {
        let p = samples[at].p;
        let nearest_light = inputs
            .lights
            .iter()
            .enumerate()
            .filter_map(|(slot, l)| match l.source {
                LightSource::Positional { position, .. } => Some((slot, position.distance(p))),
                LightSource::Directional { .. } => None,
            })
            .min_by(|a, b| a.1.total_cmp(&b.1));
        causes.push(Cause::PositionRounding { eye_distance: p.length(), nearest_light, colour_error: position });
    }
    let (normal, at) = worst(|e| e.normal);
    if normal > 0.0 {
        let amplification = samples[at].dn / GPU_EPSILON - 1.0;
        causes.push(Cause::NormalMatrix { amplification, colour_error: normal });
    }
    let (highlight, _) = worst(|e| e.highlight);
    causes.push(Cause::Shininess { shininess: inputs.material.shininess, colour_error: highlight });
    let (grazing, _) = worst(|e| e.grazing);
    causes.push(Cause::GrazingLight { colour_error: grazing });

    let used = |i: &u32| verts.get(*i as usize);
    let (position_error_px, eye_distance) = frame
        .mesh
        .indices
        .iter()
        .filter_map(used)
        .fold((0.0f64, 0.0f64), |(e, d), (s, px, _)| (e.max(s.dp * px), d.max(s.p.length())));
    causes.push(Cause::Coverage { error_px: position_error_px, eye_distance });

    // NaN counts as reaching the flag.
    let flags = |x: f64, limit: f64| x >= limit || x.is_nan();
    causes.retain(|c| flags(c.severity(max_abs), 1.0));
    causes.sort_by(|a, b| b.severity(max_abs).total_cmp(&a.severity(max_abs)));
    let ill_conditioned = flags(colour_error * CONDITIONING_SAFETY, max_abs)
        || flags(position_error_px * COVERAGE_SAFETY, COVERAGE_MARGIN_PIXELS);
    if ill_conditioned && causes.is_empty() {
        // The sum flags it though no single cause does: name the largest.
        let largest = [
            Cause::PositionRounding { eye_distance, nearest_light: None, colour_error: position },
            Cause::NormalMatrix { amplification: 0.0, colour_error: normal },
            Cause::Shininess { shininess: inputs.material.shininess, colour_error: highlight },
            Cause::GrazingLight { colour_error: grazing },
        ]
        .into_iter()
        .max_by(|a, b| a.severity(max_abs).total_cmp(&b.severity(max_abs)));
        causes.extend(largest);
    }
    if !ill_conditioned {
        causes.clear();
    }
    Conditioning {
        ill_conditioned,
        causes,
        estimated_colour_error: colour_error,
        estimated_position_error_px: position_error_px,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_triangle_distance_regions() {
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        assert_eq!(point_triangle_distance(DVec3::new(0.25, 0.25, 2.0), a, b, c), 2.0);
        assert_eq!(point_triangle_distance(DVec3::new(-3.0, -4.0, 0.0), a, b, c), 5.0);
        assert_eq!(point_triangle_distance(DVec3::new(0.5, -1.0, 0.0), a, b, c), 1.0);
        assert!((point_triangle_distance(DVec3::new(1.0, 1.0, 0.0), a, b, c) - 0.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(point_triangle_distance(DVec3::new(3.0, 0.0, 4.0), a, b, c), 2f64.hypot(4.0));
        // A degenerate (collinear) triangle.
        assert_eq!(point_triangle_distance(DVec3::new(0.0, 1.0, 0.0), a, b, b * 2.0), 1.0);
    }
}
