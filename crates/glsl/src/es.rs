//! Validation as a browser would do it: each stage compiled by glslang (the Khronos reference
//! compiler, vendored by the `glslang` crate so no system package is needed) as GLSL ES — 1.00 under
//! WebGL 1's limits (GLSL ES 1.00, Appendix A: `for` loops with constant bounds only, no `while`,
//! uniform and varying arrays indexed by constant-index expressions), 3.00 as WebGL 2 takes it — and
//! the two stages linked, so a varying the vertex stage never declares is caught as a browser would.

use glslang::error::GlslangError;
use glslang::{
    Compiler, CompilerOptions, Shader, ShaderInput, ShaderMessage, ShaderSource, ShaderStage, SourceLanguage, Target,
};

use crate::problem::GlslProblem;
use crate::semicolon::{missing_semicolon, statement_before};
use crate::source::{blank_line_directives, LineDirective, Sources, Stage, StageSource};
use crate::tokens::{tokenize, Kind, Token};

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

/// glslang's message without its empty token quote: `'' :  syntax error, …` → `syntax error, …`
/// (a message naming a token, `'x' : undeclared identifier`, keeps it).
fn without_empty_quote(message: &str) -> &str {
    match message.strip_prefix("''").map(str::trim_start) {
        Some(rest) => rest.strip_prefix(':').unwrap_or(rest).trim_start(),
        None => message,
    }
}

/// The messages of a glslang log, each at its line, without glslang's closing remarks (`1 compilation
/// errors.`, `compilation terminated`), which are no problem of their own.
fn errors_of(log: &str) -> Vec<(u32, String)> {
    parse_log(log)
        .into_iter()
        .map(|(line, message)| (line, without_empty_quote(&message).to_string()))
        .filter(|(_, message)| !message.contains("compilation errors") && message != "compilation terminated")
        .collect()
}

/// Problems from a glslang log of `source`, each at its line in the student's file; lines glslang
/// gives no place for (a link error) become one problem of the whole submission. `source.text` is what
/// glslang compiled (its `#line` directives blanked), so glslang's lines are the file's.
fn problems_of(log: &str, source: &StageSource, version: Version) -> Vec<GlslProblem> {
    let tokens: Vec<Token> = tokenize(&source.text).into_iter().filter(|t| t.kind != Kind::Directive).collect();
    let mut problems: Vec<GlslProblem> = errors_of(log)
        .into_iter()
        .map(|(line, message)| {
            let line_start = source.offset_of_line(line.max(1));
            let problem = match missing_semicolon(&message, &source.text, &tokens, line_start) {
                Some(k) => GlslProblem::new("es-expected-semicolon", source.place(tokens[k].end))
                    .arg("stage", source.stage.name())
                    .arg("version", version.name())
                    .arg("after", statement_before(&source.text, &tokens, k)),
                None => GlslProblem::new("es", source.place_of_line(line.max(1)))
                    .arg("stage", source.stage.name())
                    .arg("version", version.name())
                    .arg("message", message),
            };
            problem.detail(log.trim())
        })
        .collect();
    if problems.is_empty() && !log.trim().is_empty() {
        let message = log.lines().find(|l| l.starts_with("ERROR")).unwrap_or(log.trim()).trim();
        problems.push(
            GlslProblem::whole("es-whole", &source.file)
                .arg("stage", source.stage.name())
                .arg("version", version.name())
                .arg("message", without_empty_quote(message.trim_start_matches("ERROR:").trim()))
                .detail(log.trim()),
        );
    }
    problems
}

/// The resource limits of a stage of `version`: WebGL 1's for GLSL ES 1.00 (Appendix A).
fn limits(version: Version) -> glslang::limits::ResourceLimits {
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
    limits
}

/// glslang's verdict on `text` as a `stage` shader of `version`.
fn compile(
    compiler: &'static Compiler,
    text: &str,
    stage: Stage,
    version: Version,
) -> Result<Shader<'static>, GlslangError> {
    let options = CompilerOptions {
        source_language: SourceLanguage::GLSL,
        target: Target::None(None),
        version_profile: None,
        messages: ShaderMessage::DEFAULT,
    };
    let source = ShaderSource::from(text);
    let limits = limits(version);
    let kind = match stage {
        Stage::Vertex => ShaderStage::Vertex,
        Stage::Fragment => ShaderStage::Fragment,
    };
    let input = ShaderInput::new_with_limits(&source, &limits, kind, &options, None::<&[(&str, Option<&str>)]>, None)?;
    compiler.create_shader(input)
}

/// At most this many `#line` directives of a stage are compiled on their own (a hostile file may hold
/// thousands; one a browser rejects is enough to reject the stage).
const MAX_LINE_PROBES: usize = 16;

/// The problems of the `#line` directives blanked out of `source` (see
/// [`crate::source::blank_line_directives`]), at their own lines. Each that is more than one or two
/// plain numbers (or that stands before `#version`) is compiled on its own, with the stage's
/// `#version`, and what glslang says of it is what a browser would. Not judged: a directive whose
/// numbers come from macros (`#line BASE`: the macros are not in that compile) and one inside
/// `#if`/`#ifdef` (which may be skipped); their numbers change no location of the grader's anyway.
fn line_directive_problems(
    compiler: &'static Compiler,
    source: &StageSource,
    directives: &[&LineDirective],
    es_version: Version,
) -> Vec<GlslProblem> {
    let text = &source.text;
    let other_directives: Vec<(usize, &str)> = tokenize(text)
        .into_iter()
        .filter(|t| t.kind == Kind::Directive)
        .map(|t| (t.start, t.text(text).trim_start_matches(['#', ' ', '\t'])))
        .collect();
    let version = other_directives.iter().find(|(_, d)| d.starts_with("version"));
    // How deep in `#if`/`#ifdef`/`#ifndef` a directive stands, counted along the (sorted) directives.
    let (mut depth, mut seen) = (0i64, 0);
    let mut probes = 0;
    for d in directives {
        let arguments = d.arguments();
        let words = tokenize(arguments);
        let plain = (1..=2).contains(&words.len())
            && words.iter().all(|t| t.kind == Kind::Number && t.end - t.start <= 9)
            && words.iter().all(|t| t.text(arguments).bytes().all(|b| b.is_ascii_digit()));
        // Identifiers outside a quoted file name are macros (or undefined ones).
        let unquoted: String = arguments.split('"').step_by(2).collect::<Vec<_>>().join(" ");
        let macros = tokenize(&unquoted).iter().any(|t| t.kind == Kind::Identifier);
        // Before `#version`, even a plain `#line` is something before it, which GLSL ES forbids.
        let before_version = version.is_some_and(|(start, _)| d.at < *start);
        for (_, other) in other_directives[seen..].iter().take_while(|(start, _)| *start < d.at) {
            seen += 1;
            match other.split(|c: char| !c.is_ascii_alphanumeric()).next().unwrap_or_default() {
                "if" | "ifdef" | "ifndef" => depth += 1,
                "endif" => depth -= 1,
                _ => {}
            }
        }
        if (plain && !before_version) || macros || depth > 0 {
            continue;
        }
        if probes == MAX_LINE_PROBES {
            break;
        }
        probes += 1;
        let version_line = version.map(|(_, v)| format!("#{v}\n")).unwrap_or_default();
        let probe =
            if before_version { format!("{}\n{version_line}", d.text) } else { format!("{version_line}{}\n", d.text) };
        let log = match compile(compiler, &probe, source.stage, es_version) {
            Ok(_) => continue,
            Err(GlslangError::ParseError(log)) => log.log,
            Err(e) => e.to_string(),
        };
        // glslang numbered the probe's lines: its log says the directive's own line instead.
        let line = text[..d.at].matches('\n').count() + 1;
        let log: String = log
            .lines()
            .map(|l| {
                match l
                    .strip_prefix("ERROR: ")
                    .and_then(|r| r.split_once(':'))
                    .and_then(|(s, r)| Some((s, r.split_once(':')?.1)))
                {
                    Some((string, rest)) => format!("ERROR: {string}:{line}:{rest}\n"),
                    None => format!("{l}\n"),
                }
            })
            .collect();
        let problems: Vec<GlslProblem> = errors_of(&log)
            .into_iter()
            .map(|(_, message)| {
                GlslProblem::new("es", source.place(d.at))
                    .arg("stage", source.stage.name())
                    .arg("version", es_version.name())
                    .arg("message", message)
                    .detail(log.trim())
            })
            .collect();
        if !problems.is_empty() {
            return problems;
        }
    }
    Vec::new()
}

/// Compiles both stages as GLSL ES `version` and links them: every error, at its place.
pub fn validate(sources: &Sources, versions: [Version; 2]) -> Vec<GlslProblem> {
    let Some(compiler) = Compiler::acquire() else {
        return vec![GlslProblem::whole("es-unavailable", sources.file())];
    };
    let mut problems = Vec::new();
    let mut shaders = Vec::new();
    for (stage, version) in [Stage::Vertex, Stage::Fragment].into_iter().zip(versions) {
        let source = sources.stage(stage);
        // A stage built by hand (not by `StageSource::file` or `within`) may still hold `#line`s.
        let blanked;
        let source = match blank_line_directives(&source.text) {
            (_, found) if found.is_empty() => source,
            (text, found) => {
                let mut s = source.clone();
                s.text = text;
                s.line_directives.extend(found);
                blanked = s;
                &blanked
            }
        };
        let mut directives: Vec<&LineDirective> = source.blanked_line_directives().collect();
        directives.sort_by_key(|d| d.at);
        directives.dedup_by_key(|d| d.at);
        problems.extend(line_directive_problems(compiler, source, &directives, version));
        match compile(compiler, &source.text, stage, version) {
            Ok(shader) => shaders.push(shader),
            Err(GlslangError::ParseError(log)) => problems.extend(problems_of(&log.log, source, version)),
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
                GlslangError::LinkError(log) => log.log,
                other => other.to_string(),
            };
            let message = log.lines().find(|l| l.starts_with("ERROR")).unwrap_or(log.trim()).trim();
            problems.push(
                GlslProblem::whole("es-link", sources.file())
                    .arg("message", without_empty_quote(message.trim_start_matches("ERROR:").trim()))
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
