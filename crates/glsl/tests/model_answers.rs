//! The project's GLSL ES model answers translate into modules that follow the WGSL student contract.

use std::path::Path;

use glsl::{front_end, Profile, Sources, Stage, StageSource};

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
    for (dir, profile) in [("book", Profile::Book), ("lights", Profile::Lights)] {
        for model in ["gouraud", "phong"] {
            let sources = pair(dir, model);
            let translated = front_end(&sources).unwrap_or_else(|p| panic!("{dir}/{model}: {p:#?}"));
            assert_eq!(translated.profile, profile, "{dir}/{model}");
            let validated = shaders::validate(&translated.wgsl, "translated.wgsl")
                .unwrap_or_else(|e| panic!("{dir}/{model}: {e}\n{}", translated.wgsl));
            let problems = shaders::check_interface(&shaders::interface(&validated.module));
            assert!(problems.is_empty(), "{dir}/{model}: {problems:?}\n{}", translated.wgsl);
            assert!(shaders::lint(&validated).is_empty(), "{dir}/{model}");
        }
    }
}

#[test]
#[ignore]
fn print_translation() {
    let t = front_end(&pair("book", "phong")).unwrap();
    println!("{}", t.wgsl);
}
