//! What an image of one scene and model must look like.

use std::sync::{Arc, Mutex, OnceLock};

use framebuffer::{Image, Mask};
use reference::{Conditioning, Options, PhongNormal, Render, RenderError};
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
    /// The conditioning estimates asked of this frame, by tolerance (`f32` bits), and whether each was
    /// computed here (not given by `kept`); shared like `others`.
    conditioning: Arc<Mutex<Vec<(u32, Conditioning, bool)>>>,
    /// Where the other readings' renders and the conditioning estimates may already be (a cache),
    /// asked before they are computed.
    kept: Kept,
}

/// A source of the conditioning estimate under tolerance `max_abs` made earlier (a cache).
pub type KeptConditioning = dyn Fn(f32) -> Option<Conditioning> + Send + Sync;

#[derive(Clone, Default)]
struct Kept {
    readings: Option<Arc<KeptReadings>>,
    conditioning: Option<Arc<KeptConditioning>>,
}

impl std::fmt::Debug for Kept {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Kept(..)")
    }
}

/// A source of the other readings' renders made earlier (a cache): `None` when it has not all of them.
pub type KeptReadings = dyn Fn() -> Option<Vec<(PhongNormal, Render)>> + Send + Sync;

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
        Expected {
            options,
            reference,
            golden: None,
            others: Arc::default(),
            conditioning: Arc::default(),
            kept: Kept::default(),
        }
    }

    /// The same, asking `kept` for the other readings' renders when they are first needed, and rendering
    /// them only if it has not all of them. `kept` must give what [`Expected::readings`] would render.
    pub fn with_kept_readings(self, kept: Arc<KeptReadings>) -> Self {
        Expected { kept: Kept { readings: Some(kept), ..self.kept.clone() }, ..self }
    }

    /// The other readings' renders, if they have been made (rendered or given).
    pub fn readings_made(&self) -> Option<&[(PhongNormal, Render)]> {
        self.others.get().map(Vec::as_slice)
    }

    /// The same, asking `kept` for a conditioning estimate before computing it.
    pub fn with_kept_conditioning(self, kept: Arc<KeptConditioning>) -> Self {
        Expected { kept: Kept { conditioning: Some(kept), ..self.kept.clone() }, ..self }
    }

    /// `reference::conditioning_in(frame, max_abs, reflection)` of this expectation's frame: on the
    /// first call for each tolerance, given by the source [`Expected::with_kept_conditioning`] named or
    /// computed ([`crate::conditioning`]), and kept.
    pub fn conditioning(&self, frame: &Frame, max_abs: f32) -> Conditioning {
        let bits = max_abs.to_bits();
        let known = self
            .conditioning
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .iter()
            .find(|k| k.0 == bits)
            .map(|k| k.1.clone());
        if let Some(c) = known {
            return c;
        }
        let (c, computed) = match self.kept.conditioning.as_ref().and_then(|k| k(max_abs)) {
            Some(c) => (c, false),
            None => (crate::conditioning(frame, max_abs, self.options.reflection), true),
        };
        self.conditioning.lock().unwrap_or_else(|p| p.into_inner()).push((bits, c.clone(), computed));
        c
    }

    /// The conditioning estimates computed here (not given by a kept source), with their tolerances.
    pub fn conditioning_computed(&self) -> Vec<(f32, Conditioning)> {
        let known = self.conditioning.lock().unwrap_or_else(|p| p.into_inner());
        known.iter().filter(|k| k.2).map(|(bits, c, _)| (f32::from_bits(*bits), c.clone())).collect()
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
            if let Some(kept) = self.kept.readings.as_ref().and_then(|k| k()) {
                return kept;
            }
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
