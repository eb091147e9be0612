//! The known mistakes (`mistakes::KNOWN`) made in GLSL ES: each a textual change of one of the
//! project's GLSL model answers (`shaders/glsl/`), so the examples and the tests can hold the hints to
//! GLSL submissions too. The hint itself compares images, so it names a GLSL mistake by the same
//! renders as a WGSL one. Two mistakes have no GLSL form here: `screen-space-interpolation` (GLSL ES
//! has no `noperspective`) and `light-by-modelview` (the lights profile hands the lights over in eye
//! space and its fragment stage has no modelview to misuse).

use glsl::answers::{answer, Answer};
use glsl::{Profile, Sources, Stage};
use scene::ShadingModel;

/// One known mistake in a GLSL model answer.
#[derive(Clone, Copy, Debug)]
pub struct GlslMistake {
    /// The id of the mistake in `mistakes::KNOWN`.
    pub id: &'static str,
    pub profile: Profile,
    pub model: ShadingModel,
    /// The stage the edits change.
    pub stage: Stage,
    /// `(from, to)`: each `from` occurs in the stage's model answer and is replaced once by `to`.
    pub edits: &'static [(&'static str, &'static str)],
}

const fn lights_phong(id: &'static str, stage: Stage, edits: &'static [(&'static str, &'static str)]) -> GlslMistake {
    GlslMistake { id, profile: Profile::Lights, model: ShadingModel::Phong, stage, edits }
}

/// Every known mistake with a GLSL form.
pub const GLSL_KNOWN: &[GlslMistake] = &[
    lights_phong(
        "normal-by-modelview",
        Stage::Vertex,
        &[("vNormal = normalize(vec3(uNMatrix * vec4(aVertexNormal, 0.0)));", "vNormal = normalize(vec3(uMVMatrix * vec4(aVertexNormal, 0.0)));")],
    ),
    GlslMistake {
        id: "normal-not-normalized",
        profile: Profile::Lights,
        model: ShadingModel::Gouraud,
        stage: Stage::Vertex,
        edits: &[(
            "vec3 N = normalize(vec3(uNMatrix * vec4(aVertexNormal, 0.0)));",
            "vec3 N = vec3(uNMatrix * vec4(aVertexNormal, 0.0));",
        )],
    },
    lights_phong("phong-not-renormalized", Stage::Fragment, &[("vec3 N = normalize(vNormal);", "vec3 N = vNormal;")]),
    lights_phong("reflection-sign", Stage::Fragment, &[("reflect(-L, N)", "reflect(L, N)")]),
    lights_phong("eye-vector-sign", Stage::Fragment, &[("normalize(-vPosition)", "normalize(vPosition)")]),
    lights_phong("blinn-half-vector", Stage::Fragment, &[("max(dot(R, E), 0.0)", "max(dot(N, normalize(L + E)), 0.0)")]),
    lights_phong(
        "specular-unclamped",
        Stage::Fragment,
        &[("pow(max(dot(R, E), 0.0), uShininess)", "pow(dot(R, E), uShininess)")],
    ),
    // The negative part of n·l, added where the light is behind: the diffuse term unclamped.
    lights_phong(
        "diffuse-unclamped",
        Stage::Fragment,
        &[(
            "float lambertTerm = dot(N, L);",
            "float lambertTerm = dot(N, L);\n        color += attenuation * uLightDiffuse[i] * uMaterialDiffuse * min(lambertTerm, 0.0);",
        )],
    ),
    lights_phong(
        "specular-unguarded",
        Stage::Fragment,
        &[
            ("if (lambertTerm > 0.0) {", "if (true) {"),
            ("uMaterialDiffuse * lambertTerm", "uMaterialDiffuse * max(lambertTerm, 0.0)"),
        ],
    ),
    lights_phong("shininess-off-by-one", Stage::Fragment, &[("uShininess)", "uShininess + 1.0)")]),
    lights_phong("shininess-halved", Stage::Fragment, &[("uShininess)", "uShininess / 2.0)")]),
    lights_phong(
        "ambient-missing",
        Stage::Fragment,
        &[("vec4 color = uLightAmbient * uMaterialAmbient;", "vec4 color = vec4(0.0);")],
    ),
    lights_phong(
        "ambient-uses-diffuse",
        Stage::Fragment,
        &[("uLightAmbient * uMaterialAmbient", "uLightAmbient * uMaterialDiffuse")],
    ),
    lights_phong(
        "specular-uses-diffuse",
        Stage::Fragment,
        &[("uLightSpecular[i] * uMaterialSpecular", "uLightSpecular[i] * uMaterialDiffuse")],
    ),
    lights_phong(
        "attenuation-ignored",
        Stage::Fragment,
        &[("attenuation = 1.0 / (k.x + k.y * d + k.z * d * d);", "attenuation = 1.0;")],
    ),
    lights_phong(
        "attenuation-inverse-square",
        Stage::Fragment,
        &[("attenuation = 1.0 / (k.x + k.y * d + k.z * d * d);", "attenuation = 1.0 / (d * d);")],
    ),
    lights_phong(
        "directional-attenuated",
        Stage::Fragment,
        &[(
            "L = normalize(-uLightPosition[i].xyz);",
            "L = normalize(-uLightPosition[i].xyz);\n            attenuation = 1.0 / dot(uLightAttenuation[i], vec3(1.0));",
        )],
    ),
    lights_phong("attenuation-kl-kq-swapped", Stage::Fragment, &[("k.x + k.y * d + k.z * d * d", "k.x + k.z * d + k.y * d * d")]),
    lights_phong(
        "directional-sign",
        Stage::Fragment,
        &[("L = normalize(-uLightPosition[i].xyz);", "L = normalize(uLightPosition[i].xyz);")],
    ),
    lights_phong(
        "only-light-zero",
        Stage::Fragment,
        &[("for (int i = 0; i < MAX_LIGHTS; i++) {", "for (int i = 0; i < 1; i++) {")],
    ),
    lights_phong("ignores-light-count", Stage::Fragment, &[("        if (i >= uNumLights) break;\n", "")]),
    // The book's own sign: `uLightDirection` is the way the light travels (n·l is dot(N, -L)); taken as
    // pointing towards the light, every use of L flips.
    GlslMistake {
        id: "directional-sign",
        profile: Profile::Book,
        model: ShadingModel::Phong,
        stage: Stage::Fragment,
        edits: &[("vec3 L = normalize(uLightDirection);", "vec3 L = normalize(-uLightDirection);")],
    },
];

impl GlslMistake {
    /// The model answer this mistake changes.
    pub fn answer(&self) -> &'static Answer {
        answer(self.profile, self.model)
    }

    /// The model answer with the mistake made, or `None` if an edit's text is no longer in it.
    pub fn apply(&self) -> Option<Sources> {
        let mut sources = self.answer().sources();
        let stage = match self.stage {
            Stage::Vertex => &mut sources.vertex,
            Stage::Fragment => &mut sources.fragment,
        };
        for (from, to) in self.edits {
            if !stage.text.contains(from) {
                return None;
            }
            stage.text = stage.text.replacen(from, to, 1);
        }
        Some(sources)
    }

    /// The example folder's name: `glsl-<profile>-<id>`.
    pub fn example_name(&self) -> String {
        format!("glsl-{}-{}", self.profile.name(), self.id)
    }
}
