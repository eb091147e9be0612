//! The sweep: every catalog scene at each image size × tessellation, for each shading model, compared
//! with the f64 and the f32 reference, on each adapter — the project's shader (the noise floor and the
//! time to grade one submission) and every known mistake (the mutation matrix).

use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use gpu::Gpu;
use grade::mistakes::{Mistake, KNOWN};
use reference::{Options, Precision};
use scene::{Frame, Scene, ShadingModel};
use serde::{Deserialize, Serialize};

use crate::matrix::{Matrix, Row, MIN_MARGIN};
use crate::variant::{frame_at, CATALOG_TESSELLATION};
use crate::MeasureError;

/// What to sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Config {
    /// Image sides in pixels (every catalog image is square).
    pub sizes: Vec<u32>,
    /// Factors on the catalog's tessellation (1 = as written; see [`crate::variant::tessellated`]).
    pub tessellations: Vec<f64>,
    /// The reference arithmetics to compare with.
    pub precisions: Vec<Precision>,
    /// Timed runs of each render and comparison of the project's shader; the median counts.
    pub repeats: usize,
    /// Only these catalog scenes (`None`: all).
    pub scenes: Option<Vec<String>>,
    /// Only these known mistakes (`None`: all of `grade::mistakes::KNOWN`).
    pub mistakes: Option<Vec<String>>,
}

impl Config {
    /// The sweep: 32² … 512² × tessellation ½, 1, 2 × f64/f32, the whole catalog and every
    /// mistake (a few minutes on 2 cores in release).
    pub fn full() -> Self {
        Config {
            sizes: vec![32, 64, 128, 256, 512],
            tessellations: vec![0.5, 1.0, 2.0],
            precisions: Precision::ALL.to_vec(),
            repeats: 3,
            scenes: None,
            mistakes: None,
        }
    }

    /// A smaller sweep (about a quarter of the time): 64², 128², 256² at the catalog's tessellation.
    pub fn quick() -> Self {
        Config { sizes: vec![64, 128, 256], tessellations: vec![CATALOG_TESSELLATION], ..Config::full() }
    }
}

/// The time to grade one submission of one model over the catalog at one point, in seconds: the
/// reference renders, the GPU renders (pipelines warm) and the comparisons, each the median of
/// [`Config::repeats`] runs, summed over the scenes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Cost {
    pub reference: f64,
    pub gpu: f64,
    pub compare: f64,
}

impl Cost {
    /// The whole: reference + GPU + comparison.
    pub fn total(&self) -> f64 {
        self.reference + self.gpu + self.compare
    }
}

/// The largest error of the project's own shader at a point: the noise floor a mistake must rise above.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Noise {
    /// The largest per-channel |GPU − reference| over the catalog (finite pixels; a non-finite pixel
    /// would be a bug and makes it infinite, serialised as `null`).
    pub max_error: Option<f32>,
    /// The scene where it was seen.
    pub scene: String,
}

/// Where a sweep point sits: one image size, tessellation, model, reference arithmetic and adapter.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Coordinates {
    pub side: u32,
    /// The tessellation factor in thousandths (kept integral so coordinates compare exactly).
    pub tessellation_milli: u32,
    pub model: String,
    pub precision: Precision,
    pub adapter: String,
}

impl Coordinates {
    /// The tessellation factor.
    pub fn tessellation(&self) -> f64 {
        f64::from(self.tessellation_milli) / 1000.0
    }
}

fn milli(factor: f64) -> u32 {
    (factor * 1000.0).round() as u32
}

/// The measurements of one point (the mutation matrix is in [`Sweep::matrices`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Measured {
    pub at: Coordinates,
    pub cost: Cost,
    pub noise: Noise,
    /// The adapter's tolerance (its target format's).
    pub tolerance: f32,
}

/// Everything a sweep measured: plain data, serialisable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    pub config: Config,
    /// Where and when it ran.
    pub machine: crate::Machine,
    /// The scenes, in catalog order.
    pub scenes: Vec<String>,
    /// The adapters, as `gpu` names them.
    pub adapters: Vec<String>,
    /// The widest tolerance of the adapters (margins are taken over it, so a margin holds on every one).
    pub widest_tolerance: f32,
    /// The catalog's own image side (the scenes as written).
    pub catalog_side: u32,
    pub points: Vec<Measured>,
    /// One mutation matrix per (side, tessellation, model, precision, adapter).
    pub matrices: Vec<Matrix>,
    /// GPU renders made.
    pub renders: usize,
    /// Wall-clock seconds of the whole sweep.
    pub seconds: f64,
}

/// The median duration of `repeats` runs of `f` (at least one), with the last result.
fn timed<T, E>(repeats: usize, mut f: impl FnMut() -> Result<T, E>) -> Result<(T, Duration), E> {
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let started = Instant::now();
        last = Some(f()?);
        times.push(started.elapsed());
    }
    times.sort();
    Ok((last.expect("at least one run"), times[times.len() / 2]))
}

/// The expected images of one scene and model in one arithmetic (the contract's other readings rendered
/// on first need, by the judge), and the time the project's reading took to render.
struct References {
    expected: judge::Expected,
    seconds: Duration,
}

fn references(
    frame: &Frame,
    model: ShadingModel,
    a: Precision,
    repeats: usize,
    what: &str,
) -> Result<References, MeasureError> {
    let options = Options { precision: a, ..Options::new(model) };
    let error = |source| MeasureError::Reference { what: what.to_string(), source };
    let (first, seconds) = timed(repeats, || reference::render(frame, &options)).map_err(error)?;
    Ok(References { expected: judge::Expected::new(first, options), seconds })
}

/// One mistake's row in the making: per scene its error and its evidence.
type Cells = (Vec<Option<f32>>, Vec<u64>);

/// `judge::nearest_reading`, its error naming what was compared.
fn nearest_reading(
    frame: &Frame,
    r: &References,
    image: &framebuffer::Image,
    tolerance: &compare::Tolerance,
    first_only: bool,
    strict: Option<f32>,
    what: &str,
) -> Result<judge::Nearest, MeasureError> {
    judge::nearest_reading(frame, &r.expected, image, tolerance, first_only, strict)
        .map_err(|source| MeasureError::Compare { what: what.to_string(), source })
}

/// The catalog scenes `config` selects, by file stem, in catalog order.
pub fn catalog_scenes(config: &Config) -> Result<Vec<(String, Scene)>, MeasureError> {
    let all = scene::builtin_catalog()?;
    let named: Vec<(String, Scene)> = all
        .into_iter()
        .map(|(path, s)| (path.file_stem().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(), s))
        .filter(|(name, _)| config.scenes.as_ref().is_none_or(|only| only.contains(name)))
        .collect();
    if named.is_empty() {
        return Err(MeasureError::Empty("no catalog scene selected".into()));
    }
    Ok(named)
}

/// The known mistakes `config` selects among those of the contract's reflection model (Phong), which
/// the sweep measures in.
pub fn mistakes(config: &Config) -> Vec<&'static Mistake> {
    KNOWN
        .iter()
        .filter(|m| m.reflections.contains(&scene::ReflectionModel::Phong))
        .filter(|m| config.mistakes.as_ref().is_none_or(|only| only.iter().any(|o| o == m.id)))
        .collect()
}

/// Runs the sweep on `gpus` (one per adapter), reporting progress through `progress`.
///
/// Errors: a scene that cannot be resized or tessellated, a reference or GPU render that fails, or a
/// mistake that no longer applies to its model answer.
pub fn run(config: &Config, gpus: &[Arc<Gpu>], progress: &dyn Fn(&str)) -> Result<Sweep, MeasureError> {
    let started = Instant::now();
    let machine = crate::Machine::now();
    if gpus.is_empty() {
        return Err(MeasureError::NoAdapter);
    }
    if config.sizes.is_empty() || config.tessellations.is_empty() || config.precisions.is_empty() {
        return Err(MeasureError::Empty("name at least one size, tessellation and precision".into()));
    }
    let catalog = catalog_scenes(config)?;
    let scenes: Vec<String> = catalog.iter().map(|(n, _)| n.clone()).collect();
    let chosen = mistakes(config);
    let adapters: Vec<String> = gpus.iter().map(|g| g.adapter().to_string()).collect();
    let tolerances: Vec<compare::Tolerance> = gpus.iter().map(|g| judge::tolerance_for(g.format())).collect();
    let widest = tolerances.iter().map(|t| t.max_abs).fold(0.0, f32::max);
    // The mistaken shaders, made once: (mistake, model, label, source).
    let mut wrong = Vec::new();
    for m in &chosen {
        for &model in m.models {
            let (path, source) = shaders::model_answer(model);
            let edited = m.apply(source).ok_or_else(|| MeasureError::Mistake(m.id.to_string()))?;
            wrong.push((m.id, model, format!("{path} with {}", m.id), edited));
        }
    }
    let mut costs: BTreeMap<Coordinates, (Cost, Noise, f32)> = BTreeMap::new();
    let mut cells: BTreeMap<Coordinates, BTreeMap<&str, Cells>> = BTreeMap::new();
    let mut renders = 0;
    for &side in &config.sizes {
        for &factor in &config.tessellations {
            progress(&format!("{side}² × tessellation {factor} ({:.0} s so far)", started.elapsed().as_secs_f64()));
            for (s, (name, scene)) in catalog.iter().enumerate() {
                let frame = frame_at(name, scene, side, factor)?;
                let specialisation = Some(frame.specialisation());
                for model in ShadingModel::ALL {
                    let what = format!("{name} {} at {side}² × {factor}", model.name());
                    let refs: Vec<(Precision, References)> = config
                        .precisions
                        .iter()
                        .map(|&a| Ok((a, references(&frame, model, a, config.repeats, &what)?)))
                        .collect::<Result<_, MeasureError>>()?;
                    let (path, source) = shaders::model_answer(model);
                    for (g, gpu) in gpus.iter().enumerate() {
                        let adapter = &adapters[g];
                        let gpu_error = |e: gpu::GpuError| MeasureError::Gpu {
                            what: what.clone(),
                            adapter: adapter.clone(),
                            reason: e.to_string(),
                        };
                        // The pipeline is built on the first draw; the timed ones find it warm.
                        gpu.render(&frame, source, path, specialisation).map_err(gpu_error)?;
                        let (ours, gpu_seconds) =
                            timed(config.repeats, || gpu.render(&frame, source, path, specialisation))
                                .map_err(gpu_error)?;
                        renders += 1 + config.repeats.max(1);
                        for (a, r) in &refs {
                            let at = Coordinates {
                                side,
                                tessellation_milli: milli(factor),
                                model: model.name().to_string(),
                                precision: *a,
                                adapter: adapter.clone(),
                            };
                            let (error, compare_seconds) = timed(config.repeats, || {
                                Ok::<_, MeasureError>(
                                    nearest_reading(&frame, r, &ours.image, &tolerances[g], true, None, &what)?.error,
                                )
                            })?;
                            let entry = costs.entry(at.clone()).or_insert((
                                Cost::default(),
                                Noise { max_error: Some(0.0), scene: String::new() },
                                tolerances[g].max_abs,
                            ));
                            entry.0.reference += r.seconds.as_secs_f64();
                            entry.0.gpu += gpu_seconds.as_secs_f64();
                            entry.0.compare += compare_seconds.as_secs_f64();
                            let worse = match (entry.1.max_error, error) {
                                (None, _) => false,
                                (Some(_), None) => true,
                                (Some(old), Some(new)) => new > old || entry.1.scene.is_empty(),
                            };
                            if worse {
                                entry.1 = Noise { max_error: error, scene: name.clone() };
                            }
                            cells.entry(at).or_default();
                        }
                        for (id, _, label, edited) in wrong.iter().filter(|w| w.1 == model) {
                            // Unspecialised, as the grader renders a submission: a mistake may break the
                            // contract the skips assume (ignores-light-count reads the decoy slots).
                            let image = gpu.render(&frame, edited, label, None).map_err(gpu_error)?.image;
                            renders += 1;
                            for (a, r) in &refs {
                                let at = Coordinates {
                                    side,
                                    tessellation_milli: milli(factor),
                                    model: model.name().to_string(),
                                    precision: *a,
                                    adapter: adapter.clone(),
                                };
                                let strict = Some(MIN_MARGIN * widest);
                                let judge::Nearest { error: e, evidence, .. } =
                                    nearest_reading(&frame, r, &image, &tolerances[g], false, strict, &what)?;
                                let row = cells
                                    .entry(at)
                                    .or_default()
                                    .entry(id)
                                    .or_insert_with(|| (vec![None; scenes.len()], vec![0; scenes.len()]));
                                row.0[s] = e;
                                row.1[s] = evidence;
                            }
                        }
                    }
                }
            }
        }
    }
    let points =
        costs.into_iter().map(|(at, (cost, noise, tolerance))| Measured { at, cost, noise, tolerance }).collect();
    let matrices = cells
        .into_iter()
        .map(|(at, rows)| Matrix {
            at,
            scenes: scenes.clone(),
            // In the catalog's order of mistakes.
            rows: {
                let mut rows: Vec<Row> = rows
                    .into_iter()
                    .map(|(id, (errors, evidence))| Row { mistake: id.to_string(), errors, evidence })
                    .collect();
                rows.sort_by_key(|r| KNOWN.iter().position(|m| m.id == r.mistake));
                rows
            },
        })
        .collect();
    let catalog_side = catalog.first().map_or(0, |(_, s)| s.width);
    Ok(Sweep {
        config: config.clone(),
        machine,
        scenes,
        adapters,
        widest_tolerance: widest,
        catalog_side,
        points,
        matrices,
        renders,
        seconds: started.elapsed().as_secs_f64(),
    })
}
