//! Stage 1 for GLSL ES: the files of a submission — an HTML page with `<script type="x-shader/…">`
//! elements, or a `.vert`/`.frag` pair — each read under the same limits as a WGSL file, and the two
//! stages taken out of them. Also the conversion of the GLSL front end's problems into the grader's.

use std::path::Path;

use glsl::pair::Kind;

use crate::Lang;
use outcome::message::Message;
use outcome::{Problem, Stage, Text};

use intake::read_submission;

/// Whether `path` names a GLSL ES submission (by its name: `.html`, `.vert`, `.fs`, …).
pub fn is_glsl(path: &Path) -> bool {
    glsl::pair::kind(path).is_some()
}

/// The grader's problem for one of the GLSL front end's: message `glsl-{id}` with its arguments
/// (line, column and count as numbers), at its place.
pub fn problem(p: &glsl::GlslProblem, lang: Lang) -> Problem {
    // The checks that protect a GPU speak for GLSL too: their messages are the WGSL ones (`lint-…`).
    let id = if p.id.starts_with("lint-") { p.id.clone() } else { format!("glsl-{}", p.id) };
    let mut message = Message::new(id);
    for (name, value) in &p.args {
        message = match (name.as_str(), value.parse::<f64>()) {
            ("line" | "column" | "count", Ok(n)) => message.arg(name, n),
            // What an interface's name holds, in the student's language.
            ("meaning", _) => {
                let (id, args) = glsl::interface::Meaning::decode(value);
                let meaning =
                    args.into_iter().fold(Message::new(format!("glsl-meaning-{id}")), |m, (k, v)| m.arg(k, v));
                message.arg(name, outcome::Localizer::get(lang).render(&meaning))
            }
            _ => message.arg(name, value.as_str()),
        };
    }
    let stage = match p.id.as_str() {
        id if id.starts_with("html-") || id.starts_with("pair-") => Stage::Read,
        "es"
        | "es-expected-semicolon"
        | "es-whole"
        | "es-link"
        | "es-unavailable"
        | "nul"
        | "version"
        | "version-mismatch"
        | "no-main"
        | "translate"
        | "translate-internal"
        | "translation-too-large" => Stage::Validate,
        _ => Stage::Interface,
    };
    Problem { stage, message: Text::new(message, lang), location: p.at.clone(), detail: p.detail.clone() }
}

/// Reads the GLSL ES submission at `path`: an HTML page, or one file of a pair (its partner beside it).
pub fn read_glsl(path: &Path, max_bytes: u64, model: &str, lang: Lang) -> Result<glsl::Sources, Vec<Problem>> {
    let read = |p: &Path| read_submission(p, max_bytes, model, lang).map_err(|e| vec![*e]);
    match glsl::pair::kind(path) {
        Some(Kind::Html) => {
            let page = read(path)?;
            glsl::html::extract(&page.file, &page.source)
                .map_err(|problems| problems.iter().map(|p| problem(p, lang)).collect())
        }
        Some(Kind::Stage(stage)) => {
            let other = glsl::pair::partner(path).unwrap_or_else(|| path.to_path_buf());
            let other_stage = match stage {
                glsl::Stage::Vertex => glsl::Stage::Fragment,
                glsl::Stage::Fragment => glsl::Stage::Vertex,
            };
            if !other.exists() {
                let p = glsl::GlslProblem::whole("pair-missing", &path.display().to_string())
                    .arg("partner", other.display().to_string())
                    .arg("stage", other_stage.name());
                return Err(vec![problem(&p, lang)]);
            }
            let (this, that) = (read(path)?, read(&other)?);
            let as_stage = |stage, s: intake::SourceFile| glsl::StageSource::file(stage, &s.file, s.source);
            let (this, that) = (as_stage(stage, this), as_stage(other_stage, that));
            Ok(match stage {
                glsl::Stage::Vertex => glsl::Sources { vertex: this, fragment: that },
                glsl::Stage::Fragment => glsl::Sources { vertex: that, fragment: this },
            })
        }
        // Not a GLSL file's name: nothing to pair it with.
        None => {
            let p = glsl::GlslProblem::whole("pair-missing", &path.display().to_string())
                .arg("partner", "(a .vert or .frag file)")
                .arg("stage", "fragment");
            Err(vec![problem(&p, lang)])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every name of every interface says what it holds in every language, and a problem about it says
    /// so in the student's (the meanings were English text in every language before).
    #[test]
    fn every_name_of_every_interface_has_its_meaning_in_every_language() {
        use glsl::interface::{Role, Sign, Space, Variable};
        // Every role in every space, sign and shape an interface file may give it.
        for role in Role::ALL {
            for space in [Space::Object, Space::Eye, Space::World] {
                for sign in [Sign::Travels, Sign::Towards] {
                    for (types, array) in role
                        .types()
                        .iter()
                        .map(|t| (vec![t.to_string()], None))
                        .chain([(vec![role.types()[0].to_string()], Some(4))])
                    {
                        let v = Variable { name: "x".into(), role, space, sign, types, array };
                        let m = v.meaning();
                        for lang in Lang::ALL {
                            let l = outcome::Localizer::get(lang);
                            assert!(l.has(&format!("glsl-meaning-{}", m.id)), "{} is missing in {}", m.id, lang.tag());
                            let p = glsl::GlslProblem::whole("uniform-type", "s.vert")
                                .arg("name", "x")
                                .arg("declared", "float")
                                .arg("expected", v.expected())
                                .arg("meaning", m.encode())
                                .arg("profile", "mine")
                                .arg("line", "1")
                                .arg("column", "1");
                            let text = problem(&p, lang).message.text;
                            assert!(
                                !text.contains('{') && !text.contains("glsl-"),
                                "{role:?} {space:?} {sign:?}: {text}"
                            );
                        }
                    }
                }
            }
        }
        let l = outcome::Localizer::get(Lang::PtBr);
        let meaning =
            Message::new("glsl-meaning-light-direction").arg("space", "world").arg("sign", "towards").arg("each", "no");
        assert_eq!(l.render(&meaning), "a direção que aponta para a luz, espaço do mundo");
        let p = glsl::GlslProblem::whole("uniform-type", "s.vert")
            .arg("name", "uMVMatrix")
            .arg("declared", "mat3")
            .arg("expected", "mat4")
            .arg("meaning", "model-view")
            .arg("profile", "book")
            .arg("line", "3")
            .arg("column", "14");
        let text = problem(&p, Lang::PtBr).message.text;
        assert!(text.contains("(M, a matriz modelview: do espaço do objeto ao espaço do olho)"), "{text}");
    }
}
