//! Two known mistakes at once. Real submissions are often off in two ways (the book's own examples: no
//! ambient *and* no specular; unclamped *and* unnormalized), and then no single mistake's images match.
//! Rendering every pair would cost the square of the candidates, so pairs are ranked first by an
//! estimate that costs arithmetic only — each mistake's change to the correct image, added:
//! `a + b − r` — and only the nearest few are rendered (with both edits made) and measured. The
//! estimate is exact where the two mistakes touch different terms of the colour sum, and a ranking
//! where they do not (two edits of the specular term).

use framebuffer::{Image, Mask};

use crate::mistakes::Mistake;

/// At most this many pairs, the nearest estimates first, are rendered to be measured.
pub const RENDERED: usize = 3;

/// … and only those whose estimate is under this fraction of the best single mistake's distance: the
/// estimate is exact for two mistakes in different terms, so a pair estimated no nearer than the single
/// cannot be twice as near, and a looser bound than [`GAIN`] leaves room for pairs within one term, where
/// the estimate is only a ranking.
pub const WORTH_RENDERING: f64 = 0.9;

/// A pair is named instead of the best single mistake only when its images are at least this much
/// nearer (a fraction of the single's distance): two mistakes have more freedom to fit than one, and
/// a pair whose second mistake changes nothing on the scenes compared is that single mistake.
pub const GAIN: f64 = 0.5;

/// A single mistake's renders on the scenes compared, in the order of the references.
pub struct Single<'a> {
    pub mistake: &'static Mistake,
    pub images: &'a [Image],
}

/// The estimate samples every `STRIDE`-th pixel of every `STRIDE`-th row: it only ranks the pairs (the
/// ones rendered are measured on every pixel), and 1 in 16 pixels of a 256² scene keeps a highlight's
/// few hundred pixels represented while making the ranking of a few hundred pairs cost milliseconds.
pub const STRIDE: u32 = 4;

/// The compared pixels the estimate samples in an image of `width × height` under `mask`.
fn sampled(mask: &Mask, width: u32, height: u32, stride: u32) -> Vec<usize> {
    let mut out = Vec::new();
    for y in (0..height).step_by(stride as usize) {
        for x in (0..width).step_by(stride as usize) {
            if !mask.is_exempt(x, y) {
                out.push((y * width + x) as usize);
            }
        }
    }
    out
}

/// `image − reference` at `pixels`, every channel, NaN where `image` is not finite.
fn deltas(image: &Image, reference: &Image, pixels: &[usize], out: &mut Vec<f32>) {
    for &i in pixels {
        for c in 0..4 {
            let v = image.pixels[i][c];
            out.push(if v.is_finite() { v - reference.pixels[i][c] } else { f32::NAN });
        }
    }
}

/// The plausible pairs of `singles` by the estimate of their distance to `submission` (RMS over the
/// scenes' sampled pixels, counted as [`super::distance::squared`] counts), nearest first, at most
/// `n`: `(i, j, estimate)` with `i < j` indices into `singles`. A NaN in either mistake's image makes
/// the estimate NaN there (the pair makes it too), which agrees with a NaN of the submission and
/// differs by 1 from a number. Singles whose images do not match the scenes in number or size, and
/// pairs whose estimate is not finite, are left out.
pub fn nearest_estimates(
    singles: &[Single],
    references: &[(&Image, &Mask)],
    submission: &[&Image],
    n: usize,
) -> Vec<(usize, usize, f64)> {
    nearest_estimates_sampled(singles, references, submission, n, STRIDE)
}

fn nearest_estimates_sampled(
    singles: &[Single],
    references: &[(&Image, &Mask)],
    submission: &[&Image],
    n: usize,
    stride: u32,
) -> Vec<(usize, usize, f64)> {
    let fits = |image: &Image, reference: &Image| image.pixels.len() == reference.pixels.len();
    if submission.len() != references.len() || submission.iter().zip(references).any(|(s, (r, _))| !fits(s, r)) {
        return Vec::new();
    }
    let pixels: Vec<Vec<usize>> = references.iter().map(|(r, mask)| sampled(mask, r.width, r.height, stride)).collect();
    let mut observed = Vec::new();
    for ((s, (r, _)), p) in submission.iter().zip(references).zip(&pixels) {
        deltas(s, r, p, &mut observed);
    }
    let changes: Vec<Option<Vec<f32>>> = singles
        .iter()
        .map(|single| {
            if single.images.len() != references.len()
                || single.images.iter().zip(references).any(|(a, (r, _))| !fits(a, r))
            {
                return None;
            }
            let mut d = Vec::with_capacity(observed.len());
            for ((a, (r, _)), p) in single.images.iter().zip(references).zip(&pixels) {
                deltas(a, r, p, &mut d);
            }
            Some(d)
        })
        .collect();
    let mut pairs = Vec::new();
    for (i, a) in changes.iter().enumerate() {
        let Some(a) = a else { continue };
        for (j, b) in changes.iter().enumerate().skip(i + 1) {
            let Some(b) = b else { continue };
            let mut sum = 0.0f64;
            for ((&u, &v), &t) in a.iter().zip(b).zip(&observed) {
                let estimate = u + v;
                let d = match (estimate.is_nan(), t.is_nan()) {
                    (false, false) => f64::from(estimate - t).clamp(-4.0, 4.0),
                    (true, true) => 0.0,
                    _ => 1.0,
                };
                sum += d * d;
            }
            let estimate = if observed.is_empty() { f64::INFINITY } else { (sum / observed.len() as f64).sqrt() };
            if estimate.is_finite() {
                pairs.push((i, j, estimate));
            }
        }
    }
    pairs.sort_by(|x, y| x.2.total_cmp(&y.2).then((x.0, x.1).cmp(&(y.0, y.1))));
    pairs.truncate(n);
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mistakes::KNOWN;

    fn known(id: &str) -> &'static Mistake {
        KNOWN.iter().find(|m| m.id == id).unwrap()
    }

    #[test]
    fn the_estimate_adds_each_mistakes_change_and_ranks_the_true_pair_first() {
        // Reference 0.5 everywhere; mistake A adds 0.2 to red, B subtracts 0.1 from green, C adds 0.3 to
        // blue; the submission has A and B.
        let r = Image::new(2, 2, [0.5, 0.5, 0.5, 1.0]);
        let a = Image::new(2, 2, [0.7, 0.5, 0.5, 1.0]);
        let b = Image::new(2, 2, [0.5, 0.4, 0.5, 1.0]);
        let c = Image::new(2, 2, [0.5, 0.5, 0.8, 1.0]);
        let s = Image::new(2, 2, [0.7, 0.4, 0.5, 1.0]);
        let (ma, mb, mc) = (known("ambient-missing"), known("diffuse-unclamped"), known("attenuation-ignored"));
        let (ia, ib, ic) = ([a], [b], [c]);
        let singles = [
            Single { mistake: ma, images: &ia },
            Single { mistake: mb, images: &ib },
            Single { mistake: mc, images: &ic },
        ];
        let mask = Mask::none(2, 2);
        let ranked = nearest_estimates_sampled(&singles, &[(&r, &mask)], &[&s], 3, 1);
        assert_eq!(ranked.len(), 3);
        assert_eq!((ranked[0].0, ranked[0].1), (0, 1));
        assert!(ranked[0].2 < 1e-7, "the true pair's estimate is exact: {}", ranked[0].2);
        // A + C: off by green −0.1 and blue +0.3 on every pixel: sqrt((0.01 + 0.09) / 4).
        let ac = ranked.iter().find(|p| (p.0, p.1) == (0, 2)).unwrap().2;
        assert!((ac - (0.1f64 / 4.0).sqrt()).abs() < 1e-6, "{ac}");
    }

    #[test]
    fn a_nan_in_either_mistake_makes_the_estimate_nan_there() {
        let r = Image::new(1, 1, [0.5, 0.5, 0.5, 1.0]);
        let a = [Image::new(1, 1, [f32::NAN, 0.5, 0.5, 1.0])];
        let b = [Image::new(1, 1, [0.5, 0.5, 0.5, 1.0])];
        let nan = Image::new(1, 1, [f32::NAN, 0.5, 0.5, 1.0]);
        let (ma, mb) = (known("specular-unclamped"), known("ambient-missing"));
        let singles = [Single { mistake: ma, images: &a }, Single { mistake: mb, images: &b }];
        let mask = Mask::none(1, 1);
        let agrees = nearest_estimates_sampled(&singles, &[(&r, &mask)], &[&nan], 1, 1);
        assert_eq!(agrees, vec![(0, 1, 0.0)]);
        // One channel of four differs by 1: sqrt(1 / 4).
        let differs = nearest_estimates_sampled(&singles, &[(&r, &mask)], &[&r], 1, 1);
        assert_eq!(differs, vec![(0, 1, 0.5)]);
    }

    #[test]
    fn the_estimate_samples_every_fourth_pixel_of_every_fourth_row_that_the_mask_compares() {
        let mut mask = Mask::none(8, 8);
        mask.exempt(4, 0, framebuffer::Exemption::Coverage);
        assert_eq!(sampled(&mask, 8, 8, STRIDE), vec![0, 32, 36]);
    }

    #[test]
    fn compatible_edits_combine_and_overlapping_ones_do_not() {
        let (_, answer) = shaders::model_answer_in(scene::ShadingModel::Phong, scene::ReflectionModel::Phong);
        let both = known("ambient-missing").combined_with(known("diffuse-unclamped"), answer).expect("compatible");
        assert_ne!(Some(both.as_str()), known("ambient-missing").apply(answer).as_deref());
        assert!(!both.contains(known("diffuse-unclamped").edits[0].0));
        // The same mistake twice, or two edits of the same text, give no pair.
        assert_eq!(known("ambient-missing").combined_with(known("ambient-missing"), answer), None);
        let overlapping = KNOWN.iter().any(|m| {
            KNOWN.iter().any(|n| {
                m.id != n.id
                    && m.apply(answer).is_some()
                    && n.apply(answer).is_some()
                    && m.combined_with(n, answer).is_none()
            })
        });
        assert!(overlapping, "some pairs of the catalog edit the same text and cannot be made together");
    }
}
