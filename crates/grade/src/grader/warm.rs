//! `shadecheck cache warm`: everything the grader keeps in its cache computed ahead of the first
//! submission — each scene's references in every reading and its conditioning estimate, and the
//! render of every known mistake on every scene, in the assignment's reflection model and each shading
//! model, on this adapter. A grader image (Gradescope's `setup.sh`, a PrairieLearn image) warms it once
//! when it is built, so every container started from it grades a failing submission without rendering
//! anything but the submission.

use std::path::Path;

use scene::{ReflectionModel, ShadingModel};

use super::hint::{mistake_entry, mistake_label};
use super::scenes::{load_scenes, References, SceneSource};
use crate::mistakes::KNOWN;

/// What a warm-up did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Warmed {
    /// The adapter the renders are for.
    pub adapter: String,
    /// Known mistakes' renders made and kept …
    pub written: usize,
    /// … and those already kept, read back whole.
    pub present: usize,
}

/// Fills the cache folder `dir` (a build's, [`super::cache::build_dir`]) for `scenes` in `reflection`
/// and `models`, on the adapter whose name contains `adapter` (default: the grader's choice).
/// `progress(done, total)` after each scene. Runs the project's own shaders, in this process.
pub fn warm(
    dir: &Path,
    scenes: &SceneSource,
    reflection: ReflectionModel,
    models: &[ShadingModel],
    adapter: Option<&str>,
    progress: &dyn Fn(usize, usize),
) -> Result<Warmed, String> {
    let scenes = load_scenes(scenes)?;
    let described = super::job::pick_adapter(adapter)?;
    let gpu = gpu::Gpu::open(&described).map_err(|e| e.to_string())?;
    let name = gpu.adapter().to_string();
    let tolerance = judge::tolerance_for(gpu.format());
    let mut warmed = Warmed { adapter: name.clone(), ..Warmed::default() };
    let mut references = References::new(Some(dir.to_path_buf()), reflection);
    for (index, s) in scenes.iter().enumerate() {
        let hash = s.frame.content_hash();
        for &model in models {
            let expected = references.expected(&scenes, index, model)?;
            let _ = expected.conditioning(&s.frame, tolerance.max_abs);
            // The other readings too: a failing scene is held to each of them.
            let _ = expected.readings(&s.frame).count();
            let (answer_path, answer) = shaders::model_answer_in(model, reflection);
            for mistake in KNOWN.iter().filter(|m| m.applies_in(model, reflection)) {
                let Some(source) = mistake.apply(answer) else { continue };
                let entry = mistake_entry(dir, &name, &source, &hash, mistake.id, &s.name, model, reflection);
                if super::cache::load(&entry).is_some() {
                    warmed.present += 1;
                    continue;
                }
                // Unspecialised, as the hint renders it.
                let label = mistake_label(answer_path, mistake.id);
                let render = gpu.render(&s.frame, &source, &label, None).map_err(|e| format!("{}: {e}", s.name))?;
                super::cache::store(&entry, &render.image);
                warmed.written += 1;
            }
        }
        progress(index + 1, scenes.len());
    }
    references.persist(&scenes);
    Ok(warmed)
}
