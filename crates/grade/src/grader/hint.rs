//! "Which mistake does this image show?": a failing submission's images held to the images of every
//! known mistake that could explain them (the project's model answer with the mistake made, rendered on
//! the same GPU) and to the other shading model's reference; the nearest wins if it is near enough.
//! Otherwise the term fit and the region say where the error lives.

use framebuffer::Image;
use gpu::Gpu;
use reference::Render;
use scene::{ReflectionModel, ShadingModel};

use super::distance::{rms, squared};
use super::pairs;
use super::scenes::{GradeScene, References};
use super::terms::{fit, region, term_renders, TERMS};
use crate::mistakes::{Mistake, KNOWN};
use crate::{Lang, Localizer, Text};
use outcome::message::{sci, Message};
use outcome::{Diagnosis, Hint, SceneResult};

/// What the diagnosis looks at.
pub struct HintInput<'a> {
    pub scenes: &'a [GradeScene],
    /// The submission's image of each scene.
    pub images: &'a [Image],
    /// The judged results, one per scene.
    pub results: &'a [SceneResult],
    /// The model judged …
    pub model: ShadingModel,
    /// … and the model asked for.
    pub expect: Option<ShadingModel>,
    pub lang: Lang,
    /// Where the known mistakes' renders are kept across a batch (`None`: not kept).
    pub cache: Option<&'a std::path::Path>,
}

/// At most this many failing scenes are compared with the candidates.
const MAX_HINT_SCENES: usize = 3;

/// A match within this fraction of the distance to the correct images is `sure` …
const SURE: f64 = 0.05;
/// … and within this one, `likely`; beyond it, no candidate is named.
const LIKELY: f64 = 0.4;

struct Candidate {
    id: String,
    diagnosis: Diagnosis,
    name: Message,
    advice: Message,
    distance: f64,
    /// A pair's: the singles whose renders are a member's own (a single mistake's are found from its
    /// renders when it is the best).
    equivalent: Vec<(String, Message)>,
}

/// Whether `mistake` could be what the submission shows: it must be one that can be made in the
/// assignment's reflection model, and a scene the catalog built to expose it that the submission passes
/// rules it out, without rendering anything.
fn plausible(mistake: &Mistake, input: &HintInput, reflection: ReflectionModel) -> bool {
    mistake.applies_in(input.model, reflection)
        && mistake
            .exposed_by_in(reflection)
            .iter()
            .all(|scene| input.results.iter().find(|r| r.scene == *scene).is_none_or(|r| !r.status.passed()))
}

/// Whether f32 rounding explains a failing scene: it is ill-conditioned, and its largest error is
/// within the conditioning estimate (a mistake there shows as an error beyond what rounding can do).
/// On such a scene most mistakes render the very same images as the correct shader, so a match with
/// them says nothing.
fn rounding_explains(result: &SceneResult) -> bool {
    match (&result.ill_conditioned, result.max_error, &result.non_finite) {
        (Some(ill), Some(error), None) => f64::from(error) <= ill.estimated_error,
        _ => false,
    }
}

/// The cache entry of the render of known mistake (or pair) `id`, whose shader is `source`, on scene
/// `scene` (frame hash `frame_hash`) with `model` in `reflection`, on `adapter`: what the hint reads
/// and `cache warm` writes.
#[allow(clippy::too_many_arguments)]
pub(crate) fn mistake_entry(
    dir: &std::path::Path,
    adapter: &str,
    source: &str,
    frame_hash: &str,
    id: &str,
    scene: &str,
    model: ShadingModel,
    reflection: ReflectionModel,
) -> std::path::PathBuf {
    let name = format!("{id}.{scene}.{}.{reflection}", model.name());
    super::cache::path(dir, adapter, source, frame_hash, &name)
}

/// The renders of each of `mistakes` on the `scenes` failing scenes that `load(source, id, scene)`
/// finds (`None` for a mistake one of whose renders it lacks), read on every core at once.
#[allow(clippy::type_complexity)]
fn kept_renders(
    mistakes: &[(&'static Mistake, String)],
    scenes: usize,
    load: &(dyn Fn(&str, &str, usize) -> Option<Image> + Sync),
) -> Vec<Option<Vec<Image>>> {
    let one = |(m, source): &(&Mistake, String)| (0..scenes).map(|k| load(source, m.id, k)).collect::<Option<Vec<_>>>();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(mistakes.len()).max(1);
    let mut found: Vec<Option<Vec<Image>>> = vec![None; mistakes.len()];
    std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|t| {
                let one = &one;
                s.spawn(move || {
                    (t..mistakes.len()).step_by(threads).map(|i| (i, one(&mistakes[i]))).collect::<Vec<_>>()
                })
            })
            .collect();
        for w in workers {
            // A reader that stopped leaves its mistakes to be rendered.
            for (i, images) in w.join().unwrap_or_default() {
                found[i] = images;
            }
        }
    });
    found
}

/// The label of a known mistake's pipeline (only for wgpu's messages).
pub(crate) fn mistake_label(answer_path: &str, id: &str) -> String {
    format!("{answer_path} with {id}")
}

/// The diagnosis of the failing scenes of `input`; `None` if every scene passed.
pub fn diagnose(
    input: &HintInput,
    references: &mut References,
    gpu: &Gpu,
    tolerance: &compare::Tolerance,
) -> Option<Hint> {
    let mut failing: Vec<usize> = (0..input.results.len()).filter(|&i| !input.results[i].status.passed()).collect();
    if failing.is_empty() {
        return None;
    }
    if failing.iter().all(|&i| rounding_explains(&input.results[i])) {
        let lang = input.lang;
        return Some(Hint {
            diagnosis: Diagnosis::Rounding,
            distance: 0.0,
            reference_distance: 0.0,
            confidence: "sure".into(),
            scenes: failing.iter().map(|&i| input.scenes[i].name.clone()).collect(),
            region: None,
            name: Text::new(Message::new("hint-rounding"), lang),
            advice: Text::new(Message::new("hint-rounding-advice"), lang),
            runners_up: Vec::new(),
            equivalent: Vec::new(),
        });
    }
    // Every candidate is rendered on every scene compared, so bound them: the worst failures, in
    // catalog order (a deterministic choice).
    let error = |i: usize| input.results[i].max_error.unwrap_or(f32::INFINITY);
    failing.sort_by(|&a, &b| error(b).total_cmp(&error(a)).then(a.cmp(&b)));
    failing.truncate(MAX_HINT_SCENES);
    failing.sort_unstable();
    let scenes: Vec<String> = failing.iter().map(|&i| input.scenes[i].name.clone()).collect();
    let mut to_reference = Vec::new();
    for &i in &failing {
        let r = references.get(input.scenes, i, input.model).ok()?;
        to_reference.push(squared(&r.image, &input.images[i], &r.mask));
    }
    let reference_distance = rms(to_reference);

    let mut candidates = Vec::new();
    let other = ShadingModel::ALL.into_iter().find(|m| *m != input.model);
    if let (Some(other), Some(expected)) = (other, input.expect) {
        let mut parts = Vec::new();
        for &i in &failing {
            let r = references.get(input.scenes, i, other).ok()?;
            parts.push(squared(&r.image, &input.images[i], &r.mask));
        }
        candidates.push(Candidate {
            id: format!("{}-for-{}", other.name(), expected.name()),
            diagnosis: Diagnosis::WrongModel { submitted: other.name().into(), expected: expected.name().into() },
            name: Message::new("hint-wrong-model").arg("submitted", other.name()).arg("expected", expected.name()),
            advice: Message::new("hint-wrong-model-advice").arg("expected", expected.name()),
            distance: rms(parts),
            equivalent: Vec::new(),
        });
    }
    let noise = f64::from(tolerance.max_abs);
    let is_sure = |d: f64| d <= (SURE * reference_distance).max(2.0 * noise);
    let analysis = analyse_terms(input, references, &failing);
    if analysis.unfinished(is_sure) {
        let lang = input.lang;
        let model = input.expect.unwrap_or(input.model).name();
        return Some(Hint {
            diagnosis: Diagnosis::Unfinished,
            distance: analysis.residual,
            reference_distance,
            confidence: "sure".into(),
            scenes,
            region: None,
            name: Text::new(Message::new("hint-unfinished"), lang),
            advice: Text::new(Message::new("hint-unfinished-advice").arg("model", model), lang),
            runners_up: Vec::new(),
            equivalent: Vec::new(),
        });
    }
    let reflection = references.reflection();
    let (answer_path, answer) = shaders::model_answer_in(input.model, reflection);
    let settled = candidates.iter().any(|c| is_sure(c.distance));
    // The scenes' frame hashes name the cached renders: computed once, not per candidate.
    let frame_hashes: Vec<String> = match input.cache {
        Some(_) => failing.iter().map(|&i| input.scenes[i].frame.content_hash()).collect(),
        None => Vec::new(),
    };
    let adapter = gpu.adapter().to_string();
    // The known mistake (or pair, `id` joined by `+`) `source` makes, rendered on the failing scenes:
    // cached across a batch; `None` if a scene does not render.
    let entry = |source: &str, id: &str, k: usize| {
        let scene = &input.scenes[failing[k]].name;
        input
            .cache
            .map(|dir| mistake_entry(dir, &adapter, source, &frame_hashes[k], id, scene, input.model, reflection))
    };
    let render_failing = |source: &str, id: &str| -> Option<Vec<Image>> {
        let label = mistake_label(answer_path, id);
        let mut images = Vec::with_capacity(failing.len());
        for (k, &i) in failing.iter().enumerate() {
            let s = &input.scenes[i];
            let cached = entry(source, id, k);
            let image = match cached.as_deref().and_then(super::cache::load) {
                Some(image) => image,
                None => {
                    // Unspecialised, as a student's shader is: a mistake may live in a term the scene skips.
                    let render = gpu.render(&s.frame, source, &label, None).ok()?;
                    if let Some(path) = &cached {
                        super::cache::store(path, &render.image);
                    }
                    render.image
                }
            };
            images.push(image);
        }
        Some(images)
    };
    // The failing scenes' references were rendered above, for `reference_distance`.
    let expected: Vec<&Render> = failing.iter().filter_map(|&i| references.rendered(i, input.model)).collect();
    if expected.len() != failing.len() {
        return None;
    }
    let distance_to = |images: &[Image]| -> f64 {
        rms(images
            .iter()
            .zip(&expected)
            .zip(&failing)
            .map(|((image, r), &i)| squared(image, &input.images[i], &r.mask)))
    };
    let mut singles: Vec<(&'static Mistake, Vec<Image>)> = Vec::new();
    let plausible: Vec<(&'static Mistake, String)> = KNOWN
        .iter()
        .filter(|m| !settled && plausible(m, input, reflection))
        .filter_map(|m| Some((m, m.apply(answer)?)))
        .collect();
    // What the cache holds is read on every core at once (a read is decompression, ~1 ms); the GPU
    // renders the rest, one after the other, below.
    let kept = match input.cache {
        Some(_) => kept_renders(&plausible, failing.len(), &|source, id, k| super::cache::load(&entry(source, id, k)?)),
        None => vec![None; plausible.len()],
    };
    for ((mistake, source), kept) in plausible.iter().zip(kept) {
        let t = std::time::Instant::now();
        let Some(images) = kept.or_else(|| render_failing(source, mistake.id)) else { continue };
        let distance = distance_to(&images);
        super::job::trace(&format!("hint candidate {} ({} scenes)", mistake.id, images.len()), t);
        candidates.push(Candidate {
            id: mistake.id.to_string(),
            diagnosis: Diagnosis::Mistake { id: mistake.id.to_string() },
            name: Message::new(mistake.name_id()),
            advice: Message::new(mistake.hint_id()),
            distance,
            equivalent: Vec::new(),
        });
        singles.push((mistake, images));
    }
    candidates.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    // The other singles whose renders are those of single `id` (the same function of the inputs,
    // written otherwise), whether or not they match the submission.
    let same_renders = |id: &str| -> Vec<&'static Mistake> {
        let Some((_, images)) = singles.iter().find(|(m, _)| m.id == id) else { return Vec::new() };
        singles
            .iter()
            .filter(|(m, other)| {
                m.id != id
                    && rms(images.iter().zip(other).zip(&expected).map(|((x, y), r)| squared(x, y, &r.mask)))
                        <= 2.0 * noise
            })
            .map(|(m, _)| *m)
            .collect()
    };
    // No single mistake is at the noise floor: two of them together may be.
    if let Some(best) = candidates.first().filter(|c| !is_sure(c.distance)) {
        let best_single = best.distance;
        let t = std::time::Instant::now();
        let list: Vec<pairs::Single> = singles.iter().map(|(m, images)| pairs::Single { mistake: m, images }).collect();
        let refs: Vec<(&Image, &framebuffer::Mask)> = expected.iter().map(|r| (&r.image, &r.mask)).collect();
        let submitted: Vec<&Image> = failing.iter().map(|&i| &input.images[i]).collect();
        let mut nearest: Option<(usize, usize, f64)> = None;
        let promising = pairs::nearest_estimates(&list, &refs, &submitted, pairs::RENDERED)
            .into_iter()
            .filter(|&(_, _, estimate)| estimate < pairs::WORTH_RENDERING * best_single);
        for (i, j, _) in promising {
            let (a, b) = (list[i].mistake, list[j].mistake);
            let Some(source) = a.combined_with(b, answer) else { continue };
            let Some(images) = render_failing(&source, &format!("{}+{}", a.id, b.id)) else { continue };
            let distance = distance_to(&images);
            if nearest.is_none_or(|n| distance < n.2) {
                nearest = Some((i, j, distance));
            }
        }
        super::job::trace("hint pairs", t);
        if let Some((i, j, distance)) = nearest.filter(|p| is_sure(p.2) || p.2 <= pairs::GAIN * best_single) {
            // Each member's equivalents: the other singles whose renders are the member's own.
            let (a, b) = (list[i].mistake, list[j].mistake);
            let same_as = |m: &Mistake| -> Vec<&'static Mistake> {
                same_renders(m.id).into_iter().filter(|o| o.id != a.id && o.id != b.id).collect()
            };
            let members = [(a, same_as(a)), (b, same_as(b))];
            candidates.insert(0, pair_candidate(&members, distance, input.lang));
        }
    }
    let runners_up: Vec<(String, f64)> =
        candidates.iter().skip(1).take(3).map(|c| (c.id.clone(), c.distance)).collect();
    // Candidates whose images are the best's own: for a known mistake, the singles whose renders are
    // its renders; for a pair, each member's, found above.
    let equivalent: Vec<(String, Message)> = match candidates.first() {
        Some(best) if matches!(best.diagnosis, Diagnosis::Mistakes { .. }) => best.equivalent.clone(),
        Some(Candidate { diagnosis: Diagnosis::Mistake { id }, .. }) => {
            same_renders(id).into_iter().map(|m| (m.id.to_string(), Message::new(m.name_id()))).collect()
        }
        Some(best) if is_sure(best.distance) => candidates
            .iter()
            .skip(1)
            .filter(|c| c.distance <= best.distance + 2.0 * noise && is_sure(c.distance))
            .map(|c| (c.id.clone(), c.name.clone()))
            .collect(),
        _ => Vec::new(),
    };
    if let Some(best) = candidates.into_iter().next() {
        let sure = is_sure(best.distance);
        // A known mistake that only looks most like the images is never named when one term, scaled,
        // explains them better (a Lambert shader graded in the Phong model is its specular term × 0,
        // not a reflection vector of the wrong sign).
        let terms_explain_better =
            !sure && analysis.explanation(reference_distance).is_some() && analysis.residual < best.distance;
        if !terms_explain_better && (sure || best.distance <= LIKELY * reference_distance) {
            let lang = input.lang;
            let mut name = Localizer::get(lang).render(&best.name);
            // A pair's name already says each member's equivalents.
            let spelled_out =
                if matches!(best.diagnosis, Diagnosis::Mistakes { .. }) { &[][..] } else { &equivalent[..] };
            for (_, other) in spelled_out {
                let either = Message::new("hint-or-equally").arg("other", Localizer::get(lang).render(other));
                name = format!("{name}{}", Localizer::get(lang).render(&either));
            }
            let id = match (&best.diagnosis, sure) {
                (Diagnosis::Mistakes { .. }, true) => "hint-mistakes",
                (Diagnosis::Mistakes { .. }, false) => "hint-mistakes-likely",
                (_, true) => "hint-mistake",
                (_, false) => "hint-mistake-likely",
            };
            let headline = Message::new(id)
                .arg("name", name)
                .arg("distance", sci(best.distance))
                .arg("reference", sci(reference_distance));
            let (name, advice) = match &best.diagnosis {
                Diagnosis::WrongModel { .. } => (best.name, best.advice),
                _ => (headline, best.advice),
            };
            return Some(Hint {
                diagnosis: best.diagnosis,
                distance: best.distance,
                reference_distance,
                confidence: if sure { "sure" } else { "likely" }.into(),
                scenes,
                region: None,
                name: Text::new(name, lang),
                advice: Text::new(advice, lang),
                runners_up,
                equivalent: equivalent.into_iter().map(|(id, _)| id).collect(),
            });
        }
    }
    Some(explain_by_terms(input, &analysis, scenes, reference_distance, runners_up))
}

/// Two known mistakes together as a candidate: its name and advice are both mistakes', in `lang`;
/// each member comes with the known mistakes whose images are its own on the scenes compared, which
/// its name mentions.
fn pair_candidate(members: &[(&'static Mistake, Vec<&'static Mistake>); 2], distance: f64, lang: Lang) -> Candidate {
    let render = |message: &Message| Localizer::get(lang).render(message);
    let named = |(mistake, same): &(&'static Mistake, Vec<&'static Mistake>)| {
        let mut name = render(&Message::new(mistake.name_id()));
        for other in same {
            name.push_str(&render(
                &Message::new("hint-or-equally").arg("other", render(&Message::new(other.name_id()))),
            ));
        }
        name
    };
    let [(first, _), (second, _)] = members;
    Candidate {
        id: format!("{}+{}", first.id, second.id),
        diagnosis: Diagnosis::Mistakes { ids: vec![first.id.to_string(), second.id.to_string()] },
        name: Message::new("hint-two-mistakes").arg("first", named(&members[0])).arg("second", named(&members[1])),
        advice: Message::new("hint-two-mistakes-advice")
            .arg("first", render(&Message::new(first.hint_id())))
            .arg("second", render(&Message::new(second.hint_id()))),
        distance,
        equivalent: members
            .iter()
            .flat_map(|(_, same)| same.iter().map(|m| (m.id.to_string(), Message::new(m.name_id()))))
            .collect(),
    }
}

/// What the term fit says of the failing scenes: each term's median factor, the worst residual, and
/// the region where most of the error is.
struct TermAnalysis {
    /// The assignment's reflection model, which says what each factor is in a correct image.
    reflection: ReflectionModel,
    medians: Vec<Option<f64>>,
    residual: f64,
    region: &'static str,
}

fn analyse_terms(input: &HintInput, references: &mut References, failing: &[usize]) -> TermAnalysis {
    let mut factors: [Vec<f64>; 3] = Default::default();
    let mut residuals = Vec::new();
    let mut regions: Vec<&'static str> = Vec::new();
    for &i in failing {
        let s = &input.scenes[i];
        let (Some(terms), Ok(full)) = (
            term_renders(&s.frame, input.model, references.reflection()),
            references.get(input.scenes, i, input.model),
        ) else {
            continue;
        };
        let f = fit(full, &terms, &input.images[i]);
        for (list, factor) in factors.iter_mut().zip(f.factors) {
            list.extend(factor);
        }
        residuals.push(f.residual);
        regions.push(region(full, &terms, &input.images[i]));
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied()
    };
    TermAnalysis {
        reflection: references.reflection(),
        medians: factors.iter_mut().map(median).collect(),
        residual: residuals.iter().copied().fold(0.0, f64::max),
        region: most_common(&regions).unwrap_or("lit-side"),
    }
}

impl TermAnalysis {
    /// Each term's factor in a correct image: 1, except the specular term's 0 in a model without one.
    fn expected(&self) -> [f64; 3] {
        [1.0, 1.0, if self.reflection.has_specular() { 1.0 } else { 0.0 }]
    }

    /// The term furthest from its factor in a correct image, with its factor, if one is off by more than
    /// 0.05.
    fn off_term(&self) -> Option<(usize, f64)> {
        let expected = self.expected();
        let off = |t: usize, f: f64| (f - expected[t]).abs();
        (0..3)
            .filter_map(|t| self.medians[t].map(|f| (t, f)))
            .filter(|&(t, f)| off(t, f) > 0.05)
            .max_by(|a, b| off(a.0, a.1).total_cmp(&off(b.0, b.1)))
    }

    /// The term that explains the images (the one furthest off, with its factor), if the fit's
    /// residual is close enough for a `likely` hint.
    fn explanation(&self, reference_distance: f64) -> Option<(usize, f64)> {
        self.off_term().filter(|_| self.residual <= LIKELY * reference_distance)
    }

    /// Only the ambient term is there (what the templates render): the lights are not computed yet.
    fn unfinished(&self, sure: impl Fn(f64) -> bool) -> bool {
        let absent = |f: Option<f64>| f.is_none_or(|f| f.abs() < 0.05);
        self.medians[1].is_some() && absent(self.medians[1]) && absent(self.medians[2]) && sure(self.residual)
    }
}

/// No candidate explains the images: the term fit, else the region.
fn explain_by_terms(
    input: &HintInput,
    analysis: &TermAnalysis,
    scenes: Vec<String>,
    reference_distance: f64,
    runners_up: Vec<(String, f64)>,
) -> Hint {
    let (residual, expected) = (analysis.residual, analysis.expected());
    let region = analysis.region;
    let lang = input.lang;
    match analysis.explanation(reference_distance) {
        Some((t, factor)) => Hint {
            diagnosis: Diagnosis::Term { term: TERMS[t].into(), factor },
            distance: residual,
            reference_distance,
            confidence: "likely".into(),
            scenes,
            region: Some(region.into()),
            // A term the assignment's model does not have is there, rather than scaled.
            // A term the assignment's model has is missing (factor about 0), or scaled.
            name: Text::new(
                Message::new(match (expected[t], factor.abs() < 0.05) {
                    (0.0, _) => "hint-term-extra",
                    (_, true) => "hint-term-missing",
                    _ => "hint-term",
                })
                .arg("term", TERMS[t])
                .arg("factor", format!("{factor:.2}"))
                .arg("reflection", analysis.reflection.name()),
                lang,
            ),
            advice: Text::new(
                Message::new(if expected[t] == 0.0 { "hint-term-extra-advice" } else { "hint-term-advice" })
                    .arg("term", TERMS[t])
                    .arg("reflection", analysis.reflection.name()),
                lang,
            ),
            runners_up,
            equivalent: Vec::new(),
        },
        _ => {
            let where_ = Localizer::get(lang).render(&Message::new(format!("region-{region}")));
            let first = scenes.first().cloned().unwrap_or_default();
            Hint {
                diagnosis: Diagnosis::Unexplained,
                distance: reference_distance,
                reference_distance,
                confidence: "weak".into(),
                scenes,
                region: Some(region.into()),
                name: Text::new(Message::new("hint-unexplained").arg("region", where_).arg("region-id", region), lang),
                advice: Text::new(Message::new("hint-unexplained-advice").arg("scene", first), lang),
                runners_up,
                equivalent: Vec::new(),
            }
        }
    }
}

fn most_common(items: &[&'static str]) -> Option<&'static str> {
    let mut best: Option<(&'static str, usize)> = None;
    for &i in items {
        let n = items.iter().filter(|&&j| j == i).count();
        if best.is_none_or(|(_, m)| n > m) {
            best = Some((i, n));
        }
    }
    best.map(|(i, _)| i)
}
