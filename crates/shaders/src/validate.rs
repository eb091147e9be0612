//! Parsing and validation with naga, with diagnostics that name the file, line and column.

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

/// A WGSL module that naga parsed and validated, with the path its diagnostics use.
#[derive(Clone, Debug)]
pub struct Validated {
    /// The path the source was attributed to (in diagnostics).
    pub path: String,
    /// naga's IR of the module.
    pub module: naga::Module,
    /// The validator's results (types of expressions, uniformity), needed to fold overrides.
    pub info: ModuleInfo,
}

/// Why a WGSL source was rejected. `Display` is naga's own diagnostic: the message, `path:line:column`,
/// and the offending source line with the span underlined.
#[derive(Clone, Debug, thiserror::Error)]
pub enum ShaderError {
    /// The source is not valid WGSL syntax or does not type-check.
    #[error("{diagnostic}")]
    Parse {
        path: String,
        diagnostic: String,
        /// 1-based (line, column) of the first label, where naga gave one.
        location: Option<(u32, u32)>,
    },
    /// The module parsed but breaks a validation rule (types, bindings, uniformity, ...).
    #[error("{diagnostic}")]
    Validation { path: String, diagnostic: String },
    /// The pipeline constants could not be applied (a bug in the caller or in the shader's `override`s).
    #[error("{path}: the pipeline constants {constants:?} could not be applied: {message}")]
    Overrides { path: String, constants: Vec<(String, f64)>, message: String },
}

/// The capabilities a submission may use: naga's portable default set, which every adapter this project
/// renders on supports. Anything beyond it (f64, push constants, ...) is outside the contract.
fn capabilities() -> Capabilities {
    Capabilities::default()
}

/// Parses `source` with naga's WGSL front end and validates it. `path` is only used in diagnostics.
pub fn validate(source: &str, path: &str) -> Result<Validated, ShaderError> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| ShaderError::Parse {
        path: path.to_string(),
        diagnostic: e.emit_to_string_with_path(source, path),
        location: e.location(source).map(|l| (l.line_number, l.line_position)),
    })?;
    let info = Validator::new(ValidationFlags::all(), capabilities()).validate(&module).map_err(|e| {
        ShaderError::Validation { path: path.to_string(), diagnostic: e.emit_to_string_with_path(source, path) }
    })?;
    Ok(Validated { path: path.to_string(), module, info })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_shader_validates() {
        for (path, source) in crate::shipped() {
            if let Err(e) = validate(source, path) {
                panic!("{path} does not validate:\n{e}");
            }
        }
    }

    #[test]
    fn a_syntax_error_names_file_line_column_and_shows_the_line() {
        // Line 3 misses the `;` after the `let`.
        let source =
            "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    let c = vec4<f32>(1.0)\n    return c;\n}\n";
        let err = validate(source, "student.wgsl").unwrap_err();
        let text = err.to_string();
        println!("{text}");
        assert!(matches!(err, ShaderError::Parse { location: Some((line, _)), .. } if line == 3 || line == 4));
        assert!(text.contains("student.wgsl:"), "no file name in:\n{text}");
        let has_line_col = text.lines().any(|l| {
            l.split("student.wgsl:").nth(1).is_some_and(|rest| {
                let mut parts = rest.split(':');
                let line = parts.next().and_then(|s| s.trim().parse::<u32>().ok());
                let col = parts.next().and_then(|s| s.trim().parse::<u32>().ok());
                line.is_some() && col.is_some()
            })
        });
        assert!(has_line_col, "no path:line:column in:\n{text}");
        assert!(text.contains("return c;") || text.contains("let c = vec4<f32>(1.0)"), "no source snippet in:\n{text}");
    }

    #[test]
    fn a_type_error_is_reported_with_its_snippet() {
        let source = "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    return vec3<f32>(1.0);\n}\n";
        let err = validate(source, "student.wgsl").unwrap_err();
        let text = err.to_string();
        println!("{text}");
        assert!(text.contains("student.wgsl:3:"), "no location in:\n{text}");
        assert!(text.contains("vec3<f32>(1.0)"), "no snippet in:\n{text}");
    }
}
