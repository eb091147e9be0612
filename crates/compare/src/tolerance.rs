//! Named tolerances: a number is never applied without a name and a reason.

use serde::{Deserialize, Serialize};

/// The largest absolute difference, per channel of linear RGBA, that a comparison accepts, with the name a
/// report shows and the reason the number is what it is.
///
/// A pixel is over tolerance when `|actual[c] - expected[c]| > max_abs` for any channel `c`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    /// Short identifier shown in reports and tables, e.g. `"gpu-vs-reference"`.
    pub name: String,
    /// Largest accepted `|actual - expected|` per channel; finite and `>= 0`.
    pub max_abs: f32,
    /// What bounds the number and where it came from, in a sentence.
    pub why: String,
}

impl Tolerance {
    /// A tolerance named `name` accepting per-channel differences up to `max_abs`, for the reason `why`.
    ///
    /// Panics if `max_abs` is negative or not finite: tolerances are constants in code, so that is a bug.
    pub fn new(name: impl Into<String>, max_abs: f32, why: impl Into<String>) -> Self {
        let name = name.into();
        assert!(max_abs.is_finite() && max_abs >= 0.0, "tolerance {name:?}: max_abs {max_abs} must be finite and >= 0");
        Tolerance { name, max_abs, why: why.into() }
    }

    /// Bit-for-bit equality (`max_abs = 0`).
    pub fn exact() -> Self {
        Tolerance::new("exact", 0.0, "the same code on the same inputs must reproduce its own output bit for bit")
    }

    /// The error a value in `[0, 1]` picks up on a round trip through a 16-bit PNG
    /// ([`framebuffer::Image::to_unorm16`] then `from_unorm16`): half a code, `0.5 / 65535`, plus one f32
    /// epsilon for the rounding of the multiply and divide in f32.
    ///
    /// Use it to compare a fresh render with a committed 16-bit golden made by the same code.
    pub fn unorm16_round_trip() -> Self {
        Tolerance::new(
            "unorm16-round-trip",
            0.5 / 65535.0 + f32::EPSILON,
            "half a 16-bit code (0.5/65535), the quantization of a 16-bit PNG, plus one f32 epsilon for the \
             rounding of the scale and divide",
        )
    }

    /// Whether `max_abs` is usable: finite and `>= 0`. A deserialized tolerance may not be.
    pub fn is_valid(&self) -> bool {
        self.max_abs.is_finite() && self.max_abs >= 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use framebuffer::Image;

    #[test]
    fn unorm16_round_trip_bounds_every_quantization_error_and_no_more() {
        let tol = Tolerance::unorm16_round_trip();
        let n = 1_000_000;
        let values: Vec<[f32; 4]> = (0..n).map(|i| [i as f32 / n as f32; 4]).collect();
        let image = Image { width: n, height: 1, pixels: values };
        let back = Image::from_unorm16(n, 1, &image.to_unorm16());
        let worst = image.pixels.iter().zip(&back.pixels).map(|(a, b)| (a[0] - b[0]).abs()).fold(0.0f32, f32::max);
        assert!(worst <= tol.max_abs, "worst round-trip error {worst} over {}", tol.max_abs);
        // The bound is tight: a sweep this dense gets within 2% of half a code.
        assert!(worst > 0.98 * 0.5 / 65535.0, "worst {worst}");
    }

    #[test]
    #[should_panic(expected = "must be finite")]
    fn a_nan_tolerance_is_refused() {
        Tolerance::new("broken", f32::NAN, "");
    }
}
