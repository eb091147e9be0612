//! Which interface a GLSL ES submission follows ([`crate::interface`]), and whether it can draw a
//! scene. The built-ins are chapter 3 of the WebGL Beginner's Guide as the book writes it — **book**
//! (one directional light), **book-point** and **book-point-object** (one positional light, eye or
//! object space), **book-object-camera** (the object's and the camera's matrices apart) — **lights**
//! (the book's names extended to up to four lights with attenuation), **webgl-fundamentals** and
//! **three** (the names of two other courses' starter code). The interface is recognised from the
//! declarations among the built-ins, or named by the instructor (`--interface NAME|FILE`); every
//! name is then held to it. book-point and book-point-object declare the same names, so a bare
//! `vec3 uLightPosition` is never guessed: it must be named.

use serde::{Deserialize, Serialize};

use crate::declarations::{Declaration, Globals, Storage};
use crate::interface::{Interface, Role, Variable};
use crate::problem::GlslProblem;
use crate::source::{Sources, Stage};

/// A built-in interface (`interfaces/<name>.toml`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Profile {
    /// One directional light: `uLightDirection` (eye space, the way the light travels).
    Book,
    /// Up to four lights: `uNumLights`, `uLightPosition[4]` (w = 0: directional; w = 1: positional),
    /// per-light colours and attenuation.
    Lights,
    /// One positional light: `vec3 uLightPosition`, eye space; no attenuation.
    BookPoint,
    /// As [`Profile::BookPoint`], with `uLightPosition` in object space (the grader sets M⁻¹·p).
    BookPointObject,
    /// The object's modelview `uMVMatrixObject` apart from the camera's `uMVMatrix` (world → eye),
    /// which carries a world-space `uLightDirection`.
    BookObjectCamera,
    /// WebGL Fundamentals' lighting lessons: world space, `u_reverseLightDirection` towards the light
    /// or `u_lightWorldPosition`.
    WebglFundamentals,
    /// three.js's `RawShaderMaterial` built-ins, with light and material uniforms in its style.
    Three,
}

/// Every built-in interface, in the order `--interface` lists them.
pub const INTERFACES: [Profile; 7] = [
    Profile::Book,
    Profile::BookPoint,
    Profile::BookPointObject,
    Profile::BookObjectCamera,
    Profile::Lights,
    Profile::WebglFundamentals,
    Profile::Three,
];

/// The most lights an interface draws (the contract's).
pub const MAX_LIGHTS: u32 = 4;

impl Profile {
    /// Its name: `book`, `book-point`, … (its file is `interfaces/<name>.toml`).
    pub fn name(self) -> &'static str {
        match self {
            Profile::Book => "book",
            Profile::Lights => "lights",
            Profile::BookPoint => "book-point",
            Profile::BookPointObject => "book-point-object",
            Profile::BookObjectCamera => "book-object-camera",
            Profile::WebglFundamentals => "webgl-fundamentals",
            Profile::Three => "three",
        }
    }

    /// The built-in named `name` ([`Profile::name`]).
    pub fn from_name(name: &str) -> Option<Profile> {
        INTERFACES.into_iter().find(|p| p.name() == name)
    }

    /// Its interface.
    pub fn interface(self) -> &'static Interface {
        crate::interface_file::builtin(self.name()).expect("every profile has its file in interfaces/")
    }
}

/// Why an interface cannot draw a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unexpressible {
    /// The scene has this many lights; the interface draws fewer.
    Lights(u32),
    /// The scene has a positional light; the interface's lights (as declared) are directional.
    Positional,
    /// The scene has a directional light; the interface's lights (as declared) are positional.
    Directional,
    /// The scene has no light, and the interface's one light cannot be turned off (no light colour
    /// is declared).
    Unlit,
}

impl Interface {
    /// Whether a scene can be drawn through this interface with the uniforms `declared` (the
    /// submission's; an interface with both a light direction and a light position draws the kind
    /// of light its submission declares, either when it declares neither), graded with
    /// `substitutions` ([`crate::defaults`]) in reflection model `reflection`: a one-light interface
    /// turns its light off on a scene without lights by its colours, so a submission that does not
    /// declare a light colour its colour equation uses (the specular one only where the model has a
    /// specular term) cannot draw such a scene.
    pub fn expresses_with(
        &self,
        frame: &scene::Frame,
        declared: &[String],
        substitutions: &[crate::defaults::Substitution],
        reflection: scene::ReflectionModel,
    ) -> Result<(), Unexpressible> {
        use crate::defaults::Substitution;
        let lights = self.lights_declared(declared);
        let lighting = &frame.uniforms.lighting;
        if lighting.count > lights.most {
            return Err(Unexpressible::Lights(lighting.count));
        }
        for light in &lighting.lights[..lighting.count as usize] {
            match light.position[3] != 0.0 {
                true if !lights.positional => return Err(Unexpressible::Positional),
                false if !lights.directional => return Err(Unexpressible::Directional),
                _ => {}
            }
        }
        let specular = reflection != scene::ReflectionModel::Lambert;
        let colour_missing = substitutions.iter().any(|s| match s {
            Substitution::LightDiffuse => true,
            Substitution::LightSpecular => specular,
            _ => false,
        });
        if !self.has(Role::LightCount) && lighting.count == 0 && colour_missing {
            return Err(Unexpressible::Unlit);
        }
        Ok(())
    }

    /// [`Interface::expresses_with`] for a submission that declares every name.
    pub fn expresses(&self, frame: &scene::Frame) -> Result<(), Unexpressible> {
        self.expresses_with(frame, &[], &[], scene::ReflectionModel::Phong)
    }
}

/// The id of the problem that says an interface cannot be recognised without being named.
pub const AMBIGUOUS: &str = "interface-ambiguous";

/// How many of the declarations in `globals` `interface` has no name (or no such type) for.
fn misfits(interface: &Interface, globals: [&Globals; 2]) -> usize {
    globals
        .iter()
        .zip([Stage::Vertex, Stage::Fragment])
        .flat_map(|(g, stage)| g.declarations.iter().map(move |d| (g, stage, d)))
        .filter(|(g, stage, d)| match (d.storage, stage) {
            (Storage::Uniform, _) if d.block => true,
            (Storage::Uniform, _) => interface.uniform(&d.name).is_none_or(|v| !fits(v, d, g)),
            (Storage::Attribute | Storage::In, Stage::Vertex) => {
                interface.attribute(&d.name).is_none_or(|v| !v.types.contains(&d.base_type) || d.array.is_some())
            }
            _ => false,
        })
        .count()
}

/// Whether declaration `d` has the type and shape of `v`.
fn fits(v: &Variable, d: &Declaration, g: &Globals) -> bool {
    let length = d.array.as_deref().map(|a| g.array_len(a));
    let shape_ok = match (v.array, length) {
        (None, None) => true,
        (Some(want), Some(Some(got))) => want == got,
        _ => false,
    };
    v.types.contains(&d.base_type) && shape_ok
}

/// The interface the two stages follow — `named` when the instructor names it; else the first
/// recognisable built-in every declaration fits — or every declaration that does not fit it. Where
/// only built-ins that are never guessed fit (book-point and book-point-object: the same names in
/// two spaces), it is the [`AMBIGUOUS`] problem naming them; where none fits, the problems are those
/// of the built-in that fits best.
pub fn recognise(
    sources: &Sources,
    globals: [&Globals; 2],
    named: Option<&Interface>,
) -> Result<Interface, Vec<GlslProblem>> {
    let interface = match named {
        Some(i) => i,
        None => {
            // Each built-in's misfits, counted once.
            let scored: Vec<(&Interface, usize)> =
                crate::interface_file::builtins().iter().map(|i| (i, misfits(i, globals))).collect();
            let fitting = |recognisable: bool| {
                scored.iter().filter(move |(i, m)| i.recognisable == recognisable && *m == 0).map(|(i, _)| *i)
            };
            let candidates: Vec<&Interface> = fitting(false).collect();
            match fitting(true).next() {
                Some(i) => i,
                None if !candidates.is_empty() => {
                    let names: Vec<&str> = candidates.iter().map(|i| i.name.as_str()).collect();
                    // The name that reads differently in them (the book's `uLightPosition`).
                    let differs = |d: &&Declaration| {
                        let readings: Vec<_> =
                            candidates.iter().filter_map(|c| c.uniform(&d.name)).map(|v| (v.role, v.space)).collect();
                        readings.windows(2).any(|w| w[0] != w[1])
                    };
                    let name = globals
                        .iter()
                        .flat_map(|g| &g.declarations)
                        .filter(|d| d.storage == Storage::Uniform)
                        .find(differs)
                        .map_or(String::new(), |d| d.name.clone());
                    return Err(vec![GlslProblem::whole(AMBIGUOUS, sources.file())
                        .arg("name", name)
                        .arg("interfaces", names.join(", "))]);
                }
                None => {
                    scored
                        .iter()
                        .filter(|(i, _)| i.recognisable)
                        .min_by_key(|(_, m)| *m)
                        .expect("there are recognisable built-ins")
                        .0
                }
            }
        }
    };
    let mut problems = Vec::new();
    for (stage, g) in [Stage::Vertex, Stage::Fragment].into_iter().zip(globals) {
        let source = sources.stage(stage);
        for d in &g.declarations {
            let at = || source.place(d.at);
            match (d.storage, stage) {
                (Storage::Uniform, _) if d.block => problems
                    .push(GlslProblem::new("uniform-block", at()).arg("name", &d.name).arg("profile", &interface.name)),
                (Storage::Uniform, _) => match interface.uniform(&d.name) {
                    None => problems.push(
                        unknown("unknown-uniform", &d.name, interface.uniforms.iter().map(|n| n.name.as_str()), at())
                            .arg("profile", &interface.name),
                    ),
                    Some(v) if !fits(v, d, g) => problems.push(
                        GlslProblem::new("uniform-type", at())
                            .arg("name", &d.name)
                            .arg("declared", declared(&d.base_type, d.array.as_deref()))
                            .arg("expected", v.expected())
                            .arg("meaning", v.meaning().encode())
                            .arg("profile", &interface.name),
                    ),
                    Some(_) => {}
                },
                (Storage::Attribute | Storage::In, Stage::Vertex) => match interface.attribute(&d.name) {
                    None => problems.push(unknown(
                        "unknown-attribute",
                        &d.name,
                        interface.attributes.iter().map(|a| a.name.as_str()),
                        at(),
                    )),
                    Some(a) if !a.types.contains(&d.base_type) || d.array.is_some() => problems.push(
                        GlslProblem::new("attribute-type", at())
                            .arg("name", &d.name)
                            .arg("declared", declared(&d.base_type, d.array.as_deref()))
                            .arg("expected", a.expected())
                            .arg("meaning", a.meaning().encode()),
                    ),
                    Some(_) => {}
                },
                (Storage::Attribute, Stage::Fragment) => {
                    problems.push(GlslProblem::new("attribute-in-fragment", at()).arg("name", &d.name))
                }
                _ => {}
            }
        }
    }
    if problems.is_empty() {
        Ok(interface.clone())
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

/// A name the interface does not have, with the nearest one it does (a typo, most likely): the
/// problem `id`, or `id-near` with the argument `nearest`.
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
