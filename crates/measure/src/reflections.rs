//! The mutation matrix in every reflection model (Lambert, Phong, Blinn–Phong) at the catalog as
//! written, and the same errors as a WebGL canvas would show them: its default framebuffer is 8-bit
//! unsigned normalized, so what the student sees is every channel clamped to [0, 1] (NaN written as 0,
//! as Vulkan and Direct3D define the conversion). A mistake whose only difference lies in negative or
//! over-one values is invisible there; these figures say which known mistakes that would hide, on
//! which scenes, and so whether judging GLSL ES submissions on clamped colours loses any.

use std::sync::Arc;
use std::time::Instant;

use gpu::Gpu;
use grade::mistakes::KNOWN;
use reference::Options;
use scene::{ReflectionModel, ShadingModel};
use serde::{Deserialize, Serialize};

use crate::matrix::{kth_largest, margin, MIN_MARGIN, MIN_SCENES};
use crate::MeasureError;

/// One shader's errors over the catalog in one reflection and shading model, on one adapter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClampRow {
    /// The mistake's id, or `None` for the model answer itself (the noise floor).
    pub mistake: Option<String>,
    pub reflection: String,
    pub model: String,
    pub adapter: String,
    /// Per scene, the max error against the nearest reading (`None`: non-finite pixels) …
    pub errors: Vec<Option<f32>>,
    /// … and the same with both images clamped to [0, 1] as an 8-bit canvas stores them.
    pub clamped: Vec<f32>,
}

/// The study: every row, the scenes, the widest tolerance the margins are over.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClampStudy {
    pub scenes: Vec<String>,
    pub widest: f32,
    pub rows: Vec<ClampRow>,
    /// Per reflection model, the smallest and the largest colour channel of any reference over the
    /// catalog (the pixels compared): inside [0, 1], a shader that clamps its colour as a page may
    /// still matches the reference exactly.
    #[serde(default)]
    pub reference_range: Vec<(String, f32, f32)>,
    pub renders: usize,
    pub seconds: f64,
}

/// A mistake × shading × reflection model, its margins folded over the adapters (the smallest).
#[derive(Clone, Debug, PartialEq)]
pub struct Folded {
    pub mistake: String,
    pub reflection: String,
    pub model: String,
    pub margins: Vec<f32>,
    pub clamped: Vec<f32>,
}

impl Folded {
    /// `mistake (model)`, as the mutation matrix labels a row.
    pub fn label(&self) -> String {
        format!("{} ({})", self.mistake, self.model)
    }

    /// Scenes with margin ≥ [`MIN_MARGIN`], plain and clamped.
    pub fn caught(&self) -> (usize, usize) {
        let n = |v: &[f32]| v.iter().filter(|&&m| m >= MIN_MARGIN).count();
        (n(&self.margins), n(&self.clamped))
    }

    /// The scenes (indices) that catch it plain but not clamped.
    pub fn lost(&self) -> Vec<usize> {
        (0..self.margins.len()).filter(|&s| self.margins[s] >= MIN_MARGIN && self.clamped[s] < MIN_MARGIN).collect()
    }

    /// The [`MIN_SCENES`]-th best margin, plain and clamped: the slack of the catching rule.
    pub fn second_best(&self) -> (f32, f32) {
        (kth_largest(&self.margins, MIN_SCENES - 1), kth_largest(&self.clamped, MIN_SCENES - 1))
    }
}

impl ClampStudy {
    /// The mistakes' rows, each the smallest margin over the adapters, in catalog order per reflection.
    pub fn folded(&self) -> Vec<Folded> {
        let mut out: Vec<Folded> = Vec::new();
        for row in self.rows.iter() {
            let Some(mistake) = &row.mistake else { continue };
            let plain: Vec<f32> = row.errors.iter().map(|&e| margin(e, self.widest)).collect();
            let clamped: Vec<f32> = row.clamped.iter().map(|&e| e / self.widest).collect();
            match out
                .iter_mut()
                .find(|f| &f.mistake == mistake && f.reflection == row.reflection && f.model == row.model)
            {
                Some(f) => {
                    for (a, b) in f.margins.iter_mut().zip(plain) {
                        *a = a.min(b);
                    }
                    for (a, b) in f.clamped.iter_mut().zip(clamped) {
                        *a = a.min(b);
                    }
                }
                None => out.push(Folded {
                    mistake: mistake.clone(),
                    reflection: row.reflection.clone(),
                    model: row.model.clone(),
                    margins: plain,
                    clamped,
                }),
            }
        }
        out
    }

    /// The model answer's largest error over the catalog as a fraction of its adapter's tolerance,
    /// plain and clamped, per reflection model: `(reflection, plain, clamped)`.
    pub fn noise_floors(&self, tolerance_of: impl Fn(&str) -> f32) -> Vec<(String, f32, f32)> {
        let mut out: Vec<(String, f32, f32)> = Vec::new();
        for row in self.rows.iter().filter(|r| r.mistake.is_none()) {
            let t = tolerance_of(&row.adapter);
            let plain = row.errors.iter().map(|e| e.map_or(f32::INFINITY, |e| e / t)).fold(0.0, f32::max);
            let clamped = row.clamped.iter().map(|e| e / t).fold(0.0, f32::max);
            match out.iter_mut().find(|(r, _, _)| r == &row.reflection) {
                Some(entry) => {
                    entry.1 = entry.1.max(plain);
                    entry.2 = entry.2.max(clamped);
                }
                None => out.push((row.reflection.clone(), plain, clamped)),
            }
        }
        out
    }
}

/// Renders the model answer and every known mistake of each reflection × shading model on every
/// catalog scene as written, on each of `gpus`, and measures each image plain and clamped.
///
/// Errors: a scene, reference or GPU render that fails, or a mistake that no longer applies.
pub fn measure(gpus: &[Arc<Gpu>], progress: &dyn Fn(&str)) -> Result<ClampStudy, MeasureError> {
    let started = Instant::now();
    let catalog = crate::sweep::catalog_scenes(&crate::Config::full())?;
    let scenes: Vec<String> = catalog.iter().map(|(n, _)| n.clone()).collect();
    let tolerances: Vec<compare::Tolerance> = gpus.iter().map(|g| judge::tolerance_for(g.format())).collect();
    let widest = tolerances.iter().map(|t| t.max_abs).fold(0.0, f32::max);
    let mut rows: Vec<ClampRow> = Vec::new();
    let mut renders = 0;
    let mut reference_range = Vec::new();
    for reflection in ReflectionModel::ALL {
        let (mut low, mut high) = (f32::INFINITY, f32::NEG_INFINITY);
        progress(&format!(
            "the mutation matrix in {} and on a canvas ({:.0} s so far)",
            reflection.name(),
            started.elapsed().as_secs_f64()
        ));
        for model in ShadingModel::ALL {
            let (path, answer) = shaders::model_answer_in(model, reflection);
            let mut shaders_: Vec<(Option<&str>, String)> = vec![(None, answer.to_string())];
            for m in KNOWN.iter().filter(|m| m.applies_in(model, reflection)) {
                let edited = m.apply(answer).ok_or_else(|| MeasureError::Mistake(m.id.to_string()))?;
                shaders_.push((Some(m.id), edited));
            }
            let first_row = rows.len();
            for gpu in gpus {
                for (mistake, _) in &shaders_ {
                    rows.push(ClampRow {
                        mistake: mistake.map(str::to_string),
                        reflection: reflection.name().to_string(),
                        model: model.name().to_string(),
                        adapter: gpu.adapter().to_string(),
                        errors: Vec::with_capacity(scenes.len()),
                        clamped: Vec::with_capacity(scenes.len()),
                    });
                }
            }
            for (name, scene) in &catalog {
                let frame = crate::variant::frame_at(name, scene, scene.width, crate::variant::CATALOG_TESSELLATION)?;
                let what = format!("{name} {} {}", reflection.name(), model.name());
                let options = Options { reflection, ..Options::new(model) };
                let expected = judge::Expected::render(&frame, options)
                    .map_err(|source| MeasureError::Reference { what: what.clone(), source })?;
                let r = &expected.reference;
                for (i, p) in r.image.pixels.iter().enumerate() {
                    let (x, y) = ((i as u32) % r.image.width, (i as u32) / r.image.width);
                    if !r.mask.is_exempt(x, y) {
                        for &c in &p[..3] {
                            low = low.min(c);
                            high = high.max(c);
                        }
                    }
                }
                for (g, gpu) in gpus.iter().enumerate() {
                    for (k, (mistake, source)) in shaders_.iter().enumerate() {
                        let label = format!("{path} with {}", mistake.unwrap_or("nothing"));
                        // Unspecialised, as a student's shader is.
                        let image = gpu
                            .render(&frame, source, &label, None)
                            .map_err(|e| MeasureError::Gpu {
                                what: what.clone(),
                                adapter: gpu.adapter().to_string(),
                                reason: e.to_string(),
                            })?
                            .image;
                        renders += 1;
                        let t = &tolerances[g];
                        let nearest = judge::nearest_reading(&frame, &expected, &image, t, false, None)
                            .map_err(|source| MeasureError::Compare { what: what.clone(), source })?;
                        let clamped = judge::canvas_comparison(&frame, &expected, &image, t)
                            .map_err(|source| MeasureError::Compare { what: what.clone(), source })?
                            .max_error();
                        let row = &mut rows[first_row + g * shaders_.len() + k];
                        row.errors.push(nearest.error);
                        row.clamped.push(clamped);
                    }
                }
            }
        }
        reference_range.push((reflection.name().to_string(), low, high));
    }
    Ok(ClampStudy { scenes, widest, rows, reference_range, renders, seconds: started.elapsed().as_secs_f64() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folding_keeps_the_smallest_margin_over_the_adapters_and_lists_what_clamping_loses() {
        let row = |adapter: &str, errors: Vec<Option<f32>>, clamped: Vec<f32>| ClampRow {
            mistake: Some("diffuse-unclamped".into()),
            reflection: "lambert".into(),
            model: "gouraud".into(),
            adapter: adapter.into(),
            errors,
            clamped,
        };
        let study = ClampStudy {
            scenes: vec!["a".into(), "b".into(), "c".into()],
            // Powers of two, so that every margin is exact.
            widest: 1.0 / 1024.0,
            rows: vec![
                row("x", vec![Some(0.5), Some(0.0234375), None], vec![0.5, 0.0, 0.25]),
                row("y", vec![Some(0.375), Some(0.03125), None], vec![0.375, 1.0 / 1024.0, 0.3125]),
            ],
            reference_range: Vec::new(),
            renders: 6,
            seconds: 0.0,
        };
        let folded = study.folded();
        assert_eq!(folded.len(), 1);
        let f = &folded[0];
        assert_eq!(f.margins, vec![384.0, 24.0, f32::INFINITY]);
        assert_eq!(f.clamped, vec![384.0, 0.0, 256.0]);
        assert_eq!(f.caught(), (3, 2));
        assert_eq!(f.lost(), vec![1]);
        assert_eq!(f.label(), "diffuse-unclamped (gouraud)");
    }
}
