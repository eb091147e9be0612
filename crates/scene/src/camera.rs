//! The camera (view and projection matrices) and the model transform, in f64.

use glam::{DMat4, DVec3};

/// A perspective camera. All vectors are in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye (centre of projection).
    pub eye: DVec3,
    /// The point the camera looks at; `target − eye` is the view direction (eye space's −z).
    pub target: DVec3,
    /// Which way is up: the view's +y is the component of `up` orthogonal to the view direction.
    pub up: DVec3,
    /// Vertical field of view in degrees, in (0, 180).
    pub fov_y_degrees: f64,
    /// Distance from the eye to the near plane (world units), > 0.
    pub near: f64,
    /// Distance from the eye to the far plane (world units), > near.
    pub far: f64,
}

impl Camera {
    /// The view matrix, world → eye space: right-handed look-at (`DMat4::look_at_rh`), so the eye sits at
    /// the origin looking down −z with +y up.
    pub fn view(&self) -> DMat4 {
        DMat4::look_at_rh(self.eye, self.target, self.up)
    }

    /// The projection matrix, eye → clip space: right-handed perspective with wgpu's depth range, clip z
    /// in [0, w] (`DMat4::perspective_rh`). A point at eye-space depth −near gets z/w = 0, at −far z/w = 1.
    /// `aspect` is width / height.
    pub fn projection(&self, aspect: f64) -> DMat4 {
        DMat4::perspective_rh(self.fov_y_degrees.to_radians(), aspect, self.near, self.far)
    }
}

/// The model transform, object → world space: M_model = T · R · S (scale first, then rotate, then
/// translate).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelTransform {
    /// T: translation, world units.
    pub translate: DVec3,
    /// R's axis, unit length (validation normalizes what the file says).
    pub rotate_axis: DVec3,
    /// R's angle in degrees, counter-clockwise about `rotate_axis` (right-hand rule).
    pub rotate_degrees: f64,
    /// S: per-axis scale factors (non-uniform allowed; each clearly non-zero).
    pub scale: DVec3,
}

impl Default for ModelTransform {
    /// The identity: no translation, no rotation (about +y), unit scale.
    fn default() -> Self {
        ModelTransform { translate: DVec3::ZERO, rotate_axis: DVec3::Y, rotate_degrees: 0.0, scale: DVec3::ONE }
    }
}

impl ModelTransform {
    /// M_model = T · R · S.
    pub fn matrix(&self) -> DMat4 {
        DMat4::from_translation(self.translate)
            * DMat4::from_axis_angle(self.rotate_axis, self.rotate_degrees.to_radians())
            * DMat4::from_scale(self.scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_puts_the_eye_at_the_origin_looking_down_minus_z() {
        let c = Camera {
            eye: DVec3::new(1.0, 2.0, 3.0),
            target: DVec3::new(1.0, 2.0, -7.0),
            up: DVec3::Y,
            fov_y_degrees: 60.0,
            near: 0.5,
            far: 50.0,
        };
        let v = c.view();
        assert!(v.transform_point3(c.eye).length() < 1e-15);
        let t = v.transform_point3(c.target);
        assert!((t - DVec3::new(0.0, 0.0, -10.0)).length() < 1e-12, "{t}");
        let p = c.projection(2.0);
        let near = p * glam::DVec4::new(0.0, 0.0, -0.5, 1.0);
        let far = p * glam::DVec4::new(0.0, 0.0, -50.0, 1.0);
        assert!((near.z / near.w).abs() < 1e-12 && (far.z / far.w - 1.0).abs() < 1e-12, "{near} {far}");
    }

    #[test]
    fn model_is_translate_rotate_scale() {
        let m = ModelTransform {
            translate: DVec3::new(0.0, 0.0, -1.0),
            rotate_axis: DVec3::Z,
            rotate_degrees: 90.0,
            scale: DVec3::new(2.0, 1.0, 1.0),
        };
        // x̂ → scaled to 2x̂ → rotated to 2ŷ → translated.
        let p = m.matrix().transform_point3(DVec3::X);
        assert!((p - DVec3::new(0.0, 2.0, -1.0)).length() < 1e-15, "{p}");
    }
}
