//! Parsing and validation with naga, with diagnostics that name the file, line and column.

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

use crate::nesting::{deepest_nesting, NAGA_NESTING_LIMIT};
use crate::source::{strip_bom, MAX_SOURCE_BYTES, PARSER_STACK_BYTES};
use crate::Location;

/// A WGSL module that naga parsed and validated, with the path its diagnostics use.
#[derive(Clone, Debug)]
pub struct Validated {
    /// The path the source was attributed to (in diagnostics).
    pub path: String,
    /// naga's IR of the module.
    pub module: naga::Module,
    /// The validator's results (types of expressions, uniformity), needed to fold overrides.
    pub info: ModuleInfo,
    /// The source naga parsed (without a byte-order mark): the module's spans are byte offsets in it.
    pub source: String,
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
        /// Where the first label is, where naga gave one.
        location: Option<Location>,
    },
    /// The module parsed but breaks a validation rule (types, bindings, uniformity, ...).
    #[error("{diagnostic}")]
    Validation {
        path: String,
        diagnostic: String,
        /// Where the first label is, where naga gave one (a rule of the whole module has none).
        location: Option<Location>,
    },
    /// The pipeline constants could not be applied (a bug in the caller or in the shader's `override`s).
    #[error("{path}: the pipeline constants {constants:?} could not be applied: {message}")]
    Overrides { path: String, constants: Vec<(String, f64)>, message: String },
    /// The source is longer than [`MAX_SOURCE_BYTES`]: it is not parsed at all.
    #[error(
        "{path}: the file is {bytes} bytes, and shadecheck reads WGSL files of at most {limit} bytes \
         (a lighting shader is a few thousand); check this is the shader you meant, or shorten it"
    )]
    TooLarge { path: String, bytes: usize, limit: usize },
}

/// The capabilities a submission may use: naga's portable default set, which every adapter this project
/// renders on supports. Anything beyond it (f64, push constants, ...) is outside the contract.
fn capabilities() -> Capabilities {
    Capabilities::default()
}

/// Parses `source` with naga's WGSL front end and validates it. `path` is only used in diagnostics.
/// A leading UTF-8 byte-order mark is ignored; a source over [`MAX_SOURCE_BYTES`] is
/// [`ShaderError::TooLarge`]. naga runs on a thread of its own with a stack deep enough for any source
/// within the limit, so no source can overflow the caller's stack.
pub fn validate(source: &str, path: &str) -> Result<Validated, ShaderError> {
    if source.len() > MAX_SOURCE_BYTES {
        return Err(ShaderError::TooLarge { path: path.to_string(), bytes: source.len(), limit: MAX_SOURCE_BYTES });
    }
    let source = strip_bom(source);
    std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("naga".into())
            .stack_size(PARSER_STACK_BYTES)
            .spawn_scoped(scope, || parse_and_validate(source, path));
        match worker {
            Ok(worker) => worker.join().unwrap_or_else(|panic| Err(crashed(path, panic.as_ref()))),
            // No thread to be had (a memory limit): parse here, as this crate always did before.
            Err(_) => parse_and_validate(source, path),
        }
    })
}

fn parse_and_validate(source: &str, path: &str) -> Result<Validated, ShaderError> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| parse_error(&e, source, path))?;
    let info = Validator::new(ValidationFlags::all(), capabilities()).validate(&module).map_err(|e| {
        let location = e.spans().find_map(|(span, _)| span.to_range()).map(|r| Location::at(path, source, r.start));
        ShaderError::Validation {
            path: path.to_string(),
            diagnostic: e.emit_to_string_with_path(source, path),
            location,
        }
    })?;
    Ok(Validated { path: path.to_string(), module, info, source: source.to_string() })
}

/// naga's diagnostic, or ours where naga marks nothing (its recursion limit has no span).
fn parse_error(e: &naga::front::wgsl::ParseError, source: &str, path: &str) -> ShaderError {
    let recursion = e.labels().len() == 0 && e.notes().any(|n| n.contains("recursion limit"));
    if recursion {
        if let Some((offset, deepest)) = deepest_nesting(source) {
            let at = Location::at(path, source, offset);
            let label = format!("nested {} deep here ({deepest} at the deepest)", deepest.min(NAGA_NESTING_LIMIT));
            let diagnostic = format!(
                "error: brackets are nested too deeply: naga reads about {NAGA_NESTING_LIMIT} levels \
                 (Parser recursion limit exceeded)\n{}  = split the expression into several `let` declarations\n",
                at.snippet(&label)
            );
            return ShaderError::Parse { path: path.to_string(), diagnostic, location: Some(at) };
        }
    }
    ShaderError::Parse {
        path: path.to_string(),
        diagnostic: e.emit_to_string_with_path(source, path),
        // naga counts the column in bytes; editors count characters.
        location: e.location(source).map(|l| Location::at(path, source, l.offset as usize)),
    }
}

/// naga panicked: a bug in naga, reported as a rejection of this file rather than a crash of ours.
fn crashed(path: &str, panic: &(dyn std::any::Any + Send)) -> ShaderError {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "no message".into());
    ShaderError::Parse {
        path: path.to_string(),
        diagnostic: format!(
            "{path}: naga (the WGSL compiler) failed on this file ({what}); simplify the shader and try again"
        ),
        location: None,
    }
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
        assert!(matches!(err, ShaderError::Parse { location: Some(ref at), .. } if at.line == 3 || at.line == 4));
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

    #[test]
    fn a_byte_order_mark_is_ignored_and_locations_stay_right() {
        let bom = format!("\u{feff}{}", crate::PHONG_WGSL);
        validate(&bom, "bom.wgsl").unwrap_or_else(|e| panic!("a BOM must be accepted:\n{e}"));
        let broken =
            "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    let c = vec4<f32>(1.0)\n    return c;\n}\n";
        let location = |source: &str| match validate(source, "s.wgsl") {
            Err(ShaderError::Parse { location, diagnostic, .. }) => (location, diagnostic),
            other => panic!("expected a parse error, got {other:?}"),
        };
        let (plain, _) = location(broken);
        let (with_bom, text) = location(&format!("\u{feff}{broken}"));
        println!("{text}");
        assert!(plain.is_some());
        assert_eq!(with_bom, plain);
        // A BOM in the middle of a line is not a BOM: it stays an error.
        assert!(validate("fn f() {}\u{feff}", "s.wgsl").is_err());
    }

    #[test]
    fn deep_nesting_is_reported_where_it_happens() {
        let source = format!(
            "@fragment\nfn fs_main() -> @location(0) vec4<f32> {{\n    let x = {}1.0{};\n    return vec4<f32>(x);\n}}\n",
            "(".repeat(2000),
            ")".repeat(2000)
        );
        let err = validate(&source, "deep.wgsl").unwrap_err();
        let text = err.to_string();
        println!("{text}");
        let ShaderError::Parse { location: Some(at), .. } = err else { panic!("no location: {err:?}") };
        let (line, column) = (at.line, at.column);
        // Line 3; the function's brace is level 1, so the 189th parenthesis is level 190.
        let first = "    let x = ".len() as u32 + 1;
        assert_eq!((line, column), (3, first + NAGA_NESTING_LIMIT as u32 - 2));
        assert!(text.contains(&format!("deep.wgsl:3:{column}")), "{text}");
        assert!(text.contains("nested too deeply") && text.contains("let"), "{text}");
        assert!(text.contains("^ nested 190 deep here (2001 at the deepest)"), "{text}");
    }

    #[test]
    fn a_source_over_the_limit_is_not_parsed() {
        let source = format!("{}\n", "/".repeat(MAX_SOURCE_BYTES));
        let err = validate(&source, "huge.wgsl").unwrap_err();
        assert!(
            matches!(err, ShaderError::TooLarge { bytes, limit, .. } if bytes == MAX_SOURCE_BYTES + 1 && limit == MAX_SOURCE_BYTES),
            "{err:?}"
        );
        let text = err.to_string();
        println!("{text}");
        assert!(text.starts_with("huge.wgsl: the file is 65537 bytes") && text.contains("at most 65536"), "{text}");
        // Exactly at the limit it is parsed (a comment line is a valid, empty module).
        let at_limit = format!("{}\n", "/".repeat(MAX_SOURCE_BYTES - 1));
        assert!(validate(&at_limit, "limit.wgsl").is_ok());
    }

    /// The deepest recursion naga can be made to do within the size limit: one unary operator per byte,
    /// or a left-leaning sum of one term per two bytes. On the test thread's 2 MiB stack these abort the
    /// process at 16 KiB when naga runs on the caller's thread.
    #[test]
    fn the_longest_operator_chains_within_the_limit_do_not_overflow_the_stack() {
        let chain = |head: &str, repeat: &str, tail: &str| {
            let prefix = format!("fn f(a: u32) -> u32 {{\n    var v = a;\n    let y = {head}");
            let suffix = format!("{tail};\n    return y;\n}}\n");
            let n = (MAX_SOURCE_BYTES - prefix.len() - suffix.len()) / repeat.len();
            format!("{prefix}{}{suffix}", repeat.repeat(n))
        };
        for (what, source) in [
            ("~~~a", chain("", "~", "a")),
            ("!!!(a == 0u)", chain("u32(", "!", "(a == 0u))")),
            ("- - -a", chain("u32(", "- ", "i32(a))")),
            ("*&*&v", chain("", "*&", "v")),
            ("a+a+a", chain("a", "+a", "")),
        ] {
            assert!(source.len() <= MAX_SOURCE_BYTES && source.len() > MAX_SOURCE_BYTES - 4, "{what}");
            let t = std::time::Instant::now();
            let result = validate(&source, "chain.wgsl");
            let outcome = result.as_ref().map(|_| "valid".to_string()).unwrap_or_else(|e| e.to_string());
            println!(
                "{what}: {} bytes in {:.3} s: {}",
                source.len(),
                t.elapsed().as_secs_f64(),
                &outcome[..outcome.len().min(200)]
            );
            assert!(result.is_ok(), "{what}: {outcome}");
        }
    }
}
