//! Validation as a browser would do it: each stage compiled by glslang (the Khronos reference
//! compiler, vendored by the `glslang` crate so no system package is needed) as GLSL ES — 1.00 under
//! WebGL 1's limits (GLSL ES 1.00, Appendix A: `for` loops with constant bounds only, no `while`,
//! uniform and varying arrays indexed by constant-index expressions), 3.00 as WebGL 2 takes it — and
//! the two stages linked, so a varying the vertex stage never declares is caught as a browser would.

use glslang::{
    Compiler, CompilerOptions, ShaderInput, ShaderMessage, ShaderSource, ShaderStage, SourceLanguage, Target,
};

use crate::problem::GlslProblem;
use crate::source::{Sources, Stage, StageSource};

/// The GLSL ES version a stage declares: `100` (also when it declares none) or `300 es`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Es100,
    Es300,
}

impl Version {
    /// The version `#version` declares in `text`; `Err` with what it says when it is neither.
    pub fn of(version: Option<&str>) -> Result<Version, String> {
        match version.map(|v| v.split_whitespace().collect::<Vec<_>>().join(" ")) {
            None => Ok(Version::Es100),
            Some(v) if v == "100" => Ok(Version::Es100),
            Some(v) if v == "300 es" => Ok(Version::Es300),
            Some(v) => Err(v),
        }
    }

    /// `1.00` or `3.00`, as the specifications name them.
    pub fn name(self) -> &'static str {
        match self {
            Version::Es100 => "GLSL ES 1.00",
            Version::Es300 => "GLSL ES 3.00",
        }
    }
}

/// One line of glslang's log: `ERROR: 0:12: 'x' : undeclared identifier` (string 0, line 12).
fn parse_log(log: &str) -> Vec<(u32, String)> {
    log.lines()
        .filter_map(|l| {
            let rest = l.strip_prefix("ERROR: ")?;
            let mut parts = rest.splitn(3, ':');
            let (_string, line) = (parts.next()?, parts.next()?);
            let line: u32 = line.trim().parse().ok()?;
            Some((line, parts.next()?.trim().to_string()))
        })
        .collect()
}

/// Problems from a glslang log of `source`, each at its line in the student's file; lines glslang
/// gives no place for (a link error) become one problem of the whole submission.
fn problems_of(log: &str, source: &StageSource, version: Version) -> Vec<GlslProblem> {
    let mut problems: Vec<GlslProblem> = parse_log(log)
        .into_iter()
        .filter(|(_, message)| !message.contains("compilation errors"))
        .map(|(line, message)| {
            GlslProblem::new("es", source.place_of_line(line.max(1)))
                .arg("stage", source.stage.name())
                .arg("version", version.name())
                .arg("message", message)
                .detail(log.trim())
        })
        .collect();
    if problems.is_empty() && !log.trim().is_empty() {
        let message = log.lines().find(|l| l.starts_with("ERROR")).unwrap_or(log.trim()).trim();
        problems.push(
            GlslProblem::whole("es-whole", &source.file)
                .arg("stage", source.stage.name())
                .arg("version", version.name())
                .arg("message", message.trim_start_matches("ERROR:").trim())
                .detail(log.trim()),
        );
    }
    problems
}

/// Compiles both stages as GLSL ES `version` and links them: every error, at its place.
pub fn validate(sources: &Sources, versions: [Version; 2]) -> Vec<GlslProblem> {
    let Some(compiler) = Compiler::acquire() else {
        return vec![GlslProblem::whole("es-unavailable", sources.file())];
    };
    let options = CompilerOptions {
        source_language: SourceLanguage::GLSL,
        target: Target::None(None),
        version_profile: None,
        messages: ShaderMessage::DEFAULT,
    };
    let mut problems = Vec::new();
    let mut shaders = Vec::new();
    for (stage, version) in [Stage::Vertex, Stage::Fragment].into_iter().zip(versions) {
        let source = sources.stage(stage);
        let text = ShaderSource::from(source.text.as_str());
        let mut limits = glslang::limits::ResourceLimits::default();
        if version == Version::Es100 {
            let l = limits.compiler_limits_mut();
            l.non_inductive_for_loops = false;
            l.while_loops = false;
            l.do_while_loops = false;
            l.general_uniform_indexing = false;
            l.general_attribute_matrix_vector_indexing = false;
            l.general_varying_indexing = false;
            l.general_sampler_indexing = false;
            l.general_variable_indexing = false;
            l.general_constant_matrix_vector_indexing = false;
        }
        let kind = match stage {
            Stage::Vertex => ShaderStage::Vertex,
            Stage::Fragment => ShaderStage::Fragment,
        };
        let input =
            match ShaderInput::new_with_limits(&text, &limits, kind, &options, None::<&[(&str, Option<&str>)]>, None) {
                Ok(input) => input,
                Err(e) => {
                    problems.push(
                        GlslProblem::whole("es-whole", &source.file)
                            .arg("stage", stage.name())
                            .arg("version", version.name())
                            .arg("message", e.to_string()),
                    );
                    continue;
                }
            };
        match compiler.create_shader(input) {
            Ok(shader) => shaders.push(shader),
            Err(glslang::error::GlslangError::ParseError(log)) => {
                problems.extend(problems_of(&log.log, source, version))
            }
            Err(e) => problems.push(
                GlslProblem::whole("es-whole", &source.file)
                    .arg("stage", stage.name())
                    .arg("version", version.name())
                    .arg("message", e.to_string()),
            ),
        }
    }
    if problems.is_empty() && shaders.len() == 2 {
        let mut program = compiler.create_program();
        for s in &shaders {
            program.add_shader(s);
        }
        if let Err(e) = program.link() {
            let log = match e {
                glslang::error::GlslangError::LinkError(log) => log.log,
                other => other.to_string(),
            };
            let message = log.lines().find(|l| l.starts_with("ERROR")).unwrap_or(log.trim()).trim();
            problems.push(
                GlslProblem::whole("es-link", sources.file())
                    .arg("message", message.trim_start_matches("ERROR:").trim())
                    .detail(log.trim()),
            );
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glslangs_log_lines_give_their_line() {
        let log = "ERROR: 0:12: 'x' : undeclared identifier \nERROR: 1 compilation errors.  No code generated.\n";
        assert_eq!(parse_log(log)[0], (12, "'x' : undeclared identifier".to_string()));
    }
}
