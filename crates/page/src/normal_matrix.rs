//! The normal matrix a page uploads at each draw, held to K = (M⁻¹)ᵀ of the model-view matrix it
//! uploads at the same draw (3×3 part; WebGL's matrices are column-major).

use glam::{DMat3, DVec3};
use outcome::Message;
use serde::{Deserialize, Serialize};

/// The largest relative difference max|N − K| / max|K| that passes. A page computes K in JavaScript's
/// f64 and stores it in a `Float32Array` (glMatrix rounds to f32 after every operation): each entry is
/// then within a few f32 ulps (~1e-7 relative) of K, times the inverse's condition number; 1e-4 leaves
/// a factor of ~100 for a model-view matrix as ill-conditioned as the catalog's non-uniform scales,
/// while each mistake below is wrong by 10 % or more on any matrix that is not a pure rotation.
pub const NORMAL_MATRIX_TOLERANCE: f64 = 1e-4;

/// The uniforms of one draw call: the model-view matrix and the normal matrix, as uploaded
/// (column-major; the normal matrix a `mat3` of 9 entries or a `mat4` of 16, whose 3×3 part counts).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Draw {
    /// The model-view matrix M (`mat4`, 16 entries).
    pub model_view: Vec<f32>,
    /// The normal matrix N the page set (9 or 16 entries).
    pub normal: Vec<f32>,
}

/// What a wrong normal matrix is, when it is one of the usual mistakes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum NormalMatrixMistake {
    /// N = M: the model-view matrix itself.
    ModelView,
    /// N = M⁻¹: inverted but not transposed.
    InverseNotTransposed,
    /// N = Mᵀ: transposed but not inverted.
    TransposeOnly,
    /// N = I: never set, or set to the identity.
    Identity,
    /// N = (M⁻¹)ᵀ of an earlier draw's M: computed once and not updated after M changed.
    Stale {
        /// The draw (0-based) whose K it is.
        draw: usize,
    },
    /// N the same as at an earlier draw whose M was another: set once (from an M never drawn with,
    /// the initial one) and never updated.
    Unchanged {
        /// The earliest draw (0-based) with the same N.
        draw: usize,
    },
    /// None of these: a normal matrix computed some other wrong way.
    Other,
}

impl NormalMatrixMistake {
    /// The Fluent id of its hint (`page-normal-matrix-<kind>`).
    pub fn message(self) -> Message {
        match self {
            NormalMatrixMistake::ModelView => Message::new("page-normal-matrix-modelview"),
            NormalMatrixMistake::InverseNotTransposed => Message::new("page-normal-matrix-inverse"),
            NormalMatrixMistake::TransposeOnly => Message::new("page-normal-matrix-transpose"),
            NormalMatrixMistake::Identity => Message::new("page-normal-matrix-identity"),
            NormalMatrixMistake::Stale { draw } => Message::new("page-normal-matrix-stale").arg("draw", draw + 1),
            NormalMatrixMistake::Unchanged { draw } => {
                Message::new("page-normal-matrix-unchanged").arg("draw", draw + 1)
            }
            NormalMatrixMistake::Other => Message::new("page-normal-matrix-other"),
        }
    }
}

/// One draw's normal matrix judged.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalMatrixCheck {
    /// The draw (0-based).
    pub draw: usize,
    /// Within [`NORMAL_MATRIX_TOLERANCE`] of K.
    pub passed: bool,
    /// max|N − K| / max|K| (∞ where K does not exist).
    pub error: f64,
    /// K = (M⁻¹)ᵀ's 3×3, by rows (`None`: M is singular and has no normal matrix).
    pub expected: Option<[[f64; 3]; 3]>,
    /// N's 3×3, by rows.
    pub found: [[f64; 3]; 3],
    /// The usual mistake N is, when the draw failed.
    pub mistake: Option<NormalMatrixMistake>,
    /// The verdict for the student: `page-normal-matrix-pass`, `-fail` (with the error), `-singular`,
    /// `-shape` (a uniform of the wrong size).
    pub message: Message,
}

/// The 3×3 part of a column-major `mat3` (9 entries) or `mat4` (16), or `None` for another size.
fn upper_left(m: &[f32]) -> Option<DMat3> {
    let stride = match m.len() {
        9 => 3,
        16 => 4,
        _ => return None,
    };
    let col =
        |c: usize| DVec3::new(f64::from(m[c * stride]), f64::from(m[c * stride + 1]), f64::from(m[c * stride + 2]));
    Some(DMat3::from_cols(col(0), col(1), col(2)))
}

fn rows(m: DMat3) -> [[f64; 3]; 3] {
    let t = m.transpose();
    [t.x_axis.to_array(), t.y_axis.to_array(), t.z_axis.to_array()]
}

/// max|a − b| / max|b|: how far `a` is from `b`, relative to `b`'s size.
fn relative(a: DMat3, b: DMat3) -> f64 {
    let (a, b) = (a.to_cols_array(), b.to_cols_array());
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let diff = a.iter().zip(&b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    if scale > 0.0 && diff.is_finite() {
        diff / scale
    } else {
        f64::INFINITY
    }
}

/// Every draw's normal matrix held to K = (M⁻¹)ᵀ of its model-view matrix (`lighting::normal_matrix`,
/// in f64), and, where it fails, matched against the usual mistakes: M, M⁻¹, Mᵀ, I, and an earlier
/// draw's K (a K never updated after M changed). A mistake that coincides with K — M itself when M is
/// a pure rotation — is no mistake for that draw: it passes.
pub fn check_normal_matrices(draws: &[Draw]) -> Vec<NormalMatrixCheck> {
    let models: Vec<Option<DMat3>> =
        draws.iter().map(|d| upper_left(&d.model_view).filter(|_| d.model_view.len() == 16)).collect();
    let normals: Vec<Option<DMat3>> = models.iter().map(|m| m.and_then(|m| lighting::normal_matrix(m).ok())).collect();
    let uploaded: Vec<Option<DMat3>> = draws.iter().map(|d| upper_left(&d.normal)).collect();
    draws
        .iter()
        .enumerate()
        .map(|(k, draw)| {
            let (Some(m), Some(n)) = (models[k], upper_left(&draw.normal)) else {
                return NormalMatrixCheck {
                    draw: k,
                    passed: false,
                    error: f64::INFINITY,
                    expected: None,
                    found: [[0.0; 3]; 3],
                    mistake: None,
                    message: Message::new("page-normal-matrix-shape")
                        .arg("draw", k + 1)
                        .arg("model_view", draw.model_view.len())
                        .arg("normal", draw.normal.len()),
                };
            };
            let Some(expected) = normals[k] else {
                return NormalMatrixCheck {
                    draw: k,
                    passed: false,
                    error: f64::INFINITY,
                    expected: None,
                    found: rows(n),
                    mistake: None,
                    message: Message::new("page-normal-matrix-singular").arg("draw", k + 1),
                };
            };
            let error = relative(n, expected);
            let passed = error <= NORMAL_MATRIX_TOLERANCE;
            let near = |candidate: DMat3| relative(n, candidate) <= NORMAL_MATRIX_TOLERANCE;
            let mistake = (!passed).then(|| {
                let earlier = (0..k).rev().find(|&j| {
                    normals[j].is_some_and(|kj| relative(kj, expected) > NORMAL_MATRIX_TOLERANCE && near(kj))
                });
                if near(m) {
                    NormalMatrixMistake::ModelView
                } else if near(expected.transpose()) {
                    NormalMatrixMistake::InverseNotTransposed
                } else if near(m.transpose()) {
                    NormalMatrixMistake::TransposeOnly
                } else if near(DMat3::IDENTITY) {
                    NormalMatrixMistake::Identity
                } else if let Some(j) = earlier {
                    NormalMatrixMistake::Stale { draw: j }
                } else if let Some(j) = (0..k).find(|&j| {
                    uploaded[j].is_some_and(near)
                        && models[j].is_some_and(|mj| relative(mj, m) > NORMAL_MATRIX_TOLERANCE)
                }) {
                    NormalMatrixMistake::Unchanged { draw: j }
                } else {
                    NormalMatrixMistake::Other
                }
            });
            let message = if passed {
                Message::new("page-normal-matrix-pass").arg("draw", k + 1)
            } else {
                Message::new("page-normal-matrix-fail").arg("draw", k + 1).arg("error", outcome::sci(error))
            };
            NormalMatrixCheck {
                draw: k,
                passed,
                error,
                expected: Some(rows(expected)),
                found: rows(n),
                mistake,
                message,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Mat3, Mat4, Quat, Vec3};

    /// A model-view matrix as the catalog's non-uniform-scale scene has it: scale, rotate, translate.
    fn model_view(angle: f32, scale: Vec3) -> Mat4 {
        Mat4::from_scale_rotation_translation(scale, Quat::from_rotation_y(angle), Vec3::new(0.0, 0.0, -5.0))
    }

    fn draw(m: Mat4, n: Mat3) -> Draw {
        Draw { model_view: m.to_cols_array().to_vec(), normal: n.to_cols_array().to_vec() }
    }

    fn k_of(m: Mat4) -> Mat3 {
        Mat3::from_mat4(m).inverse().transpose()
    }

    #[test]
    fn the_lectures_normal_matrix_passes_as_a_mat3_or_a_mat4() {
        let m = model_view(0.5, Vec3::new(2.0, 0.5, 1.0));
        let k = k_of(m);
        let checks = check_normal_matrices(&[
            draw(m, k),
            Draw { model_view: m.to_cols_array().to_vec(), normal: Mat4::from_mat3(k).to_cols_array().to_vec() },
        ]);
        assert!(checks.iter().all(|c| c.passed), "{checks:?}");
        assert!(checks[0].error < 1e-6, "f32 K against f64 K: {}", checks[0].error);
        assert_eq!(checks[0].message.id, "page-normal-matrix-pass");
    }

    #[test]
    fn each_usual_mistake_is_named() {
        let m = model_view(0.5, Vec3::new(2.0, 0.5, 1.0));
        let m3 = Mat3::from_mat4(m);
        let cases = [
            (m3, NormalMatrixMistake::ModelView),
            (m3.inverse(), NormalMatrixMistake::InverseNotTransposed),
            (m3.transpose(), NormalMatrixMistake::TransposeOnly),
            (Mat3::IDENTITY, NormalMatrixMistake::Identity),
            (Mat3::from_diagonal(Vec3::new(1.0, 3.0, 1.0)), NormalMatrixMistake::Other),
        ];
        for (n, mistake) in cases {
            let check = &check_normal_matrices(&[draw(m, n)])[0];
            assert!(!check.passed && check.error > 0.1, "{mistake:?}: {check:?}");
            assert_eq!(check.mistake, Some(mistake));
            assert_eq!(check.message.id, "page-normal-matrix-fail");
        }
    }

    #[test]
    fn a_normal_matrix_never_updated_after_the_model_view_changed_is_stale() {
        let first = model_view(0.0, Vec3::new(2.0, 0.5, 1.0));
        let second = model_view(1.0, Vec3::new(2.0, 0.5, 1.0));
        let checks = check_normal_matrices(&[draw(first, k_of(first)), draw(second, k_of(first))]);
        assert!(checks[0].passed);
        assert_eq!(checks[1].mistake, Some(NormalMatrixMistake::Stale { draw: 0 }));
    }

    #[test]
    fn a_normal_matrix_set_once_from_an_m_never_drawn_is_unchanged() {
        let start = model_view(0.0, Vec3::new(2.0, 0.5, 1.0));
        let (first, second) = (model_view(0.4, Vec3::new(2.0, 0.5, 1.0)), model_view(0.8, Vec3::new(2.0, 0.5, 1.0)));
        let checks = check_normal_matrices(&[draw(first, k_of(start)), draw(second, k_of(start))]);
        assert_eq!(checks[0].mistake, Some(NormalMatrixMistake::Other));
        assert_eq!(checks[1].mistake, Some(NormalMatrixMistake::Unchanged { draw: 0 }));
        assert_eq!(checks[1].mistake.unwrap().message().id, "page-normal-matrix-unchanged");
    }

    #[test]
    fn under_a_pure_rotation_m_is_k_and_passes() {
        let m = model_view(0.7, Vec3::ONE);
        assert!(check_normal_matrices(&[draw(m, Mat3::from_mat4(m))])[0].passed);
    }

    #[test]
    fn a_singular_model_view_or_a_uniform_of_the_wrong_size_says_so() {
        let flat = model_view(0.3, Vec3::new(1.0, 0.0, 1.0));
        assert_eq!(check_normal_matrices(&[draw(flat, Mat3::IDENTITY)])[0].message.id, "page-normal-matrix-singular");
        let short = Draw { model_view: vec![1.0; 16], normal: vec![1.0; 4] };
        assert_eq!(check_normal_matrices(&[short])[0].message.id, "page-normal-matrix-shape");
    }
}
