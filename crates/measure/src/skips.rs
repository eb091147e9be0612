//! What each skip of the scene-needs analysis saves, on both sides: for every [`Skip`], the catalog
//! scenes it applies to, rendered with every skip they allow and again with that one undone — by the CPU
//! reference (f64, both models) and by the project's shaders on each adapter (pipelines warm). The
//! `no-inverse` skip happens while the scene is resolved into a frame, so its CPU side times
//! `Scene::frame` against `Scene::frame_inverting`; a GPU never inverts (K arrives as a uniform).

use std::time::{Duration, Instant};

use reference::Options;
use scene::{Frame, Scene, ShadingModel, Skip, Specialisation};
use serde::{Deserialize, Serialize};

use crate::MeasureError;

/// One skip's saving on one side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SkipSide {
    /// `cpu reference` or the adapter.
    pub side: String,
    /// Seconds with every skip the scenes allow, summed over the scenes and both models (medians).
    pub with_skip: f64,
    /// Seconds with this skip undone, the others kept.
    pub without_skip: f64,
}

impl SkipSide {
    /// without / with: how many times faster the skip makes this side.
    pub fn speedup(&self) -> f64 {
        self.without_skip / self.with_skip
    }
}

/// One skip, where it applies, and its saving on each side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SkipMeasure {
    /// [`Skip::name`], or `all` for every skip against none.
    pub skip: String,
    /// The catalog scenes the skip applies to.
    pub scenes: Vec<String>,
    /// The CPU side first, then each adapter; a side the skip does not touch is absent.
    pub sides: Vec<SkipSide>,
}

/// The medians of `repeats` runs of `with` and of `without`, taken in alternation (after one untimed run
/// of each, which warms caches and pipelines), so drift in the machine's load falls on both alike.
fn paired<E>(
    repeats: usize,
    mut with: impl FnMut() -> Result<(), E>,
    mut without: impl FnMut() -> Result<(), E>,
) -> Result<(f64, f64), E> {
    with()?;
    without()?;
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for i in 0..repeats.max(1) {
        // Alternate which goes first, too.
        for first in [i % 2 == 0, i % 2 != 0] {
            let started = Instant::now();
            if first {
                with()?
            } else {
                without()?
            }
            if first {
                a.push(started.elapsed())
            } else {
                b.push(started.elapsed())
            }
        }
    }
    let med = |mut v: Vec<Duration>| {
        v.sort();
        v[v.len() / 2].as_secs_f64()
    };
    Ok((med(a), med(b)))
}

/// The CPU reference's times on `frame` (both models, f64) with every skip and with `undone` forced.
fn cpu(frame: &Frame, undone: Specialisation, repeats: usize, what: &str) -> Result<(f64, f64), MeasureError> {
    let (mut with, mut without) = (0.0, 0.0);
    for model in ShadingModel::ALL {
        let lean = Options::new(model);
        let full = Options { force: undone, ..lean };
        let (a, b) =
            paired(repeats, || reference::render(frame, &lean).map(drop), || reference::render(frame, &full).map(drop))
                .map_err(|source| MeasureError::Reference { what: what.to_string(), source })?;
        (with, without) = (with + a, without + b);
    }
    Ok((with, without))
}

/// The project's shaders' times on `frame` on `gpu` (both models) under `spec` and under `undone`.
fn gpu_time(
    gpu: &gpu::Gpu,
    frame: &Frame,
    (spec, undone): (Specialisation, Specialisation),
    repeats: usize,
    what: &str,
) -> Result<(f64, f64), MeasureError> {
    let (mut with, mut without) = (0.0, 0.0);
    for model in ShadingModel::ALL {
        let (path, source) = shaders::model_answer(model);
        let (a, b) = paired(
            repeats,
            || gpu.render(frame, source, path, Some(spec)).map(drop),
            || gpu.render(frame, source, path, Some(undone)).map(drop),
        )
        .map_err(|e| MeasureError::Gpu {
            what: what.to_string(),
            adapter: gpu.adapter().to_string(),
            reason: e.to_string(),
        })?;
        (with, without) = (with + a, without + b);
    }
    Ok((with, without))
}

/// Measures every skip (and all of them together) over `catalog` ((name, scene), as the sweep names
/// them), `repeats` timed runs each; `progress` hears one line per skip.
pub fn measure(
    catalog: &[(String, Scene)],
    gpus: &[std::sync::Arc<gpu::Gpu>],
    repeats: usize,
    progress: &dyn Fn(&str),
) -> Result<Vec<SkipMeasure>, MeasureError> {
    let frames: Vec<(&str, &Scene, Frame)> =
        catalog.iter().map(|(n, s)| Ok((n.as_str(), s, s.frame()?))).collect::<Result<_, MeasureError>>()?;
    let mut out = Vec::new();
    for skip in Skip::ALL.map(Some).into_iter().chain([None]) {
        let name = skip.map_or("all", Skip::name);
        progress(&format!("timing the {name} skip"));
        let applies =
            |f: &Frame| skip.map_or(!f.specialisation().skips().is_empty(), |s| s.applies(&f.specialisation()));
        let here: Vec<&(&str, &Scene, Frame)> = frames.iter().filter(|(_, _, f)| applies(f)).collect();
        let undo = |spec: Specialisation| skip.map_or(Specialisation::FULL, |s| s.undo(spec));
        let mut sides = Vec::new();
        if skip == Some(Skip::Inverse) {
            // Resolving is microseconds: time a batch of resolutions per sample.
            let batch = 200;
            let (mut with_skip, mut without_skip) = (0.0, 0.0);
            for (_, scene, _) in &here {
                let resolve = |inverting: bool| {
                    move || {
                        for _ in 0..batch {
                            if inverting {
                                scene.frame_inverting()?
                            } else {
                                scene.frame()?
                            };
                        }
                        Ok::<_, scene::SceneError>(())
                    }
                };
                let (a, b) = paired(repeats, resolve(false), resolve(true))?;
                with_skip += a / f64::from(batch);
                without_skip += b / f64::from(batch);
            }
            sides.push(SkipSide { side: "cpu: Scene::frame".into(), with_skip, without_skip });
        } else {
            let (mut with_skip, mut without_skip) = (0.0, 0.0);
            for (name, _, frame) in &here {
                let (a, b) = cpu(frame, undo(Specialisation::NONE), repeats, name)?;
                (with_skip, without_skip) = (with_skip + a, without_skip + b);
            }
            sides.push(SkipSide { side: "cpu reference".into(), with_skip, without_skip });
            for gpu in gpus {
                let (mut with_skip, mut without_skip) = (0.0, 0.0);
                for (name, _, frame) in &here {
                    let spec = frame.specialisation();
                    let (a, b) = gpu_time(gpu, frame, (spec, undo(spec)), repeats, name)?;
                    (with_skip, without_skip) = (with_skip + a, without_skip + b);
                }
                sides.push(SkipSide { side: gpu.adapter().to_string(), with_skip, without_skip });
            }
        }
        out.push(SkipMeasure {
            skip: name.to_string(),
            scenes: here.iter().map(|(n, _, _)| n.to_string()).collect(),
            sides,
        });
    }
    Ok(out)
}
