//! The interfaces a GLSL ES submission may follow, in the WebGL Beginner's Guide's names: chapter 3
//! as the book writes it — **book** (one directional light, `uLightDirection`), **book-point** (one
//! positional light, `uniform vec3 uLightPosition` in eye space) and **book-point-object** (the same
//! name in object space, carried into eye space by `uMVMatrix` in the shader) — and **lights** (the
//! book's naming extended to the full model the catalog needs: up to four lights, directional or
//! positional, with attenuation). The interface is recognised from the declarations, or named by the
//! instructor (`--interface`); every name is then held to it. The book's two positional interfaces
//! declare the same names, so a bare `vec3 uLightPosition` is never guessed: it must be named.

use serde::{Deserialize, Serialize};

use crate::declarations::{Globals, Storage};
use crate::problem::GlslProblem;
use crate::source::{Sources, Stage};

/// Which interface a submission follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Profile {
    /// One directional light: `uLightDirection` (eye space, the way the light travels),
    /// `uLightAmbient`, `uLightDiffuse`, `uLightSpecular`.
    Book,
    /// Up to four lights: `uNumLights`, `uLightPosition[4]` (w = 0: directional, xyz the way the light
    /// travels; w = 1: positional at xyz), `uLightDiffuse[4]`, `uLightSpecular[4]`,
    /// `uLightAttenuation[4]` (kc, kl, kq), and one `uLightAmbient`.
    Lights,
    /// One positional light: `uLightPosition` (vec3, eye space: the book's
    /// `vLightRay = vertex.xyz - uLightPosition`), `uLightAmbient`, `uLightDiffuse`, `uLightSpecular`;
    /// no attenuation.
    BookPoint,
    /// As [`Profile::BookPoint`], with `uLightPosition` in object space: the shader carries it into eye
    /// space itself (`uMVMatrix * vec4(uLightPosition, 1.0)`), so the grader sets it to M⁻¹·p.
    BookPointObject,
}

/// Every interface, in the order `--interface` lists them.
pub const INTERFACES: [Profile; 4] = [Profile::Book, Profile::BookPoint, Profile::BookPointObject, Profile::Lights];

/// The largest light count of the lights profile (its arrays' length).
pub const MAX_LIGHTS: u32 = 4;

/// One name of a profile: what it may be declared as.
#[derive(Clone, Copy, Debug)]
pub struct Name {
    pub name: &'static str,
    /// The types accepted (the book's examples declare colours as `vec3` or `vec4`).
    pub types: &'static [&'static str],
    /// `Some(4)`: an array of that length.
    pub array: Option<u32>,
    /// What it holds, in the lecture's words: the id of its message, `glsl-meaning-<id>` in every
    /// language (the grader renders it into the problem's `meaning`).
    pub meaning: &'static str,
}

const COLOUR: &[&str] = &["vec4", "vec3"];

const fn name(name: &'static str, types: &'static [&'static str], meaning: &'static str) -> Name {
    Name { name, types, array: None, meaning }
}
const fn array(name: &'static str, types: &'static [&'static str], meaning: &'static str) -> Name {
    Name { name, types, array: Some(MAX_LIGHTS), meaning }
}

/// The vertex inputs of both profiles, with their locations in the contract's vertex buffers.
pub const ATTRIBUTES: [(Name, u32); 2] = [
    (name("aVertexPosition", &["vec3", "vec4"], "vertex-position"), 0),
    (name("aVertexNormal", &["vec3"], "vertex-normal"), 1),
];

const COMMON: [Name; 8] = [
    name("uMVMatrix", &["mat4"], "model-view"),
    name("uPMatrix", &["mat4"], "projection-gl"),
    name("uNMatrix", &["mat4", "mat3"], "normal-matrix"),
    name("uLightAmbient", COLOUR, "ambient-light"),
    name("uMaterialAmbient", COLOUR, "material-ambient"),
    name("uMaterialDiffuse", COLOUR, "material-diffuse"),
    name("uMaterialSpecular", COLOUR, "material-specular"),
    name("uShininess", &["float"], "shininess"),
];

const BOOK: [Name; 3] = [
    name("uLightDirection", &["vec3"], "light-direction-eye"),
    name("uLightDiffuse", COLOUR, "light-diffuse"),
    name("uLightSpecular", COLOUR, "light-specular"),
];

const BOOK_POINT: [Name; 3] = [
    name("uLightPosition", &["vec3"], "light-position-eye"),
    name("uLightDiffuse", COLOUR, "light-diffuse"),
    name("uLightSpecular", COLOUR, "light-specular"),
];

const BOOK_POINT_OBJECT: [Name; 3] = [
    name("uLightPosition", &["vec3"], "light-position-object"),
    name("uLightDiffuse", COLOUR, "light-diffuse"),
    name("uLightSpecular", COLOUR, "light-specular"),
];

const LIGHTS: [Name; 5] = [
    name("uNumLights", &["int"], "light-count"),
    array("uLightPosition", &["vec4"], "light-positions"),
    array("uLightDiffuse", COLOUR, "light-diffuse-each"),
    array("uLightSpecular", COLOUR, "light-specular-each"),
    array("uLightAttenuation", &["vec3"], "light-attenuation-each"),
];

impl Profile {
    /// `book`, `book-point`, `book-point-object` or `lights`.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Book => "book",
            Profile::Lights => "lights",
            Profile::BookPoint => "book-point",
            Profile::BookPointObject => "book-point-object",
        }
    }

    /// The interface named `name` ([`Profile::name`]).
    pub fn from_name(name: &str) -> Option<Profile> {
        INTERFACES.into_iter().find(|p| p.name() == name)
    }

    /// Whether a scene's attenuation reaches the shader: the lights interface passes it; the book's
    /// directional one draws only lights that have none; the book's positional ones have no uniform for
    /// it (see [`crate::defaults`]).
    pub fn draws_attenuation(self) -> bool {
        !matches!(self, Profile::BookPoint | Profile::BookPointObject)
    }

    /// Every uniform the profile defines.
    pub fn uniforms(self) -> impl Iterator<Item = &'static Name> + Clone {
        let own: &'static [Name] = match self {
            Profile::Book => &BOOK,
            Profile::Lights => &LIGHTS,
            Profile::BookPoint => &BOOK_POINT,
            Profile::BookPointObject => &BOOK_POINT_OBJECT,
        };
        COMMON.iter().chain(own)
    }

    /// The uniform `name` of this profile.
    pub fn uniform(self, name: &str) -> Option<&'static Name> {
        self.uniforms().find(|n| n.name == name)
    }

    /// Whether a scene can be drawn through this interface: the book's have one light, directional or
    /// positional (a scene without lights is drawn with that light black); the lights profile takes
    /// every scene.
    pub fn expresses(self, frame: &scene::Frame) -> Result<(), Unexpressible> {
        let lighting = &frame.uniforms.lighting;
        let positional = lighting.count == 1 && lighting.lights[0].position[3] != 0.0;
        let directional = lighting.count == 1 && lighting.lights[0].position[3] == 0.0;
        match self {
            Profile::Lights => Ok(()),
            _ if lighting.count > 1 => Err(Unexpressible::Lights(lighting.count)),
            Profile::Book if positional => Err(Unexpressible::Positional),
            Profile::BookPoint | Profile::BookPointObject if directional => Err(Unexpressible::Directional),
            _ => Ok(()),
        }
    }

    /// [`Profile::expresses`] for a submission graded with `substitutions` ([`crate::defaults`]) in
    /// reflection model `reflection`: a one-light interface turns its light off on a scene without
    /// lights by its colours, so a submission that does not declare a light colour its colour
    /// equation uses (the specular one only where the model has a specular term) cannot draw such a
    /// scene.
    pub fn expresses_with(
        self,
        frame: &scene::Frame,
        substitutions: &[crate::defaults::Substitution],
        reflection: scene::ReflectionModel,
    ) -> Result<(), Unexpressible> {
        use crate::defaults::Substitution;
        self.expresses(frame)?;
        let unlit = frame.uniforms.lighting.count == 0;
        let specular = reflection != scene::ReflectionModel::Lambert;
        let colour_missing = substitutions.iter().any(|s| match s {
            Substitution::LightDiffuse => true,
            Substitution::LightSpecular => specular,
            _ => false,
        });
        if self != Profile::Lights && unlit && colour_missing {
            return Err(Unexpressible::Unlit);
        }
        Ok(())
    }
}

/// Why a profile cannot draw a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unexpressible {
    /// The scene has this many lights; the book's interface has one.
    Lights(u32),
    /// The scene's light is positional; the interface's is directional.
    Positional,
    /// The scene's light is directional; the interface's is positional.
    Directional,
    /// The scene has no light, and the interface's one light cannot be turned off (no light colour
    /// is declared).
    Unlit,
}

/// The id of the problem that says an interface cannot be recognised without being named.
pub const AMBIGUOUS: &str = "interface-ambiguous";

/// The uniforms `globals` declares that only the lights profile has (its arrays, `uNumLights`).
fn lights_only(globals: &Globals) -> bool {
    globals.declarations.iter().any(|d| {
        d.storage == Storage::Uniform
            && (matches!(d.name.as_str(), "uNumLights" | "uLightAttenuation")
                || d.array.is_some()
                || (d.name == "uLightPosition" && !is_book_point(d)))
    })
}

/// Whether `d` is the book's positional light, `uniform vec3 uLightPosition` (one, no array).
fn is_book_point(d: &crate::declarations::Declaration) -> bool {
    d.storage == Storage::Uniform && d.name == "uLightPosition" && d.array.is_none() && d.base_type == "vec3"
}

/// The profile the two stages follow — `named` when the instructor names it; else the lights profile
/// when either stage declares one of its own names, the book's otherwise — or every declaration that
/// fits it. The book's positional light (`vec3 uLightPosition`) is in eye or object space by how the
/// shader uses it, so it is never guessed: without `named` it is the [`AMBIGUOUS`] problem.
pub fn recognise(
    sources: &Sources,
    globals: [&Globals; 2],
    named: Option<Profile>,
) -> Result<Profile, Vec<GlslProblem>> {
    let profile = match named {
        Some(p) => p,
        None if globals.iter().any(|g| lights_only(g)) => Profile::Lights,
        None if globals.iter().any(|g| g.declarations.iter().any(is_book_point)) => {
            return Err(vec![GlslProblem::whole(AMBIGUOUS, sources.file()).arg("name", "uLightPosition")]);
        }
        None => Profile::Book,
    };
    let mut problems = Vec::new();
    for (stage, g) in [Stage::Vertex, Stage::Fragment].into_iter().zip(globals) {
        let source = sources.stage(stage);
        for d in &g.declarations {
            let at = || source.place(d.at);
            match (d.storage, stage) {
                (Storage::Uniform, _) if d.block => problems
                    .push(GlslProblem::new("uniform-block", at()).arg("name", &d.name).arg("profile", profile.name())),
                (Storage::Uniform, _) => match profile.uniform(&d.name) {
                    None => problems.push(
                        unknown("unknown-uniform", &d.name, profile.uniforms().map(|n| n.name), at())
                            .arg("profile", profile.name()),
                    ),
                    Some(n) => {
                        let length = d.array.as_deref().map(|a| g.array_len(a));
                        let shape_ok = match (n.array, length) {
                            (None, None) => true,
                            (Some(want), Some(Some(got))) => want == got,
                            _ => false,
                        };
                        if !n.types.contains(&d.base_type.as_str()) || !shape_ok {
                            problems.push(
                                GlslProblem::new("uniform-type", at())
                                    .arg("name", &d.name)
                                    .arg("declared", declared(&d.base_type, d.array.as_deref()))
                                    .arg("expected", expected(n))
                                    .arg("meaning", n.meaning)
                                    .arg("profile", profile.name()),
                            );
                        }
                    }
                },
                (Storage::Attribute | Storage::In, Stage::Vertex) => {
                    match ATTRIBUTES.iter().find(|(a, _)| a.name == d.name) {
                        None => problems.push(unknown(
                            "unknown-attribute",
                            &d.name,
                            ATTRIBUTES.iter().map(|(a, _)| a.name),
                            at(),
                        )),
                        Some((a, _)) if !a.types.contains(&d.base_type.as_str()) || d.array.is_some() => problems.push(
                            GlslProblem::new("attribute-type", at())
                                .arg("name", &d.name)
                                .arg("declared", declared(&d.base_type, d.array.as_deref()))
                                .arg("expected", expected(a))
                                .arg("meaning", a.meaning),
                        ),
                        Some(_) => {}
                    }
                }
                (Storage::Attribute, Stage::Fragment) => {
                    problems.push(GlslProblem::new("attribute-in-fragment", at()).arg("name", &d.name))
                }
                _ => {}
            }
        }
    }
    if problems.is_empty() {
        Ok(profile)
    } else {
        Err(problems)
    }
}

fn declared(ty: &str, array: Option<&str>) -> String {
    match array {
        Some(a) => format!("{ty}[{a}]"),
        None => ty.to_string(),
    }
}

fn expected(n: &Name) -> String {
    let types = n.types.join(" or ");
    match n.array {
        Some(len) => format!("{types}[{len}]"),
        None => types,
    }
}

/// A name the profile does not have, with the nearest one it does (a typo, most likely): the problem
/// `id`, or `id-near` with the argument `nearest`.
fn unknown<'a>(
    id: &'static str,
    name: &str,
    known: impl Iterator<Item = &'a str> + Clone,
    at: crate::problem::Place,
) -> GlslProblem {
    let lower = name.to_lowercase();
    let distance = |k: &str| edit_distance(&k.to_lowercase(), &lower);
    // A few letters off, or a shortened name (`uLightDir` for `uLightDirection`).
    let close = |k: &str| distance(k) <= 3 || (lower.len() >= 4 && k.to_lowercase().starts_with(&lower));
    let nearest = known.clone().filter(|k| close(k)).min_by_key(|k| distance(k));
    let list: Vec<&str> = known.collect();
    match nearest {
        Some(n) => GlslProblem::new(&format!("{id}-near"), at).arg("name", name).arg("nearest", n),
        None => GlslProblem::new(id, at).arg("name", name),
    }
    .arg("names", list.join(", "))
}

/// Levenshtein distance, for "did you mean".
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != *cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance_counts_single_edits() {
        assert_eq!(edit_distance("ulightdir", "ulightdirection"), 6);
        assert_eq!(edit_distance("umvmatrx", "umvmatrix"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
    }
}
