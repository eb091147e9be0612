//! The book's positional interfaces and the rule for what an interface leaves out: a bare
//! `vec3 uLightPosition` is never guessed, a named interface is used as named, and every undeclared
//! colour is the substitution the report names.

use glsl::answers::answer;
use glsl::defaults::{self, Substitution};
use glsl::profile::{Unexpressible, AMBIGUOUS};
use glsl::{front_end, front_end_as, Profile, Sources, Stage, StageSource};
use scene::ShadingModel;

fn pair(vertex: &str, fragment: &str) -> Sources {
    Sources {
        vertex: StageSource::file(Stage::Vertex, "s.vert", vertex.to_string()),
        fragment: StageSource::file(Stage::Fragment, "s.frag", fragment.to_string()),
    }
}

fn sources(profile: Profile, model: ShadingModel) -> Sources {
    let a = answer(profile, model);
    pair(a.vertex, a.fragment)
}

#[test]
fn a_bare_light_position_is_never_guessed() {
    for profile in [Profile::BookPoint, Profile::BookPointObject] {
        let problems = front_end(&sources(profile, ShadingModel::Phong)).expect_err("ambiguous");
        assert_eq!(problems.len(), 1, "{problems:#?}");
        assert_eq!(problems[0].id, AMBIGUOUS);
        assert!(problems[0].args.contains(&("name".into(), "uLightPosition".into())), "{problems:#?}");
    }
}

#[test]
fn a_named_interface_is_the_one_used() {
    for profile in [Profile::BookPoint, Profile::BookPointObject] {
        let t = front_end_as(&sources(profile, ShadingModel::Gouraud), Some(profile.interface()))
            .unwrap_or_else(|p| panic!("{p:#?}"));
        assert_eq!((t.interface.name.as_str(), t.named), (profile.name(), true));
        assert_eq!(t.substitutions, [Substitution::Attenuation], "the book's positional light has no attenuation");
        assert!(t.notes.iter().any(|n| n.id == "default-attenuation"), "{:#?}", t.notes);
    }
    // Recognised, not named: the book's directional interface.
    let t = front_end(&sources(Profile::Book, ShadingModel::Phong)).unwrap_or_else(|p| panic!("{p:#?}"));
    assert_eq!((t.interface.name.as_str(), t.named), ("book", false));
    assert!(t.substitutions.is_empty());
    // Named against its declarations: the names are held to the named interface.
    let problems = front_end_as(&sources(Profile::Book, ShadingModel::Phong), Some(Profile::BookPoint.interface()))
        .expect_err("uLightDirection is not book-point's");
    assert!(problems.iter().all(|p| p.id.starts_with("unknown-uniform")), "{problems:#?}");
    assert!(problems.iter().any(|p| p.args.contains(&("name".into(), "uLightDirection".into()))));
}

/// The lights profile's `vec4 uLightPosition[4]` is still recognised as it was.
#[test]
fn the_lights_array_is_still_the_lights_interface() {
    let t = front_end(&sources(Profile::Lights, ShadingModel::Phong)).unwrap_or_else(|p| panic!("{p:#?}"));
    assert_eq!(t.interface.name, "lights");
    assert!(t.substitutions.is_empty());
}

/// The book's Lambert example (chapter 3, Gouraud): one directional light, the diffuse term only, no
/// ambient and no specular uniform at all.
const BOOK_LAMBERT_VERT: &str = "attribute vec3 aVertexPosition;
attribute vec3 aVertexNormal;
uniform mat4 uMVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNMatrix;
uniform vec3 uLightDirection;
uniform vec4 uLightDiffuse;
uniform vec4 uMaterialDiffuse;
varying vec4 vFinalColor;
void main(void) {
    vec3 N = normalize(vec3(uNMatrix * vec4(aVertexNormal, 1.0)));
    vec3 L = normalize(uLightDirection);
    float lambertTerm = max(dot(N, -L), 0.0);
    vFinalColor = uMaterialDiffuse * uLightDiffuse * lambertTerm;
    vFinalColor.a = 1.0;
    gl_Position = uPMatrix * uMVMatrix * vec4(aVertexPosition, 1.0);
}
";
const BOOK_LAMBERT_FRAG: &str = "precision highp float;
varying vec4 vFinalColor;
void main(void) { gl_FragColor = vFinalColor; }
";

#[test]
fn every_undeclared_colour_is_a_named_substitution() {
    let t = front_end(&pair(BOOK_LAMBERT_VERT, BOOK_LAMBERT_FRAG)).unwrap_or_else(|p| panic!("{p:#?}"));
    assert_eq!(t.interface.name, "book");
    assert_eq!(
        t.substitutions,
        [
            Substitution::MaterialAmbient,
            Substitution::MaterialSpecular,
            Substitution::LightAmbient,
            Substitution::LightSpecular
        ]
    );
    let notes: Vec<&str> = t.notes.iter().map(|n| n.id.as_str()).collect();
    assert_eq!(
        notes,
        ["default-material-ambient", "default-material-specular", "default-light-ambient", "default-light-specular"]
    );
    // A declaration in either stage counts: uLightAmbient declared in the fragment stage only.
    let fragment = BOOK_LAMBERT_FRAG.replace("varying", "uniform vec4 uLightAmbient;\nvarying");
    let t = front_end(&pair(BOOK_LAMBERT_VERT, &fragment)).unwrap_or_else(|p| panic!("{p:#?}"));
    assert!(!t.substitutions.contains(&Substitution::LightAmbient), "{:?}", t.substitutions);
}

fn catalog_frame(name: &str) -> scene::Frame {
    let (_, s) = scene::builtin_catalog()
        .expect("the catalog loads")
        .into_iter()
        .find(|(path, _)| path.file_stem().is_some_and(|n| n == name))
        .unwrap_or_else(|| panic!("{name} is a catalog scene"));
    s.frame().expect("it resolves")
}

#[test]
fn substitutions_set_the_values_the_rule_states() {
    let frame = catalog_frame("near-cube");
    let lighting = &frame.uniforms.lighting;
    assert_eq!(lighting.lights[0].attenuation, [1.0, 0.2, 0.4], "the scene as written");
    let set = defaults::apply(&Substitution::ALL, &frame);
    let (m, l) = (&set.uniforms.material, &set.uniforms.lighting);
    assert_eq!((m.ambient, m.diffuse, m.specular), ([1.0; 3], [1.0; 3], [1.0; 3]));
    assert_eq!(l.ambient, [0.0; 3]);
    for light in &l.lights {
        assert_eq!((light.diffuse, light.specular, light.attenuation), ([1.0; 3], [1.0; 3], [1.0, 0.0, 0.0]));
    }
    // What the rule does not name is the scene's.
    assert_eq!(m.shininess, frame.uniforms.material.shininess);
    assert_eq!(l.lights[0].position, lighting.lights[0].position);
    assert_eq!(set.uniforms.transforms, frame.uniforms.transforms);
    assert_ne!(set.content_hash(), frame.content_hash(), "a cache tells the two apart");
    assert_eq!(defaults::apply(&[], &frame), frame);
}

#[test]
fn each_interface_draws_the_scenes_its_lights_can_light() {
    let positional = catalog_frame("near-cube");
    let directional = catalog_frame("directional-one");
    let unlit = catalog_frame("ambient-only");
    let many = catalog_frame("four-lights");
    for p in [Profile::BookPoint, Profile::BookPointObject] {
        assert_eq!(p.interface().expresses(&positional), Ok(()));
        assert_eq!(p.interface().expresses(&directional), Err(Unexpressible::Directional));
        assert_eq!(p.interface().expresses(&many), Err(Unexpressible::Lights(4)));
        assert_eq!(p.interface().expresses(&unlit), Ok(()));
    }
    assert_eq!(Profile::Book.interface().expresses(&positional), Err(Unexpressible::Positional));
    // A one-light interface with no light colour cannot turn its light off; the specular colour
    // matters only where the model has a specular term.
    use scene::ReflectionModel::{Lambert, Phong};
    let no_diffuse = [Substitution::LightDiffuse];
    let no_specular = [Substitution::LightSpecular];
    assert_eq!(Profile::Book.interface().expresses_with(&unlit, &[], &no_diffuse, Lambert), Err(Unexpressible::Unlit));
    assert_eq!(Profile::Book.interface().expresses_with(&unlit, &[], &no_specular, Phong), Err(Unexpressible::Unlit));
    assert_eq!(Profile::Book.interface().expresses_with(&unlit, &[], &no_specular, Lambert), Ok(()));
    assert_eq!(Profile::Book.interface().expresses_with(&directional, &[], &no_diffuse, Phong), Ok(()));
    assert_eq!(Profile::Lights.interface().expresses_with(&unlit, &[], &no_diffuse, Phong), Ok(()));
}
