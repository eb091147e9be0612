//! The project's GLSL ES model answers translate into modules that follow the WGSL student contract.

use std::path::Path;

use glsl::defaults::Substitution;
use glsl::{front_end_as, Profile, Sources, Stage, StageSource};

fn pair(dir: &str, model: &str) -> Sources {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders/glsl").join(dir);
    let read = |stage: Stage, ext: &str| {
        let path = root.join(format!("{model}.{ext}"));
        StageSource::file(stage, &path.display().to_string(), std::fs::read_to_string(&path).unwrap())
    };
    Sources { vertex: read(Stage::Vertex, "vert"), fragment: read(Stage::Fragment, "frag") }
}

#[test]
fn every_model_answer_translates_into_the_contract() {
    for profile in glsl::profile::INTERFACES {
        let dir = profile.name();
        for model in ["gouraud", "phong"] {
            let sources = pair(dir, model);
            // The book's positional interfaces are never recognised: they must be named.
            let named = matches!(profile, Profile::BookPoint | Profile::BookPointObject).then(|| profile.interface());
            let translated = front_end_as(&sources, named).unwrap_or_else(|p| panic!("{dir}/{model}: {p:#?}"));
            assert_eq!(translated.interface.name, profile.name(), "{dir}/{model}");
            // Each declares the uniforms of its interface its lesson uses: graded with its
            // interface's own rule only (what the interface has no name for).
            use Substitution::*;
            let own: &[_] = match profile {
                Profile::BookPoint | Profile::BookPointObject => &[Attenuation],
                Profile::WebglFundamentals => &[MaterialAmbient, LightAmbient, Attenuation],
                _ => &[],
            };
            assert_eq!(translated.substitutions, own, "{dir}/{model}");
            let validated = shaders::validate(&translated.wgsl, "translated.wgsl")
                .unwrap_or_else(|e| panic!("{dir}/{model}: {e}\n{}", translated.wgsl));
            let problems = shaders::check_interface(&shaders::interface(&validated.module));
            assert!(problems.is_empty(), "{dir}/{model}: {problems:?}\n{}", translated.wgsl);
            assert!(shaders::lint(&validated).is_empty(), "{dir}/{model}");
        }
    }
}

#[test]
fn every_model_answer_translates_in_every_reflection_model_with_its_interfaces_rule() {
    for answer in &glsl::answers::ANSWERS {
        let named = Some(answer.profile.interface());
        let phong = front_end_as(&answer.sources(), named).unwrap();
        for reflection in [scene::ReflectionModel::Lambert, scene::ReflectionModel::BlinnPhong] {
            let sources = answer.sources_in(reflection).expect("its edits apply");
            let translated =
                front_end_as(&sources, named).unwrap_or_else(|p| panic!("{} ({reflection}): {p:#?}", answer.name));
            assert_eq!(translated.substitutions, phong.substitutions, "{} ({reflection})", answer.name);
            let validated = shaders::validate(&translated.wgsl, "translated.wgsl")
                .unwrap_or_else(|e| panic!("{} ({reflection}): {e}\n{}", answer.name, translated.wgsl));
            assert!(shaders::lint(&validated).is_empty(), "{} ({reflection})", answer.name);
        }
    }
}

/// `shaders/glsl/contract.glsl` (what students read) names exactly the uniforms of the book's
/// interfaces and the lights one, with a type each accepts: the document and the checker cannot drift
/// apart. (The other built-ins are documented by their files in `interfaces/`.)
const BOOK: [Profile; 5] =
    [Profile::Book, Profile::BookPoint, Profile::BookPointObject, Profile::BookObjectCamera, Profile::Lights];

#[test]
fn the_glsl_contract_names_exactly_the_profiles_uniforms() {
    let mut named = std::collections::BTreeSet::new();
    for line in glsl::CONTRACT_GLSL.lines() {
        let code = line.trim_start_matches("//").trim();
        let Some(rest) = code.strip_prefix("uniform ") else { continue };
        let mut words = rest.split_whitespace();
        let (ty, name) = (words.next().unwrap(), words.next().unwrap());
        let name = name.trim_end_matches(';').split('[').next().unwrap();
        let in_some = BOOK.iter().any(|p| p.interface().uniform(name).is_some_and(|n| n.types.iter().any(|t| t == ty)));
        assert!(in_some, "contract.glsl declares `{ty} {name}`, which no profile accepts");
        named.insert(name.to_string());
    }
    for p in BOOK {
        for n in &p.interface().uniforms {
            assert!(named.contains(&n.name), "contract.glsl does not document {} of the {} profile", n.name, p.name());
        }
    }
}
