//! What a render is asked to do: the shading model and the reading of the contract it follows, the
//! precision of the shading arithmetic, and how many threads to use.

use lighting::ReflectionModel;
use scene::{ShadingModel, Specialisation};

/// Which vertex-stage normal the Phong model interpolates. The contract accepts all three; they agree
/// exactly under a rigid or uniformly scaled model-view and differ by a few 1e-3 under non-uniform scale.
/// `Unnormalized` and `ObjectSpace` are the same function up to rounding (K is constant over the draw,
/// so K·interpolated(n) = interpolated(K·n)); only `NormalizedPerVertex` differs from them.
/// Gouraud ignores this: it always lights the vertex with n = normalize(K·normal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum PhongNormal {
    /// The vertex stage passes normalize(K·normal); the fragment renormalizes the interpolated vector.
    /// The project's own shader does this.
    #[default]
    NormalizedPerVertex,
    /// The vertex stage passes K·normal as it is; the fragment normalizes the interpolated vector.
    Unnormalized,
    /// The vertex stage passes the object-space normal; the fragment computes normalize(K·interpolated).
    ObjectSpace,
}

impl PhongNormal {
    /// Every reading the contract accepts, the project's own (the goldens') first.
    pub const ALL: [PhongNormal; 3] =
        [PhongNormal::NormalizedPerVertex, PhongNormal::Unnormalized, PhongNormal::ObjectSpace];

    /// `normalized-per-vertex`, `unnormalized`, `object-space`: the reading's name in reports.
    pub fn name(self) -> &'static str {
        match self {
            PhongNormal::NormalizedPerVertex => "normalized-per-vertex",
            PhongNormal::Unnormalized => "unnormalized",
            PhongNormal::ObjectSpace => "object-space",
        }
    }
}

/// The readings of `model` the contract accepts, the project's own first: all three for Phong, the one
/// reading there is for Gouraud (which lights each vertex with n = normalize(K·normal)). The one place
/// that says which images a conforming shader may produce; every judge of an image asks here.
pub fn readings(model: ShadingModel) -> &'static [PhongNormal] {
    match model {
        ShadingModel::Phong => &PhongNormal::ALL,
        ShadingModel::Gouraud => &PhongNormal::ALL[..1],
    }
}

/// The arithmetic of the shading stage: `lighting` instantiated with glam's `DVec3` (f64) or `Vec3`
/// (f32), per-vertex values and interpolation included. Rasterization (vertex positions, coverage,
/// depth, barycentrics) is always f64, so both precisions pick the same pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    /// f64: the reference.
    #[default]
    F64,
    /// f32, like a GPU's shader arithmetic (without its fused multiply-adds): for the time-vs-error study.
    F32,
}

impl Precision {
    /// Both, the reference's first.
    pub const ALL: [Precision; 2] = [Precision::F64, Precision::F32];

    /// `f64` or `f32`.
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }
}

/// The options of [`crate::render`]. [`Options::new`] gives the defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Options {
    /// Gouraud (light per vertex) or Phong (light per fragment): the shading method.
    pub model: ShadingModel,
    /// Which terms the colour equation sums: Lambert, Phong (the contract's) or Blinn–Phong.
    pub reflection: ReflectionModel,
    /// The Phong reading (ignored for Gouraud).
    pub phong_normal: PhongNormal,
    /// The shading arithmetic's precision.
    pub precision: Precision,
    /// Work to do even where the frame's [`scene::Specialisation`] says it is not needed: the render
    /// uses `frame.specialisation().union(force)`. [`Specialisation::NONE`] (the default) skips all the
    /// frame allows; [`Specialisation::FULL`] skips nothing. The image, mask and alternatives are
    /// bit-identical either way; this exists to measure each skip's saving and to test that claim.
    pub force: Specialisation,
    /// `Some(n)`: render on a rayon pool of n threads (pools are built once per size and kept for the
    /// process); `None`: rayon's global pool. The result does not depend on the thread count.
    pub threads: Option<usize>,
}

impl Options {
    /// `model` with the defaults: the Phong reflection model, [`PhongNormal::NormalizedPerVertex`], [`Precision::F64`], specialised
    /// every skip the frame allows, the global thread pool.
    pub fn new(model: ShadingModel) -> Self {
        Options {
            model,
            reflection: ReflectionModel::default(),
            phong_normal: PhongNormal::default(),
            precision: Precision::default(),
            force: Specialisation::NONE,
            threads: None,
        }
    }
}
