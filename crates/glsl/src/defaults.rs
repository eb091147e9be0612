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

use crate::profile::Profile;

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

    /// The uniform whose absence calls for it (`None`: the interface itself has none).
    pub fn uniform(self) -> Option<&'static str> {
        match self {
            Substitution::MaterialAmbient => Some("uMaterialAmbient"),
            Substitution::MaterialDiffuse => Some("uMaterialDiffuse"),
            Substitution::MaterialSpecular => Some("uMaterialSpecular"),
            Substitution::LightDiffuse => Some("uLightDiffuse"),
            Substitution::LightSpecular => Some("uLightSpecular"),
            Substitution::LightAmbient => Some("uLightAmbient"),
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

/// The substitutions for a submission that follows `profile` and declares the uniforms `declared`
/// (both stages together), in [`Substitution::ALL`]'s order.
pub fn substitutions<'a>(profile: Profile, declared: impl Iterator<Item = &'a str> + Clone) -> Vec<Substitution> {
    Substitution::ALL
        .into_iter()
        .filter(|s| match s.uniform() {
            Some(name) => !declared.clone().any(|d| d == name),
            None => !profile.draws_attenuation(),
        })
        .collect()
}

/// `frame` with `substitutions` applied.
pub fn apply(substitutions: &[Substitution], frame: &scene::Frame) -> scene::Frame {
    let mut frame = frame.clone();
    for s in substitutions {
        s.apply(&mut frame);
    }
    frame
}
