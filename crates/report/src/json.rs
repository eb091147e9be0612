//! JSON helpers shared by the JSON platform formats.

use serde_json::Value;

/// A finite number as JSON (NaN and infinities, which JSON lacks, become 0), without float noise.
pub(crate) fn number(value: f64) -> Value {
    serde_json::json!(crate::text::round6(crate::text::finite(value)))
}

/// `value` as pretty-printed JSON with a final newline.
pub(crate) fn pretty(value: &Value) -> String {
    // Serializing a `Value` cannot fail: its map keys are strings and it holds no non-finite numbers.
    let mut out = serde_json::to_string_pretty(value).unwrap_or_else(|_| "{}".to_string());
    out.push('\n');
    out
}
