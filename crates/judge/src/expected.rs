//! What an image of one scene and model must look like.

use std::sync::{Arc, OnceLock};

use framebuffer::{Image, Mask};
use reference::{Options, PhongNormal, Render, RenderError};
use scene::{Frame, ShadingModel};

/// The images a conforming render of one frame and model may match: the CPU reference in the project's
/// reading (the goldens'), the contract's other readings (`reference::readings`), rendered the first
/// time a judge needs them, and the committed golden where there is one.
#[derive(Clone, Debug)]
pub struct Expected {
    /// What the reference was rendered with: the model, the precision, the project's reading.
    pub options: Options,
    /// The reference render in the project's reading.
    pub reference: Render,
    /// The golden image and mask (16-bit codes back to floats), held to [`crate::golden_tolerance`].
    pub golden: Option<(Image, Mask)>,
    /// The other readings' renders; clones share them, so every adapter, shader and hint judged
    /// against this frame renders them at most once.
    others: Arc<OnceLock<Vec<(PhongNormal, Render)>>>,
}

impl Expected {
    /// Renders the reference of `frame` with `options` (its reading replaced by the project's own).
    pub fn render(frame: &Frame, options: Options) -> Result<Self, RenderError> {
        let options = Options { phong_normal: PhongNormal::default(), ..options };
        Ok(Expected::new(reference::render(frame, &options)?, options))
    }

    /// The reference of `model` in f64 on the global thread pool: what conformance and grading hold to.
    pub fn of(frame: &Frame, model: ShadingModel) -> Result<Self, RenderError> {
        Expected::render(frame, Options::new(model))
    }

    /// An expectation from a reference already rendered (or read from a cache) with `options`.
    pub fn new(reference: Render, options: Options) -> Self {
        Expected { options, reference, golden: None, others: Arc::default() }
    }

    /// The same, also held to `golden`.
    pub fn with_golden(self, golden: Option<(Image, Mask)>) -> Self {
        Expected { golden, ..self }
    }

    /// The shading model.
    pub fn model(&self) -> ShadingModel {
        self.options.model
    }

    /// Every reading's render, the project's first: `(reading, render)`. The others are rendered from
    /// `frame` (which must be the frame of the reference) on the first call; one the reference cannot
    /// render is left out, since the default reading rendered and it is the one reported.
    pub fn readings<'a>(&'a self, frame: &Frame) -> impl Iterator<Item = (PhongNormal, &'a Render)> {
        let others = self.others.get_or_init(|| {
            reference::readings(self.model())
                .iter()
                .skip(1)
                .filter_map(|&phong_normal| {
                    let options = Options { phong_normal, ..self.options };
                    reference::render(frame, &options).ok().map(|r| (phong_normal, r))
                })
                .collect()
        });
        std::iter::once((self.options.phong_normal, &self.reference)).chain(others.iter().map(|(p, r)| (*p, r)))
    }
}
