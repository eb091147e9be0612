//! Every scene rendered with the submission and judged, the two overlapped: while the GPU renders
//! scene i + 1, another thread judges scene i (its reference read or rendered, the comparisons), so a
//! submission costs about its renders, not its renders plus its judgements.
//!
//! The events keep their meaning for a worker that is killed mid-way: a `SceneStart` is always the
//! last event before a render begins, so a timeout is blamed on the scene being rendered, and each
//! `SceneDone` follows in scene order as soon as the judgement is in.

use std::sync::mpsc;
use std::time::Instant;

use framebuffer::Image;
use scene::ShadingModel;

use super::job::{trace, Event, Job};
use super::scenes::{GradeScene, References};
use super::view::scene_result;
use outcome::SceneResult;

/// The GPU device being opened on a thread of its own, from the moment the submission is valid.
/// Dropping it waits for the thread, so no process exits while a driver is starting.
pub struct Opening(Option<std::thread::JoinHandle<Result<std::sync::Arc<gpu::Gpu>, String>>>);

impl Opening {
    /// Starts opening the adapter whose name contains `adapter` (default: the first, Vulkan preferred).
    pub fn start(adapter: Option<String>) -> Self {
        Opening(Some(std::thread::spawn(move || {
            let chosen = super::job::pick_adapter(adapter.as_deref())?;
            gpu::Gpu::open(&chosen).map_err(|e| e.to_string())
        })))
    }

    /// The device, once open (the first call only).
    pub fn wait(&mut self) -> Result<std::sync::Arc<gpu::Gpu>, String> {
        let opening = self.0.take().ok_or("the GPU was already taken")?;
        opening.join().map_err(|_| "the thread opening the GPU stopped".to_string())?
    }
}

impl Drop for Opening {
    fn drop(&mut self) {
        if let Some(opening) = self.0.take() {
            let _ = opening.join();
        }
    }
}

/// What rendering and judging every scene gave: the device, the submission's image of each scene,
/// the results by model (in `models`' order), and the references, for the hint.
pub struct Rendered {
    pub gpu: std::sync::Arc<gpu::Gpu>,
    pub images: Vec<Image>,
    pub per_model: Vec<Vec<SceneResult>>,
    pub references: References,
}

/// Renders each of `scenes` with `validated` on the device `opening` opens and judges it as each of
/// `models`, emitting the adapter and scene events; `t0` is the job's start, for the trace. The
/// references are made from the start, while the device opens.
#[allow(clippy::too_many_arguments)]
pub fn render_and_judge_scenes(
    job: &Job,
    scenes: &[GradeScene],
    models: &[ShadingModel],
    opening: &mut Opening,
    validated: &shaders::Validated,
    references: References,
    emit: &mut dyn FnMut(Event),
    t0: Instant,
) -> Result<Rendered, String> {
    type Judged = Result<(Vec<SceneResult>, Image), String>;
    let (to_judge, inbox) = mpsc::channel::<(usize, Image, framebuffer::TargetFormat, Instant)>();
    let (out, judged) = mpsc::channel::<Judged>();
    std::thread::scope(|s| {
        let judge = s.spawn(move || {
            let mut references = references;
            for index in 0..scenes.len() {
                // The references first, while the GPU renders this scene.
                let prepared: Result<(), String> =
                    models.iter().try_for_each(|&m| references.expected(scenes, index, m).map(|_| ()));
                let Ok((i, image, format, started)) = inbox.recv() else { break };
                debug_assert_eq!(i, index, "the scenes arrive in order");
                let scene = &scenes[index];
                let mut results = Vec::with_capacity(models.len());
                let mut failed = prepared.err();
                for &m in models.iter().filter(|_| failed.is_none()) {
                    let points = job.rubric.points(&scene.name, m);
                    let result = references
                        .expected(scenes, index, m)
                        .and_then(|expected| scene_result(scene, expected, &image, format, points, job.lang));
                    match result {
                        Ok(mut r) => {
                            r.seconds = started.elapsed().as_secs_f64();
                            results.push(r);
                        }
                        Err(e) => {
                            failed = Some(e);
                            break;
                        }
                    }
                }
                let stop = failed.is_some();
                if out.send(failed.map_or(Ok((results, image)), Err)).is_err() || stop {
                    break;
                }
            }
            references
        });
        let gpu = match opening.wait() {
            Ok(gpu) => gpu,
            Err(e) => {
                drop(to_judge);
                let _ = judge.join();
                return Err(e);
            }
        };
        trace("device open", t0);
        emit(Event::Adapter { name: gpu.adapter().to_string() });
        let mut images = Vec::with_capacity(scenes.len());
        let mut per_model: Vec<Vec<SceneResult>> = vec![Vec::new(); models.len()];
        // Emits one judged scene; an error once judging has failed.
        let mut take = |judgement: Judged, emit: &mut dyn FnMut(Event)| -> Result<(), String> {
            let (results, image) = judgement?;
            for (k, r) in results.iter().enumerate() {
                per_model[k].push(r.clone());
            }
            trace(results.first().map_or("", |r| r.scene.as_str()), t0);
            emit(Event::SceneDone { results });
            images.push(image);
            Ok(())
        };
        // A judging error stops the taking; a render error only the rendering, so every scene judged
        // before it is still reported, as it was when the two ran one after the other.
        let mut judging = Ok(());
        let mut rendering: Result<(), (String, String)> = Ok(());
        for (index, scene) in scenes.iter().enumerate() {
            // The judgements that came in while the last scene rendered, then this scene's start.
            while let Ok(j) = judged.try_recv() {
                judging = judging.and_then(|()| take(j, emit));
            }
            if judging.is_err() {
                break;
            }
            emit(Event::SceneStart { scene: scene.name.clone() });
            let started = Instant::now();
            let render = match gpu.render_validated(&scene.frame, validated, None) {
                Ok(r) => r,
                Err(e) => {
                    rendering = Err((scene.name.clone(), e.to_string()));
                    break;
                }
            };
            trace(&format!("{} rendered", scene.name), t0);
            if to_judge.send((index, render.image, render.format, started)).is_err() {
                break;
            }
        }
        drop(to_judge);
        for j in judged.iter() {
            judging = judging.and_then(|()| take(j, emit));
        }
        let references = judge.join().map_err(|_| "the thread judging the scenes stopped".to_string())?;
        if let Err((scene, what)) = rendering {
            // The scene that failed is the one in progress when the error is reported.
            emit(Event::SceneStart { scene });
            return Err(what);
        }
        judging?;
        if images.len() != scenes.len() {
            return Err("the thread judging the scenes stopped".into());
        }
        Ok(Rendered { gpu, images, per_model, references })
    })
}
