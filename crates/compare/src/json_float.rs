//! Lossless serde for f32 values that may be NaN or infinite.
//!
//! JSON has no NaN or infinity: serde_json writes them as `null`, which then fails to read back as a number.
//! A pixel a broken shader turned into NaN is exactly what a report must keep, so non-finite values travel as
//! the strings `"NaN"`, `"inf"` and `"-inf"`; finite values stay plain numbers.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

struct Lossless(f32);

impl Serialize for Lossless {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.0;
        if v.is_finite() {
            s.serialize_f32(v)
        } else if v.is_nan() {
            s.serialize_str("NaN")
        } else if v > 0.0 {
            s.serialize_str("inf")
        } else {
            s.serialize_str("-inf")
        }
    }
}

impl<'de> Deserialize<'de> for Lossless {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Repr {
            Number(f32),
            Text(String),
        }
        match Repr::deserialize(d)? {
            Repr::Number(v) => Ok(Lossless(v)),
            Repr::Text(t) => match t.as_str() {
                "NaN" => Ok(Lossless(f32::NAN)),
                "inf" => Ok(Lossless(f32::INFINITY)),
                "-inf" => Ok(Lossless(f32::NEG_INFINITY)),
                other => Err(serde::de::Error::custom(format!(
                    "expected a number, \"NaN\", \"inf\" or \"-inf\", found {other:?}"
                ))),
            },
        }
    }
}

/// `#[serde(with = "json_float::scalar")]` for an `f32` field.
pub(crate) mod scalar {
    use super::*;

    pub(crate) fn serialize<S: Serializer>(v: &f32, s: S) -> Result<S::Ok, S::Error> {
        Lossless(*v).serialize(s)
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
        Lossless::deserialize(d).map(|l| l.0)
    }
}

/// `#[serde(with = "json_float::rgba")]` for a `[f32; 4]` field.
pub(crate) mod rgba {
    use super::*;

    pub(crate) fn serialize<S: Serializer>(v: &[f32; 4], s: S) -> Result<S::Ok, S::Error> {
        v.map(Lossless).serialize(s)
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f32; 4], D::Error> {
        <[Lossless; 4]>::deserialize(d).map(|a| a.map(|l| l.0))
    }
}
