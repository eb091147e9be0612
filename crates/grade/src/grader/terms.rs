//! Where the error of an image no known mistake explains lives: which term of the colour equation is
//! off (a least-squares fit of the submission against the reference's ambient, diffuse and specular
//! images, each rendered alone) and which region (lit side, unlit side, highlight, silhouette).

use framebuffer::Image;
use reference::{Options, Render};
use scene::{Frame, ReflectionModel, ShadingModel};

/// The terms of the colour equation, in the order of the fit.
pub const TERMS: [&str; 3] = ["ambient", "diffuse", "specular"];

/// `frame` with only one term of the colour equation left: the equation is a sum, so the three
/// images add up to the full reference (up to rounding).
fn only(frame: &Frame, term: usize) -> Frame {
    let mut f = frame.clone();
    let u = &mut f.uniforms;
    match term {
        0 => u.lighting.count = 0,
        1 => {
            u.lighting.ambient = [0.0; 3];
            u.material.specular = [0.0; 3];
        }
        _ => {
            u.lighting.ambient = [0.0; 3];
            u.material.diffuse = [0.0; 3];
        }
    }
    f
}

/// The three term images of `frame` under shading method `model` for an assignment in reflection
/// model `reflection`. The specular image is Blinn's lobe for Blinn–Phong and Phong's otherwise:
/// Lambert has no specular term, and the one a Lambert submission shows is most likely the contract's.
pub fn term_renders(frame: &Frame, model: ShadingModel, reflection: ReflectionModel) -> Option<[Render; 3]> {
    let lobe = match reflection {
        ReflectionModel::BlinnPhong => ReflectionModel::BlinnPhong,
        ReflectionModel::Lambert | ReflectionModel::Phong => ReflectionModel::Phong,
    };
    let render = |t| reference::render(&only(frame, t), &Options { reflection: lobe, ..Options::new(model) }).ok();
    Some([render(0)?, render(1)?, render(2)?])
}

/// The fit of one scene: a factor per term (`None` where the term is zero everywhere in the scene)
/// and the RMS residual left.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    pub factors: [Option<f64>; 3],
    pub residual: f64,
}

/// Least squares `submission ≈ Σ f_t · term_t` over the pixels the reference covers and compares, RGB.
pub fn fit(reference: &Render, terms: &[Render; 3], submission: &Image) -> Fit {
    let mut ata = [[0.0f64; 3]; 3];
    let mut atb = [0.0f64; 3];
    let mut samples = Vec::new();
    for (i, p) in submission.pixels.iter().enumerate() {
        let (x, y) = ((i as u32) % submission.width, (i as u32) / submission.width);
        if reference.mask.is_exempt(x, y) || reference.image.pixels[i][3] < 0.5 {
            continue;
        }
        for (c, &value) in p.iter().take(3).enumerate() {
            let b = f64::from(value);
            if !b.is_finite() {
                continue;
            }
            let a = [0, 1, 2].map(|t| f64::from(terms[t].image.pixels[i][c]));
            for r in 0..3 {
                for k in 0..3 {
                    ata[r][k] += a[r] * a[k];
                }
                atb[r] += a[r] * b;
            }
            samples.push((a, b));
        }
    }
    // A term that is zero everywhere cannot be fitted: leave it out.
    let used: Vec<usize> = (0..3).filter(|&t| ata[t][t] > 1e-9).collect();
    let solved = solve(&used, &ata, &atb);
    let mut factors = [None; 3];
    for (k, &t) in used.iter().enumerate() {
        factors[t] = solved.as_ref().map(|s| s[k]);
    }
    let f = factors.map(|v| v.unwrap_or(0.0));
    let residual = if samples.is_empty() {
        0.0
    } else {
        let sum: f64 = samples.iter().map(|(a, b)| (a[0] * f[0] + a[1] * f[1] + a[2] * f[2] - b).powi(2)).sum();
        (sum / samples.len() as f64).sqrt()
    };
    Fit { factors, residual }
}

/// Gaussian elimination on the `used` rows and columns of the normal equations.
fn solve(used: &[usize], ata: &[[f64; 3]; 3], atb: &[f64; 3]) -> Option<Vec<f64>> {
    let n = used.len();
    let mut m: Vec<Vec<f64>> =
        used.iter().map(|&r| used.iter().map(|&c| ata[r][c]).chain([atb[r]]).collect()).collect();
    for col in 0..n {
        let pivot = (col..n).max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))?;
        if m[pivot][col].abs() < 1e-12 {
            return None;
        }
        m.swap(col, pivot);
        for row in 0..n {
            if row != col {
                let k = m[row][col] / m[col][col];
                let pivot_row = m[col].clone();
                for (cell, p) in m[row].iter_mut().zip(&pivot_row).skip(col) {
                    *cell -= k * p;
                }
            }
        }
    }
    Some((0..n).map(|i| m[i][n] / m[i][i]).collect())
}

/// The region of a scene where the squared error (a NaN or infinite pixel counting 1 per channel) of `submission` against `reference` is largest.
pub fn region(reference: &Render, terms: &[Render; 3], submission: &Image) -> &'static str {
    let (w, h) = (reference.image.width, reference.image.height);
    let covered = |x: i64, y: i64| {
        x >= 0 && y >= 0 && x < w as i64 && y < h as i64 && reference.image.get(x as u32, y as u32)[3] >= 0.5
    };
    let luminance = |p: [f32; 4]| f64::from(p[0] + p[1] + p[2]) / 3.0;
    let max_specular = terms[2].image.pixels.iter().map(|p| luminance(*p)).fold(0.0, f64::max);
    let mut energy = [0.0f64; 5]; // lit side, unlit side, highlight, silhouette, non-finite
    for y in 0..h {
        for x in 0..w {
            if reference.mask.is_exempt(x, y) {
                continue;
            }
            let (e, s) = (reference.image.get(x, y), submission.get(x, y));
            let err: f64 = (0..4)
                .map(|c| {
                    let d = f64::from(s[c]) - f64::from(e[c]);
                    if d.is_finite() {
                        d * d
                    } else {
                        1.0
                    }
                })
                .sum();
            let (xi, yi) = (x as i64, y as i64);
            let here = covered(xi, yi);
            let edge = [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| covered(xi + dx, yi + dy) != here);
            let class = if s.iter().any(|v| !v.is_finite()) {
                4
            } else if edge || s[3] >= 0.5 && !here {
                3
            } else if max_specular > 0.0 && luminance(terms[2].image.get(x, y)) > 0.1 * max_specular {
                2
            } else if luminance(terms[1].image.get(x, y)) > 0.0 {
                0
            } else {
                1
            };
            energy[class] += err;
        }
    }
    let best = (0..5).max_by(|&a, &b| energy[a].total_cmp(&energy[b])).unwrap_or(0);
    ["lit-side", "unlit-side", "highlight", "silhouette", "non-finite"][best]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(name: &str) -> Frame {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes").join(format!("{name}.toml"));
        scene::Scene::load(path).unwrap().frame().unwrap()
    }

    #[test]
    fn the_terms_add_up_to_the_reference_and_the_fit_recovers_a_scaled_term() {
        let frame = scene("low-shininess");
        let full = reference::render(&frame, &Options::new(ShadingModel::Phong)).unwrap();
        let terms = term_renders(&frame, ShadingModel::Phong, ReflectionModel::Phong).unwrap();
        let f = fit(&full, &terms, &full.image);
        for t in f.factors {
            assert!((t.unwrap() - 1.0).abs() < 1e-4, "{f:?}");
        }
        assert!(f.residual < 1e-5, "{f:?}");
        // The submission with its specular term doubled.
        let mut doubled = full.image.clone();
        for (p, s) in doubled.pixels.iter_mut().zip(&terms[2].image.pixels) {
            for (v, add) in p.iter_mut().zip(s).take(3) {
                *v += add;
            }
        }
        let f = fit(&full, &terms, &doubled);
        assert!((f.factors[2].unwrap() - 2.0).abs() < 1e-3, "{f:?}");
        assert!((f.factors[1].unwrap() - 1.0).abs() < 1e-3, "{f:?}");
        assert_eq!(region(&full, &terms, &doubled), "highlight");
    }
}
