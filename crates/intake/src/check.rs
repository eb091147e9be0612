//! Stages 2 and 3: naga parses and validates the submission, then the static checks and the contract's
//! interface are held to it — all before any pipeline is built, so wgpu's own messages never reach a
//! student for something these checks can explain. Every problem is listed at once.

use outcome::{Lang, Message, Problem, Stage, Text};

/// The validated module, or every problem that rejects it.
pub fn check(file: &str, source: &str, lang: Lang) -> Result<shaders::Validated, Vec<Problem>> {
    let validated = shaders::validate(source, file).map_err(|e| vec![validate_problem(file, &e, lang)])?;
    let mut problems: Vec<Problem> = shaders::lint(&validated)
        .into_iter()
        .map(|p| {
            let location = p.location().clone();
            let message = lint_message(file, &p);
            Problem {
                stage: Stage::Interface,
                message: Text::new(message, lang),
                location: Some(location),
                detail: None,
            }
        })
        .collect();
    for p in shaders::check_interface(&shaders::interface(&validated.module)) {
        let message = interface_message(file, &p);
        problems.push(Problem {
            stage: Stage::Interface,
            message: Text::new(message, lang),
            location: None,
            detail: None,
        });
    }
    if problems.is_empty() {
        Ok(validated)
    } else {
        Err(problems)
    }
}

/// `lint-{id}`: the problem's fields ([`shaders::LintProblem::args`]) as arguments, with `file`,
/// `line`, `column` and `problem` (the id).
fn lint_message(file: &str, p: &shaders::LintProblem) -> Message {
    let at = p.location();
    let message = Message::new(format!("lint-{}", p.id()))
        .arg("file", file)
        .arg("line", at.line)
        .arg("column", at.column)
        .arg("problem", p.id());
    p.args().into_iter().fold(message, |m, (name, value)| m.arg(name, value.as_str()))
}

/// A stage as a message argument: `vertex`, `fragment`, `compute` or `other`.
fn stage_name(stage: shaders::Stage) -> &'static str {
    match stage {
        shaders::Stage::Vertex => "vertex",
        shaders::Stage::Fragment => "fragment",
        shaders::Stage::Compute => "compute",
        shaders::Stage::Other => "other",
    }
}

/// `interface-{id}`: the problem's fields as arguments, with `file` and `problem` (the id). An absent
/// field is `none` (a Fluent selector), a stage is [`stage_name`].
fn interface_message(file: &str, p: &shaders::InterfaceProblem) -> Message {
    use shaders::InterfaceProblem as P;
    let message = Message::new(format!("interface-{}", p.id())).arg("file", file).arg("problem", p.id());
    let uniform = |message: Message, group: &u32, binding: &u32, block: &str| {
        message.arg("group", group.to_string()).arg("binding", binding.to_string()).arg("block", block)
    };
    // The lecture's words for the field, from the contract's comments: `none` (a Fluent selector) when it has none.
    let meaning = p.meaning().unwrap_or("none");
    match p {
        P::MissingEntryPoint { name, stage } => message.arg("name", name.as_str()).arg("stage", stage_name(*stage)),
        P::WrongStage { name, expected, found } => {
            message.arg("name", name.as_str()).arg("expected", stage_name(*expected)).arg("found", stage_name(*found))
        }
        P::MissingUniform { group, binding, block } => uniform(message, group, binding, block),
        P::NotUniform { group, binding, block, found } => {
            uniform(message, group, binding, block).arg("found", found.as_str())
        }
        P::WrongLayout { group, binding, block, detail } => {
            uniform(message, group, binding, block).arg("detail", detail.as_str())
        }
        P::UnexpectedBinding { group, binding, type_name } => {
            message.arg("group", group.to_string()).arg("binding", binding.to_string()).arg("type", type_name.as_str())
        }
        P::MissingAttribute { location, attribute } => {
            message.arg("location", location.to_string()).arg("attribute", attribute.as_str())
        }
        P::WrongAttributeType { location, attribute, found } => message
            .arg("location", location.to_string())
            .arg("attribute", attribute.as_str())
            .arg("found", found.as_str()),
        P::UnexpectedAttribute { location, type_name } => {
            message.arg("location", location.to_string()).arg("type", type_name.as_str())
        }
        P::MissingClipPosition => message,
        P::VaryingMismatch { location, fragment, vertex } => message
            .arg("location", location.to_string())
            .arg("fragment", fragment.as_str())
            .arg("vertex", vertex.as_deref().unwrap_or("none")),
        P::WrongColourOutput { found } => message.arg("found", found.as_deref().unwrap_or("none")),
        P::WrongMemberName { group, binding, block, offset, expected, found, found_belongs_at } => {
            uniform(message, group, binding, block)
                .arg("offset", offset.to_string())
                .arg("expected", expected.as_str())
                .arg("found", found.as_str())
                .arg("found-belongs-at", found_belongs_at.map_or("none".to_string(), |at| at.to_string()))
                .arg("meaning", meaning)
        }
        P::WrongMemberType { group, binding, block, member, expected, found } => {
            uniform(message, group, binding, block)
                .arg("member", member.as_str())
                .arg("expected", expected.as_str())
                .arg("found", found.as_str())
                .arg("meaning", meaning)
        }
        P::UniformNotBound { group, binding, block, name, kind } => {
            let variable = p.contract_variable().unwrap_or(name);
            uniform(message, group, binding, block)
                .arg("block-lowercase", block.to_lowercase())
                .arg("name", name.as_str())
                .arg("kind", kind.as_str())
                .arg("variable", variable)
        }
        P::ColourAtWrongLocation { location, type_name } => {
            message.arg("location", location.to_string()).arg("type", type_name.as_str())
        }
    }
}

fn validate_problem(file: &str, error: &shaders::ShaderError, lang: Lang) -> Problem {
    let diagnostic = error.to_string();
    // naga's first line, then its causes (the lines it starts with `=`): the cause is what to fix.
    let mut lines = diagnostic.lines().map(str::trim).filter(|l| !l.is_empty());
    let mut what = lines.next().unwrap_or("").trim_start_matches("error:").trim().to_string();
    for cause in lines.filter_map(|l| l.strip_prefix('=')) {
        what = format!("{what}: {}", cause.trim());
    }
    let at = match error {
        shaders::ShaderError::Parse { location, .. } | shaders::ShaderError::Validation { location, .. } => {
            location.clone()
        }
        _ => None,
    };
    let (message, location) = match (error, at) {
        (shaders::ShaderError::TooLarge { bytes, limit, .. }, _) => (
            Message::new("validate-too-large")
                .arg("file", file)
                .arg("bytes", *bytes as f64)
                .arg("limit", *limit as f64),
            None,
        ),
        (_, Some(at)) => (
            Message::new("validate-error")
                .arg("file", file)
                .arg("line", at.line)
                .arg("column", at.column)
                .arg("what", what),
            Some(at),
        ),
        (_, None) => (Message::new("validate-error-nowhere").arg("file", file).arg("what", what), None),
    };
    Problem { stage: Stage::Validate, message: Text::new(message, lang), location, detail: Some(diagnostic) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_syntax_error_is_located_with_its_line() {
        let source = "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    return vec4<f32>(1.0)\n}\n";
        let problems = check("student.wgsl", source, Lang::En).unwrap_err();
        assert_eq!(problems.len(), 1);
        let p = &problems[0];
        assert_eq!(p.stage, Stage::Validate);
        let at = p.location.as_ref().expect("a location");
        assert!(at.line == 3 || at.line == 4, "{at:?}");
        assert!(p.message.text.starts_with(&format!("student.wgsl:{}:", at.line)), "{}", p.message.text);
    }

    #[test]
    fn every_interface_problem_is_listed_before_any_pipeline() {
        // Valid WGSL with no entry points and no bindings: the contract explains all of it.
        let problems = check("empty.wgsl", "// nothing yet\nfn f() {}\n", Lang::En).unwrap_err();
        let ids: Vec<&str> = problems.iter().map(|p| p.message.message.id.as_str()).collect();
        assert!(ids.iter().all(|id| id.starts_with("interface-")), "{ids:?}");
        let text: Vec<&str> = problems.iter().map(|p| p.message.text.as_str()).collect();
        assert!(text.iter().any(|t| t.contains("@vertex fn vs_main")), "{text:#?}");
        assert!(text.iter().any(|t| t.contains("@fragment fn fs_main")), "{text:#?}");
        assert!(text.iter().any(|t| t.contains("Material")), "{text:#?}");
    }

    #[test]
    fn the_model_answers_pass_both_stages() {
        for (path, source) in
            [(shaders::GOURAUD_PATH, shaders::GOURAUD_WGSL), (shaders::PHONG_PATH, shaders::PHONG_WGSL)]
        {
            assert!(check(path, source, Lang::En).is_ok(), "{path}");
        }
    }
}
