//! What the GPU's f32 can hold. A scene is written in f64, but the shaders compute in f32: a value finite
//! in f64 can arrive as infinity (beyond ±3.4e38), a non-zero one as zero (below 1.2e-38, where GPUs may
//! flush subnormals), and products the shader forms (material colour × light colour) can overflow even
//! when each factor fits. These rules are checked at validation, where the field's line is known.

use glam::DVec3;

/// The shortest light `direction` accepted. The shader normalizes it in f32 as d / √(d·d); below
/// √(1.2e-38) ≈ 1.1e-19 the squared length d·d is zero (or subnormal, which GPUs may flush to zero), so
/// the result is NaN. 1e-18 leaves a margin for rounding.
pub const MIN_DIRECTION_LENGTH: f64 = 1e-18;

/// The longest light `direction` accepted: beyond √(3.4e38) ≈ 1.8e19 the shader's d·d overflows f32 and
/// d / √(d·d) is zero. 1e18 leaves a margin for rounding.
pub const MAX_DIRECTION_LENGTH: f64 = 1e18;

/// The largest f32, as f64.
const F32_MAX: f64 = f32::MAX as f64;

/// The smallest normal f32, as f64: below it a value may be flushed to zero.
const F32_MIN_NORMAL: f64 = f32::MIN_POSITIVE as f64;

/// Whether finite `x` becomes infinite when rounded to f32.
pub(crate) fn overflows(x: f64) -> bool {
    (x as f32).is_infinite()
}

/// Whether `x` is zero on the GPU: zero, or so small that f32 holds it only as a subnormal (or not at
/// all), which GPUs may flush to zero.
pub(crate) fn zero_on_gpu(x: f64) -> bool {
    x.abs() < F32_MIN_NORMAL
}

/// The reason of [`crate::ErrorKind::OutsideF32`] for a value that overflows f32 (`component` counts
/// from 0 within a vector field).
pub(crate) fn overflow_reason(component: Option<usize>) -> String {
    let which = component.map_or(String::new(), |i| format!("(component {i}, counting from 0) "));
    format!(
        "{which}is beyond the range of f32, the GPU's number type (largest finite value 3.4e38): the shader \
         would receive infinity; write a value of smaller magnitude"
    )
}

/// |v| without the overflow or underflow of squaring (|v| of 1e-300 is 1e-300, not 0).
pub(crate) fn length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).length()
}

/// Why a light `direction` of length `len` cannot be normalized in f32, if it cannot.
pub(crate) fn direction_problem(len: f64) -> Option<String> {
    if len < MIN_DIRECTION_LENGTH {
        Some(format!(
            "is the direction's length: the shader normalizes it in f32, where its squared length is zero \
             (below 1.2e-38), so the direction becomes NaN; give a direction of length between \
             {MIN_DIRECTION_LENGTH:e} and {MAX_DIRECTION_LENGTH:e}, e.g. a unit vector"
        ))
    } else if len > MAX_DIRECTION_LENGTH {
        Some(format!(
            "is the direction's length: the shader normalizes it in f32, where its squared length overflows \
             (above 3.4e38), so the direction becomes zero; give a direction of length between \
             {MIN_DIRECTION_LENGTH:e} and {MAX_DIRECTION_LENGTH:e}, e.g. a unit vector"
        ))
    } else {
        None
    }
}

/// One factor of a colour product: its field, where it is written (byte span), and its value.
#[derive(Clone)]
pub(crate) struct Factor {
    pub field: String,
    pub span: std::ops::Range<usize>,
    pub value: DVec3,
}

/// A colour product the shader forms: a material colour × a light colour (or I_a).
pub(crate) struct Product {
    pub material: Factor,
    pub light: Factor,
}

/// The first overflow among `products` and their per-channel sum (the colour of a surface lit by every
/// light at full strength: n·l = 1, r·e = 1, attenuation 1), in f32 as the shader computes it. Returns
/// the factor to blame (the larger of the pair in that channel), its channel, and the reason.
pub(crate) fn product_overflow(products: &[Product]) -> Option<(Factor, usize, String)> {
    let f32v = |v: DVec3| v.to_array().map(|x| f64::from(x as f32));
    for channel in 0..3 {
        let mut sum = 0.0;
        let mut largest: Option<(f64, &Product)> = None;
        for p in products {
            let x = f32v(p.material.value)[channel] * f32v(p.light.value)[channel];
            sum += x;
            if largest.is_none_or(|(l, _)| x > l) {
                largest = Some((x, p));
            }
            if x > F32_MAX {
                return Some(blame(p, channel, x, false));
            }
        }
        if let Some((_, p)) = largest.filter(|_| sum > F32_MAX) {
            return Some(blame(p, channel, sum, true));
        }
    }
    None
}

fn blame(p: &Product, channel: usize, value: f64, sum: bool) -> (Factor, usize, String) {
    let (m, l) = (&p.material, &p.light);
    let factor = if m.value[channel] >= l.value[channel] { m } else { l };
    let what = if sum {
        format!("the shader's sum of lighting terms (the largest `{}` × `{}`)", m.field, l.field)
    } else {
        format!("the shader's product `{}` × `{}`", m.field, l.field)
    };
    let reason = format!(
        "(component {channel}, counting from 0) makes {what} reach {value:e} in that channel, beyond f32's \
         largest value 3.4e38, so the colour would be infinite; colours are linear RGB, usually between 0 and \
         1: write smaller colours"
    );
    (factor.clone(), channel, reason)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f32_limits() {
        assert!(overflows(1e39) && overflows(-1e39) && !overflows(3.4e38) && !overflows(1e-300));
        assert!(zero_on_gpu(1e-300) && zero_on_gpu(1e-39) && !zero_on_gpu(1e-37) && zero_on_gpu(0.0));
        assert_eq!(length(DVec3::new(1e-300, 0.0, 0.0)), 1e-300);
        assert_eq!(length(DVec3::new(3.0, 4.0, 0.0)), 5.0);
        assert!(direction_problem(1e-300).unwrap().contains("zero"));
        assert!(direction_problem(1e30).unwrap().contains("overflows"));
        assert_eq!(direction_problem(1.0), None);
    }

    #[test]
    fn products_overflow_per_term_and_in_sum() {
        let f = |field: &str, v: f64| Factor { field: field.into(), span: 0..0, value: DVec3::splat(v) };
        let p = |m: f64, l: f64| Product { material: f("material.diffuse", m), light: f("lights[0].diffuse", l) };
        assert!(product_overflow(&[p(1e20, 1e10)]).is_none());
        let (factor, channel, reason) = product_overflow(&[p(1e20, 1e20)]).unwrap();
        assert_eq!((factor.field.as_str(), channel), ("material.diffuse", 0));
        assert!(reason.contains("1e40"), "{reason}");
        // Each 2e38 fits; their sum 4e38 does not.
        let (_, _, reason) = product_overflow(&[p(2e38, 1.0), p(1.0, 2e38)]).unwrap();
        assert!(reason.contains("sum"), "{reason}");
    }
}
