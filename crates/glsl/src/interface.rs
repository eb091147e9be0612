//! The interface a GLSL ES submission's starter code declares, as data: each attribute and uniform
//! with its **role** (what the grader puts in it), its **space** and, for a light's direction, its
//! **sign**. The built-in interfaces are files in `interfaces/` (compiled in); an instructor writes
//! their own in the same format (docs/INTERFACES.md) and names it with `--interface FILE` or the
//! assignment's `interface`.
//!
//! The scene is given in eye space (the contract: M = modelview, camera at the origin looking down
//! −z). A world-space interface needs a view matrix the scenes do not have, so the grader fixes one,
//! [`VIEW`], and sets world = V⁻¹·M: every uniform then describes the same picture in the space its
//! role names.

use serde::{Deserialize, Serialize};

/// What the grader puts in a name of the interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    /// The vertex position, object space (attribute, location 0).
    Position,
    /// The vertex normal, object space, unit length (attribute, location 1).
    Normal,
    /// M: object space → eye space.
    ModelView,
    /// The perspective matrix, OpenGL conventions (z in [−w, w]): eye space → clip space.
    Projection,
    /// K = (M⁻¹)ᵀ, mat3 or mat4 (fourth row and column (0, 0, 0, 1)).
    NormalMatrix,
    /// V: world space → eye space ([`VIEW`]).
    View,
    /// W = V⁻¹·M: object space → world space.
    World,
    /// P·V·W = P·M: object space → clip space, OpenGL conventions.
    WorldViewProjection,
    /// (W⁻¹)ᵀ: the normal matrix of the world matrix (mat4, or its mat3).
    WorldInverseTranspose,
    /// The camera's position in the variable's space (the origin of eye space).
    CameraPosition,
    /// How many lights are in use (an interface with per-light arrays).
    LightCount,
    /// A directional light's direction in the variable's space, with its sign.
    LightDirection,
    /// A light's position in the variable's space: vec3 for a positional light; vec4 for either kind
    /// (w = 1: positional at xyz; w = 0: directional, xyz its direction with the variable's sign).
    LightPosition,
    /// I_a, the scene's ambient light.
    LightAmbient,
    /// C_l of the diffuse term.
    LightDiffuse,
    /// C_l of the specular term.
    LightSpecular,
    /// (kc, kl, kq): a positional light is scaled by 1 / (kc + kl·d + kq·d²).
    LightAttenuation,
    /// C of the ambient term.
    MaterialAmbient,
    /// C_m of the diffuse term.
    MaterialDiffuse,
    /// C_m of the specular term.
    MaterialSpecular,
    /// C_m ⊙ C_l of the specular term in one colour (WebGL Fundamentals' `u_specularColor`).
    SpecularColour,
    /// n, the shininess.
    Shininess,
}

/// A space a position or direction is given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Space {
    Object,
    #[default]
    Eye,
    World,
}

/// Which way a light's direction points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Sign {
    /// The way the light travels (the book's `uLightDirection`: n·l is dot(N, −L)).
    #[default]
    Travels,
    /// Towards the light (WebGL Fundamentals' `u_reverseLightDirection`: n·l is dot(N, L)).
    Towards,
}

/// One name of an interface.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Variable {
    pub name: String,
    pub role: Role,
    /// For [`Role::CameraPosition`], [`Role::LightDirection`], [`Role::LightPosition`]; eye otherwise.
    pub space: Space,
    /// For [`Role::LightDirection`] and a vec4 [`Role::LightPosition`]; travels otherwise.
    pub sign: Sign,
    /// The types accepted (the book's examples declare colours as `vec3` or `vec4`).
    pub types: Vec<String>,
    /// `Some(n)`: an array of n, one element per light.
    pub array: Option<u32>,
}

/// What a name holds, for its message `glsl-meaning-<id>` (with the space, the sign and whether it is
/// per light as the message's arguments).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Meaning {
    pub id: &'static str,
    pub space: Space,
    pub sign: Sign,
    pub each: bool,
}

impl Meaning {
    /// `id:space:sign:each` (the `meaning` argument of a problem; [`Meaning::decode`] reads it back).
    pub fn encode(&self) -> String {
        format!("{}:{}:{}:{}", self.id, self.space.name(), self.sign.name(), if self.each { "yes" } else { "no" })
    }

    /// The message id and its arguments (`space`, `sign`, `each`) of an encoded meaning; a bare id
    /// has eye space, the travelling sign and one value.
    pub fn decode(encoded: &str) -> (String, [(&'static str, String); 3]) {
        let mut parts = encoded.split(':');
        let id = parts.next().unwrap_or_default().to_string();
        let mut next = |default: &str| parts.next().unwrap_or(default).to_string();
        (id, [("space", next("eye")), ("sign", next("travels")), ("each", next("no"))])
    }
}

impl Space {
    /// `object`, `eye` or `world`.
    pub fn name(self) -> &'static str {
        match self {
            Space::Object => "object",
            Space::Eye => "eye",
            Space::World => "world",
        }
    }
}

impl Sign {
    /// `travels` or `towards`.
    pub fn name(self) -> &'static str {
        match self {
            Sign::Travels => "travels",
            Sign::Towards => "towards",
        }
    }
}

impl Role {
    /// Every role, in the order docs/INTERFACES.md lists them.
    pub const ALL: [Role; 22] = [
        Role::Position,
        Role::Normal,
        Role::ModelView,
        Role::Projection,
        Role::NormalMatrix,
        Role::View,
        Role::World,
        Role::WorldViewProjection,
        Role::WorldInverseTranspose,
        Role::CameraPosition,
        Role::LightCount,
        Role::LightDirection,
        Role::LightPosition,
        Role::LightAmbient,
        Role::LightDiffuse,
        Role::LightSpecular,
        Role::LightAttenuation,
        Role::MaterialAmbient,
        Role::MaterialDiffuse,
        Role::MaterialSpecular,
        Role::SpecularColour,
        Role::Shininess,
    ];

    /// Its name in an interface file (`model-view`, …).
    pub fn name(self) -> &'static str {
        match self {
            Role::Position => "position",
            Role::Normal => "normal",
            Role::ModelView => "model-view",
            Role::Projection => "projection",
            Role::NormalMatrix => "normal-matrix",
            Role::View => "view",
            Role::World => "world",
            Role::WorldViewProjection => "world-view-projection",
            Role::WorldInverseTranspose => "world-inverse-transpose",
            Role::CameraPosition => "camera-position",
            Role::LightCount => "light-count",
            Role::LightDirection => "light-direction",
            Role::LightPosition => "light-position",
            Role::LightAmbient => "light-ambient",
            Role::LightDiffuse => "light-diffuse",
            Role::LightSpecular => "light-specular",
            Role::LightAttenuation => "light-attenuation",
            Role::MaterialAmbient => "material-ambient",
            Role::MaterialDiffuse => "material-diffuse",
            Role::MaterialSpecular => "material-specular",
            Role::SpecularColour => "specular-colour",
            Role::Shininess => "shininess",
        }
    }

    /// The role named `name` ([`Role::name`]).
    pub fn from_name(name: &str) -> Option<Role> {
        Role::ALL.into_iter().find(|r| r.name() == name)
    }

    /// The GLSL types a variable of this role may be declared as.
    pub fn types(self) -> &'static [&'static str] {
        const COLOUR: &[&str] = &["vec4", "vec3"];
        match self {
            Role::Position => &["vec3", "vec4"],
            Role::Normal | Role::CameraPosition | Role::LightDirection | Role::LightAttenuation => &["vec3"],
            Role::ModelView | Role::Projection | Role::View | Role::World | Role::WorldViewProjection => &["mat4"],
            Role::NormalMatrix | Role::WorldInverseTranspose => &["mat4", "mat3"],
            Role::LightCount => &["int"],
            Role::LightPosition => &["vec3", "vec4"],
            Role::Shininess => &["float"],
            Role::LightAmbient
            | Role::LightDiffuse
            | Role::LightSpecular
            | Role::MaterialAmbient
            | Role::MaterialDiffuse
            | Role::MaterialSpecular
            | Role::SpecularColour => COLOUR,
        }
    }

    /// Whether it is a vertex attribute (else a uniform).
    pub fn is_attribute(self) -> bool {
        matches!(self, Role::Position | Role::Normal)
    }

    /// Whether it belongs to one light (may be an array, one element per light).
    pub fn per_light(self) -> bool {
        matches!(
            self,
            Role::LightDirection
                | Role::LightPosition
                | Role::LightDiffuse
                | Role::LightSpecular
                | Role::LightAttenuation
                | Role::SpecularColour
        )
    }

    /// Whether a space applies to it.
    pub fn has_space(self) -> bool {
        matches!(self, Role::CameraPosition | Role::LightDirection | Role::LightPosition)
    }

    /// The location of an attribute in the contract's vertex buffers.
    pub fn location(self) -> Option<u32> {
        match self {
            Role::Position => Some(0),
            Role::Normal => Some(1),
            _ => None,
        }
    }
}

impl Variable {
    /// What it holds.
    pub fn meaning(&self) -> Meaning {
        let id = match self.role {
            Role::Position => "vertex-position",
            Role::Normal => "vertex-normal",
            Role::ModelView => "model-view",
            Role::Projection => "projection-gl",
            Role::NormalMatrix => "normal-matrix",
            Role::View => "view",
            Role::World => "world",
            Role::WorldViewProjection => "world-view-projection",
            Role::WorldInverseTranspose => "world-inverse-transpose",
            Role::CameraPosition => "camera-position",
            Role::LightCount => "light-count",
            Role::LightDirection => "light-direction",
            Role::LightPosition if self.types.iter().all(|t| t == "vec4") => "light-homogeneous",
            Role::LightPosition => "light-position",
            Role::LightAmbient => "ambient-light",
            Role::LightDiffuse => "light-diffuse",
            Role::LightSpecular => "light-specular",
            Role::LightAttenuation => "light-attenuation",
            Role::MaterialAmbient => "material-ambient",
            Role::MaterialDiffuse => "material-diffuse",
            Role::MaterialSpecular => "material-specular",
            Role::SpecularColour => "specular-colour",
            Role::Shininess => "shininess",
        };
        Meaning { id, space: self.space, sign: self.sign, each: self.array.is_some() }
    }

    /// Its types and shape as a declaration would read (`vec4 or vec3`, `vec4[4]`).
    pub fn expected(&self) -> String {
        let types = self.types.join(" or ");
        match self.array {
            Some(len) => format!("{types}[{len}]"),
            None => types,
        }
    }
}

/// Where an interface comes from.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Origin {
    /// One of `interfaces/` (compiled in).
    Builtin,
    /// The instructor's file at this path.
    File(String),
}

/// The names a submission may declare, and what each holds.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Interface {
    /// `book`, `lights`, … or the name in the instructor's file.
    pub name: String,
    pub origin: Origin,
    /// Whether the grader may pick it from the declarations (the built-ins that are distinct).
    pub recognisable: bool,
    pub attributes: Vec<Variable>,
    pub uniforms: Vec<Variable>,
}

/// The kinds of light an interface can draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lights {
    /// The most lights it draws at once (1 without a light count).
    pub most: u32,
    pub directional: bool,
    pub positional: bool,
}

impl Interface {
    /// The uniform named `name`.
    pub fn uniform(&self, name: &str) -> Option<&Variable> {
        self.uniforms.iter().find(|v| v.name == name)
    }

    /// The attribute named `name`.
    pub fn attribute(&self, name: &str) -> Option<&Variable> {
        self.attributes.iter().find(|v| v.name == name)
    }

    /// The first uniform with role `role`.
    pub fn with_role(&self, role: Role) -> Option<&Variable> {
        self.uniforms.iter().find(|v| v.role == role)
    }

    /// Whether it has a name with role `role`.
    pub fn has(&self, role: Role) -> bool {
        self.uniforms.iter().chain(&self.attributes).any(|v| v.role == role)
    }

    /// The lights it can draw through the names in `uniforms` (a subset of its own: what a submission
    /// declares, or all of them).
    pub fn lights_through<'a>(&self, uniforms: impl Iterator<Item = &'a Variable> + Clone) -> Lights {
        let mut lights = Lights { most: 1, directional: false, positional: false };
        for v in uniforms.clone() {
            match (v.role, v.types.iter().all(|t| t == "vec4")) {
                (Role::LightDirection, _) => lights.directional = true,
                (Role::LightPosition, true) => (lights.directional, lights.positional) = (true, true),
                (Role::LightPosition, false) => lights.positional = true,
                _ => {}
            }
        }
        if self.has(Role::LightCount) {
            lights.most = uniforms.filter_map(|v| v.array).min().unwrap_or(crate::profile::MAX_LIGHTS);
        }
        lights
    }

    /// The lights a submission that declares the uniforms `declared` draws through it: an interface
    /// with both a light direction and a light position draws the kind the submission declares (both
    /// kinds where it declares neither, an unlit shader).
    pub fn lights_declared(&self, declared: &[String]) -> Lights {
        let own = self.lights_through(self.uniforms.iter().filter(|u| declared.contains(&u.name)));
        let all = self.lights();
        if own.directional || own.positional {
            Lights { most: all.most, ..own }
        } else {
            all
        }
    }

    /// The lights it can draw with every name it has.
    pub fn lights(&self) -> Lights {
        self.lights_through(self.uniforms.iter())
    }
}

/// V, the view matrix of a world-space interface: world space → eye space, a rotation of 90° about y
/// and a translation, both exact in binary (so W = V⁻¹·M rounds no more than M itself), and far
/// enough from the identity that a submission mixing up world and eye space is seen on every scene.
/// Column-major, as GLSL writes a `mat4(...)`.
pub const VIEW: [[f32; 4]; 4] =
    [[0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [1.0, -0.5, -3.0, 1.0]];

/// V⁻¹ = [Rᵀ | −Rᵀ·t] of [`VIEW`], column-major.
pub const VIEW_INVERSE: [[f32; 4]; 4] =
    [[0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [-3.0, 0.5, -1.0, 1.0]];

#[cfg(test)]
mod tests {
    use super::*;

    /// V·V⁻¹ is the identity, exactly.
    #[test]
    fn the_view_matrix_and_its_inverse_multiply_to_the_identity() {
        // Column-major: entry (row i, column j) of V·V⁻¹ is Σ_k V[k][i] · V⁻¹[j][k].
        for (j, column) in VIEW_INVERSE.iter().enumerate() {
            for i in 0..4 {
                let product: f32 = VIEW.iter().zip(column).map(|(v, c)| v[i] * c).sum();
                assert_eq!(product, if i == j { 1.0 } else { 0.0 }, "({i}, {j})");
            }
        }
    }

    #[test]
    fn a_meaning_encodes_and_decodes() {
        let m = Meaning { id: "light-direction", space: Space::World, sign: Sign::Towards, each: true };
        let (id, args) = Meaning::decode(&m.encode());
        assert_eq!(id, "light-direction");
        assert_eq!(args.map(|(_, v)| v), ["world".to_string(), "towards".into(), "yes".into()]);
        assert_eq!(Meaning::decode("model-view").1[0].1, "eye");
    }
}
