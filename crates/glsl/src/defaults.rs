//! What the grader sets for what a submission's interface leaves out. The book's chapter-3 examples
//! often declare only some colours (`Ia = uLightAmbient` with no `uMaterialAmbient`, a diffuse term
//! with no light colour), and its positional-light examples have no attenuation. One rule, applied to
//! every scene before it is drawn, so the CPU reference and the student's shader see the same lighting:
//!
//! - an undeclared **material colour** (`uMaterialAmbient`, `uMaterialDiffuse`, `uMaterialSpecular`) is 1;
//! - an undeclared **light colour** (`uLightDiffuse`, `uLightSpecular`) is white, for every light;
//! - an undeclared **ambient light** (`uLightAmbient`) is none (I_a = 0);
//! - an interface with a positional light and **no attenuation** uniform draws it unattenuated
//!   (kc = 1, kl = kq = 0).
//!
//! "Undeclared" means declared in neither stage. The rule is read off the submission's declarations,
//! so a student who deletes both the declaration and every use of, say, `uLightAmbient` is graded as
//! if the starter code had none: an assignment that needs the term says so with an interface that
//! declares it (see docs/GRADING.md).

use serde::{Deserialize, Serialize};

use crate::interface::{Interface, Role};

/// One value the rule sets, because the interface has no uniform for it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Substitution {
    /// No `uMaterialAmbient`: C_a = 1.
    MaterialAmbient,
    /// No `uMaterialDiffuse`: C_m of the diffuse term = 1.
    MaterialDiffuse,
    /// No `uMaterialSpecular`: C_m of the specular term = 1.
    MaterialSpecular,
    /// No `uLightDiffuse`: C_l of the diffuse term = white, every light.
    LightDiffuse,
    /// No `uLightSpecular`: C_l of the specular term = white, every light.
    LightSpecular,
    /// No `uLightAmbient`: I_a = 0.
    LightAmbient,
    /// The interface has no attenuation: (kc, kl, kq) = (1, 0, 0), every light.
    Attenuation,
}

impl Substitution {
    /// Every substitution, in the order the notes list them.
    pub const ALL: [Substitution; 7] = [
        Substitution::MaterialAmbient,
        Substitution::MaterialDiffuse,
        Substitution::MaterialSpecular,
        Substitution::LightAmbient,
        Substitution::LightDiffuse,
        Substitution::LightSpecular,
        Substitution::Attenuation,
    ];

    /// The roles of which a declared uniform makes it unneeded (`None`: it is the interface's, not
    /// the submission's, to have).
    pub fn covered_by(self) -> Option<&'static [Role]> {
        match self {
            Substitution::MaterialAmbient => Some(&[Role::MaterialAmbient]),
            Substitution::MaterialDiffuse => Some(&[Role::MaterialDiffuse]),
            Substitution::MaterialSpecular => Some(&[Role::MaterialSpecular, Role::SpecularColour]),
            Substitution::LightDiffuse => Some(&[Role::LightDiffuse]),
            Substitution::LightSpecular => Some(&[Role::LightSpecular, Role::SpecularColour]),
            Substitution::LightAmbient => Some(&[Role::LightAmbient]),
            Substitution::Attenuation => None,
        }
    }

    /// The id of its note (`default-material-ambient`, …; the grader's message is `glsl-` + it).
    pub fn note_id(self) -> &'static str {
        match self {
            Substitution::MaterialAmbient => "default-material-ambient",
            Substitution::MaterialDiffuse => "default-material-diffuse",
            Substitution::MaterialSpecular => "default-material-specular",
            Substitution::LightDiffuse => "default-light-diffuse",
            Substitution::LightSpecular => "default-light-specular",
            Substitution::LightAmbient => "default-light-ambient",
            Substitution::Attenuation => "default-attenuation",
        }
    }

    /// Sets the value in `frame`, for every light where it is a light's.
    pub fn apply(self, frame: &mut scene::Frame) {
        let u = &mut frame.uniforms;
        match self {
            Substitution::MaterialAmbient => u.material.ambient = [1.0; 3],
            Substitution::MaterialDiffuse => u.material.diffuse = [1.0; 3],
            Substitution::MaterialSpecular => u.material.specular = [1.0; 3],
            Substitution::LightAmbient => u.lighting.ambient = [0.0; 3],
            Substitution::LightDiffuse => u.lighting.lights.iter_mut().for_each(|l| l.diffuse = [1.0; 3]),
            Substitution::LightSpecular => u.lighting.lights.iter_mut().for_each(|l| l.specular = [1.0; 3]),
            Substitution::Attenuation => u.lighting.lights.iter_mut().for_each(|l| l.attenuation = [1.0, 0.0, 0.0]),
        }
    }
}

/// The substitutions for a submission that follows `interface` and declares the uniforms `declared`
/// (both stages together), in [`Substitution::ALL`]'s order. Attenuation is the interface's: one
/// that can draw a positional light and has no attenuation draws it unattenuated.
pub fn substitutions(interface: &Interface, declared: &[String]) -> Vec<Substitution> {
    let roles: Vec<Role> = interface.uniforms.iter().filter(|u| declared.contains(&u.name)).map(|u| u.role).collect();
    Substitution::ALL
        .into_iter()
        .filter(|s| match s.covered_by() {
            Some(by) => !by.iter().any(|r| roles.contains(r)),
            None => interface.lights_declared(declared).positional && !interface.has(Role::LightAttenuation),
        })
        .collect()
}

/// The name the note of `s` gives the uniform that was not declared: the interface's name for its
/// role, or `none` where the interface has no uniform for it.
pub fn missing_name(interface: &Interface, s: Substitution) -> String {
    s.covered_by()
        .and_then(|by| by.iter().find_map(|r| interface.with_role(*r)))
        .map_or_else(|| "none".to_string(), |v| v.name.clone())
}

/// `frame` with `substitutions` applied.
pub fn apply(substitutions: &[Substitution], frame: &scene::Frame) -> scene::Frame {
    let mut frame = frame.clone();
    for s in substitutions {
        s.apply(&mut frame);
    }
    frame
}
