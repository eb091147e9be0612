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

/// A pair is named instead of the best single mistake only when its images are at least this much
/// nearer (a fraction of the single's distance): two mistakes have more freedom to fit than one, and
/// a pair whose second mistake changes nothing on the scenes compared is that single mistake.
pub const GAIN: f64 = 0.5;

/// A single mistake's renders on the scenes compared, in the order of the references.
pub struct Single<'a> {
    pub mistake: &'static Mistake,
    pub images: &'a [Image],
}

/// The plausible pairs of `singles` by the estimate of their distance to `submission` (RMS over the
/// scenes, as [`super::distance`] measures), nearest first, at most `n`: `(i, j, estimate)` with
/// `i < j` indices into `singles`. Pairs whose estimate is not finite are left out.
pub fn nearest_estimates(
    singles: &[Single],
    references: &[(&Image, &Mask)],
    submission: &[&Image],
    n: usize,
) -> Vec<(usize, usize, f64)> {
    let mut pairs = Vec::new();
    for i in 0..singles.len() {
        for j in i + 1..singles.len() {
            let (a, b) = (singles[i].images, singles[j].images);
            if a.len() != references.len() || b.len() != references.len() {
                continue;
            }
            let (mut sum, mut count) = (0.0, 0u64);
            for (k, (reference, mask)) in references.iter().enumerate() {
                let (s, c) = estimate_squared(&a[k], &b[k], reference, submission[k], mask);
                sum += s;
                count += c;
            }
            let estimate = if count == 0 { f64::INFINITY } else { (sum / count as f64).sqrt() };
            if estimate.is_finite() {
                pairs.push((i, j, estimate));
            }
        }
    }
    pairs.sort_by(|x, y| x.2.total_cmp(&y.2).then((x.0, x.1).cmp(&(y.0, y.1))));
    pairs.truncate(n);
    pairs
}

/// Sum of squared channel differences between the estimate `a + b − r` and `s`, and the number of
/// channel samples, over the pixels `mask` compares. A NaN or infinity in either mistake's image makes
/// the estimate NaN there (the pair makes it too), which agrees with a NaN of `s` and differs by 1
/// from a number, as [`super::distance::squared`] counts.
fn estimate_squared(a: &Image, b: &Image, r: &Image, s: &Image, mask: &Mask) -> (f64, u64) {
    if [b, r, s].iter().any(|x| x.pixels.len() != a.pixels.len()) {
        return (f64::INFINITY, 1);
    }
    let (mut sum, mut n) = (0.0f64, 0u64);
    for i in 0..a.pixels.len() {
        let (x, y) = ((i as u32) % a.width, (i as u32) / a.width);
        if mask.is_exempt(x, y) {
            continue;
        }
        for c in 0..4 {
            let (u, v, w, t) = (a.pixels[i][c], b.pixels[i][c], r.pixels[i][c], s.pixels[i][c]);
            let both_finite = u.is_finite() && v.is_finite();
            let d = match (both_finite, t.is_finite()) {
                (true, true) => (f64::from(u) + f64::from(v) - f64::from(w) - f64::from(t)).clamp(-4.0, 4.0),
                (false, false) => 0.0,
                _ => 1.0,
            };
            sum += d * d;
        }
        n += 4;
    }
    (sum, n)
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
        let ranked = nearest_estimates(&singles, &[(&r, &mask)], &[&s], 3);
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
        let a = Image::new(1, 1, [f32::NAN, 0.5, 0.5, 1.0]);
        let b = Image::new(1, 1, [0.6, 0.5, 0.5, 1.0]);
        let nan = Image::new(1, 1, [f32::NAN, 0.5, 0.5, 1.0]);
        let mask = Mask::none(1, 1);
        assert_eq!(estimate_squared(&a, &b, &r, &nan, &mask), (0.0, 4));
        assert_eq!(estimate_squared(&a, &b, &r, &r, &mask), (1.0, 4));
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
