//! The normal matrix K = (M⁻¹)ᵀ ("A matriz de transformação da normal"): from N·S = 0 and S' = M S,
//! N' = K N keeps N'·S' = 0 exactly when KᵀM = I.

use crate::{Matrix3, Real, Vector3};

/// Ratio |det M| / (‖m₀‖ ‖m₁‖ ‖m₂‖) at or below which M counts as singular, in units of the type's ε.
/// The ratio is 1 for orthogonal columns (whatever their lengths) and 0 for dependent ones, so it
/// measures how flat M squashes space independently of scale; below ~1000 ε the inverse has lost
/// about all but the leading few digits, and normals transformed by it are noise.
pub const SINGULARITY_THRESHOLD: f64 = 1000.0;

/// M's 3×3 cannot give a normal matrix.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "the model-view matrix is singular or nearly so (|det| / product of column lengths = {ratio:e}): \
     a zero or near-zero scale, or columns that are (nearly) parallel, flatten the object and its normals \
     have no meaning"
)]
pub struct SingularMatrix {
    /// |det M| / (‖m₀‖ ‖m₁‖ ‖m₂‖), in [0, 1]; 0 (or NaN for zero/non-finite columns) when singular.
    pub ratio: f64,
}

/// K = (M⁻¹)ᵀ for the 3×3 matrix M with columns a, b, c, computed as the cofactor matrix over the
/// determinant: K = [b×c, c×a, a×b] / (a·(b×c)). It maps object-space normals to eye space.
///
/// Errors with [`SingularMatrix`] when M is singular or nearly so (see [`SINGULARITY_THRESHOLD`]) or has a
/// non-finite entry, rather than returning garbage.
pub fn normal_matrix<M: Matrix3>(m: M) -> Result<M, SingularMatrix> {
    // K(sM) = K(M)/s, so M is first divided by its largest entry s: the cofactors and determinant of
    // M/s can neither overflow nor underflow, and K(M) = K(M/s) / s.
    let s =
        (0..3).flat_map(|i| m.col(i).to_array()).fold(<M::Vector as Vector3>::Real::ZERO, |acc, x| acc.max(x.abs()));
    if !(s.is_finite() && s > <M::Vector as Vector3>::Real::ZERO) {
        return Err(SingularMatrix { ratio: 0.0 });
    }
    let inv_s = <M::Vector as Vector3>::Real::ONE / s;
    let (a, b, c) = (m.col(0) * inv_s, m.col(1) * inv_s, m.col(2) * inv_s);
    let (bc, ca, ab) = (b.cross(c), c.cross(a), a.cross(b));
    let det = a.dot(bc);
    // The ratio is computed in f64 so that an f32 matrix whose column lengths overflow in f32 is
    // still judged correctly.
    let len = |v: M::Vector| {
        let [x, y, z] = v.to_array().map(Real::to_f64);
        (x * x + y * y + z * z).sqrt()
    };
    let ratio = det.to_f64().abs() / (len(a) * len(b) * len(c));
    let eps = <M::Vector as Vector3>::Real::EPSILON.to_f64();
    if !det.is_finite() || !ratio.is_finite() || ratio <= SINGULARITY_THRESHOLD * eps {
        return Err(SingularMatrix { ratio: if ratio.is_nan() { 0.0 } else { ratio } });
    }
    let inv_det = inv_s / det;
    Ok(M::from_cols(bc * inv_det, ca * inv_det, ab * inv_det))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DMat3, DVec3, Mat3};

    #[test]
    fn is_the_inverse_transpose() {
        let m = DMat3::from_cols(DVec3::new(2.0, 0.5, 0.0), DVec3::new(-1.0, 3.0, 0.25), DVec3::new(0.0, 1.0, 0.5));
        let k = normal_matrix(m).unwrap();
        let expected = m.inverse().transpose();
        assert!(k.abs_diff_eq(expected, 1e-14), "{k} vs {expected}");
    }

    #[test]
    fn rotation_is_its_own_normal_matrix_and_uniform_scale_only_rescales() {
        let r = DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7);
        assert!(normal_matrix(r).unwrap().abs_diff_eq(r, 1e-15));
        let k = normal_matrix(r * 4.0).unwrap();
        assert!(k.abs_diff_eq(r * 0.25, 1e-15));
    }

    #[test]
    fn non_uniform_scale_inverts_the_scale() {
        let k = normal_matrix(DMat3::from_diagonal(DVec3::new(2.0, 0.5, 1.0))).unwrap();
        assert_eq!(k, DMat3::from_diagonal(DVec3::new(0.5, 2.0, 1.0)));
    }

    #[test]
    fn singular_and_near_singular_are_reported() {
        assert!(normal_matrix(DMat3::from_diagonal(DVec3::new(1.0, 0.0, 1.0))).is_err());
        let nearly = DMat3::from_cols(DVec3::X, DVec3::new(1.0, 1e-14, 0.0), DVec3::Z);
        assert!(normal_matrix(nearly).is_err());
        assert!(normal_matrix(DMat3::from_diagonal(DVec3::new(f64::NAN, 1.0, 1.0))).is_err());
        // Tiny but well-conditioned is fine: the ratio does not depend on scale.
        assert!(normal_matrix(DMat3::IDENTITY * 1e-100).is_ok());
        assert!(normal_matrix(Mat3::IDENTITY * 1e-20).is_ok());
        assert!(normal_matrix(Mat3::from_cols(glam::Vec3::X, glam::Vec3::new(1.0, 1e-5, 0.0), glam::Vec3::Z)).is_err());
    }
}
