//! IEEE 754 binary16 → binary32, for reading back `Rgba16Float` targets.

/// Converts the bits of an IEEE 754 half-precision float to `f32`. Exact: every f16 value (normal,
/// subnormal, ±0, ±inf) is representable in f32; a NaN stays a NaN with its payload's top bits.
pub fn f16_to_f32(half: u16) -> f32 {
    let sign = u32::from(half & 0x8000) << 16;
    let exponent = u32::from(half >> 10) & 0x1f;
    let mantissa = u32::from(half & 0x03ff);
    let bits = match exponent {
        // Zero and subnormals: mantissa × 2^-24, exact in f32.
        0 => {
            let magnitude = mantissa as f32 * f32::from_bits(0x3380_0000); // 2^-24
            return f32::from_bits(sign | magnitude.to_bits());
        }
        // Infinity and NaN: all-ones exponent, mantissa shifted into place.
        0x1f => sign | 0x7f80_0000 | (mantissa << 13),
        // Normal: rebias the exponent from 15 to 127.
        _ => sign | ((exponent + 127 - 15) << 23) | (mantissa << 13),
    };
    f32::from_bits(bits)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value of a half's bits, from the definition, in f64.
    fn by_definition(half: u16) -> f64 {
        let sign = if half & 0x8000 != 0 { -1.0 } else { 1.0 };
        let exponent = i32::from((half >> 10) & 0x1f);
        let mantissa = f64::from(half & 0x03ff);
        match exponent {
            0 => sign * mantissa * 2f64.powi(-24),
            0x1f if mantissa == 0.0 => sign * f64::INFINITY,
            0x1f => f64::NAN,
            e => sign * (1.0 + mantissa / 1024.0) * 2f64.powi(e - 15),
        }
    }

    #[test]
    fn known_values() {
        for (bits, value) in [
            (0x0000, 0.0f32),
            (0x3c00, 1.0),
            (0xc000, -2.0),
            (0x3800, 0.5),
            (0x7bff, 65504.0),
            (0x0400, 6.103_515_6e-5),
            (0x0001, 5.960_464_5e-8),
            (0x7c00, f32::INFINITY),
            (0xfc00, f32::NEG_INFINITY),
        ] {
            let actual = f16_to_f32(bits);
            println!("{bits:#06x}: expected {value:e} actual {actual:e}");
            assert_eq!(actual, value);
        }
        assert!(f16_to_f32(0x7e00).is_nan());
        assert!(f16_to_f32(0x8000) == 0.0 && f16_to_f32(0x8000).is_sign_negative());
    }

    #[test]
    fn every_half_matches_its_definition() {
        for bits in 0..=u16::MAX {
            let (actual, expected) = (f16_to_f32(bits), by_definition(bits));
            if expected.is_nan() {
                assert!(actual.is_nan(), "{bits:#06x}: expected NaN, actual {actual}");
            } else {
                assert_eq!(f64::from(actual), expected, "{bits:#06x}");
                assert_eq!(actual.is_sign_negative(), bits & 0x8000 != 0, "{bits:#06x}: sign");
            }
        }
    }
}
