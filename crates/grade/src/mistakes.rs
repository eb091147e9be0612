//! The classic mistakes of the lecture's shaders, as data: each is one textual change to the project's
//! model answer plus the catalog scene built to expose it. The conformance tests prove every one is
//! rejected; the grader will render them to name the mistake a wrong submission's image matches best.

use scene::{ReflectionModel, ShadingModel};

/// One known mistake: textual edits of the project's model answers that make it, and the catalog scenes
/// built to expose it. Its name and hint are Fluent messages `mistake-<id>-name` and
/// `mistake-<id>-hint` in `crates/outcome/locales/<lang>/mistakes.ftl`, so reports stay
/// language-independent (they carry `id`) and students read them in their language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mistake {
    /// A stable identifier for reports, e.g. `normal-by-modelview`.
    pub id: &'static str,
    /// The model answers the edits apply to (both, where the edit is in the shared `shade` function).
    pub models: &'static [ShadingModel],
    /// The reflection models in which the mistake can be made and changes the image: all three for a
    /// mistake outside the specular term, none with a specular term for one inside it (Lambert's answer
    /// has no `r` or `e` to get wrong), only the model whose term the edit's text is.
    pub reflections: &'static [ReflectionModel],
    /// `(from, to)`: each `from` occurs in every listed model answer and is replaced once by `to`.
    pub edits: &'static [(&'static str, &'static str)],
    /// The catalog scenes (file stems) on which the mistake is over tolerance by a wide margin.
    pub exposed_by: &'static [&'static str],
}

impl Mistake {
    /// Whether the mistake can be made in `model`'s answer (in some reflection model).
    pub fn applies_to(&self, model: ShadingModel) -> bool {
        self.models.contains(&model)
    }

    /// Whether the mistake can be made in `model`'s answer in reflection model `reflection`
    /// ([`shaders::model_answer_in`]).
    pub fn applies_in(&self, model: ShadingModel, reflection: ReflectionModel) -> bool {
        self.applies_to(model) && self.reflections.contains(&reflection)
    }

    /// The model answer `source` with this mistake made, or `None` if an edit's `from` is missing from
    /// `source` (the model answer changed and this entry must follow it).
    pub fn apply(&self, source: &str) -> Option<String> {
        let mut out = source.to_string();
        for (from, to) in self.edits {
            if !out.contains(from) {
                return None;
            }
            out = out.replacen(from, to, 1);
        }
        Some(out)
    }

    /// The model answer `source` with this mistake and `other` both made, if their edits are
    /// compatible (each edit's text is still there after the other's, in one order or the other) and
    /// the result differs from each made alone: what a submission with two mistakes is.
    pub fn combined_with(&self, other: &Mistake, source: &str) -> Option<String> {
        let alone = [self.apply(source), other.apply(source)];
        let both = self
            .apply(source)
            .and_then(|s| other.apply(&s))
            .or_else(|| other.apply(source).and_then(|s| self.apply(&s)))?;
        (both != source && alone.iter().all(|a| a.as_deref() != Some(both.as_str()))).then_some(both)
    }

    /// The scenes of [`Mistake::exposed_by`] that expose it in reflection model `reflection`: the list is
    /// measured in the contract's Phong model, and a scene whose margin rests on the highlight may
    /// fall under it without one ([`WEAKER_IN`]).
    pub fn exposed_by_in(&self, reflection: ReflectionModel) -> Vec<&'static str> {
        let weak = |s: &str| WEAKER_IN.iter().any(|&(id, r, scene)| id == self.id && r == reflection && scene == s);
        self.exposed_by.iter().copied().filter(|s| !weak(s)).collect()
    }

    /// The Fluent message id of the mistake's name.
    pub fn name_id(&self) -> String {
        format!("mistake-{}-name", self.id)
    }

    /// The Fluent message id of the mistake's hint.
    pub fn hint_id(&self) -> String {
        format!("mistake-{}-hint", self.id)
    }
}

/// (mistake, reflection model, scene): a scene of the mistake's `exposed_by` that does not expose it
/// with the 10× margin in that reflection model, as `tests/it/conformance.rs::a_wrong_shader_is_rejected`
/// measures. phong-not-renormalized on squashed-torus: 21× in Phong (the highlight bends), 7.9× in
/// Lambert (the diffuse term alone), and on non-uniform-scale 33× in Phong, 3.3× in Lambert;
/// shininess-halved on averaged-normals-cube, 16× in Phong, 4.7× in Blinn–Phong (Gouraud: n·h
/// varies less over a face than r·e).
pub const WEAKER_IN: &[(&str, ReflectionModel, &str)] = &[
    ("phong-not-renormalized", ReflectionModel::Lambert, "squashed-torus"),
    ("phong-not-renormalized", ReflectionModel::Lambert, "non-uniform-scale"),
    ("shininess-halved", ReflectionModel::BlinnPhong, "averaged-normals-cube"),
];

/// Shorthands for [`Mistake::models`].
const PHONG: &[ShadingModel] = &[ShadingModel::Phong];
const GOURAUD: &[ShadingModel] = &[ShadingModel::Gouraud];
const BOTH: &[ShadingModel] = &[ShadingModel::Gouraud, ShadingModel::Phong];

/// Shorthands for [`Mistake::reflections`].
const EVERY: &[ReflectionModel] = &ReflectionModel::ALL;
const SPECULAR: &[ReflectionModel] = &[ReflectionModel::Phong, ReflectionModel::BlinnPhong];
const PHONG_R: &[ReflectionModel] = &[ReflectionModel::Phong];
const LAMBERT_R: &[ReflectionModel] = &[ReflectionModel::Lambert];
const BLINN_R: &[ReflectionModel] = &[ReflectionModel::BlinnPhong];

/// Every known mistake. Edits inside `fn shade` (the same text in both model answers) apply to BOTH
/// models; `exposed_by` lists scenes on which the mistaken shader's max error against the CPU reference
/// is at least 10× the widest tolerance (the GL one, 1e-3) on every adapter, as
/// `tests/it/conformance.rs::a_wrong_shader_is_rejected` measures and asserts — among them every scene of
/// the quick subset (`docs/quick-scenes.txt`) that catches it, so that under `grade --quick` the hint
/// can still rule a candidate out when one of them passes. The mutation matrix in docs/benchmarks.md
/// (`shadecheck measure`) shows every scene's margin.
pub const KNOWN: &[Mistake] = &[
    // ---- Normals ----
    Mistake {
        id: "normal-by-modelview",
        models: BOTH,
        reflections: EVERY,
        edits: &[(
            "transforms.normal_matrix * vertex.normal",
            "(transforms.model_view * vec4<f32>(vertex.normal, 0.0)).xyz",
        )],
        exposed_by: &["non-uniform-scale", "squashed-torus"],
    },
    Mistake {
        id: "normal-not-normalized",
        models: GOURAUD,
        reflections: EVERY,
        edits: &[(
            "n = normalize(transforms.normal_matrix * vertex.normal);",
            "n = transforms.normal_matrix * vertex.normal;",
        )],
        exposed_by: &["non-uniform-scale", "squashed-torus"],
    },
    Mistake {
        id: "phong-not-renormalized",
        models: PHONG,
        reflections: EVERY,
        edits: &[("shade(in.eye_position, normalize(in.normal))", "shade(in.eye_position, in.normal)")],
        exposed_by: &[
            "tessellation-coarse",
            "obj-pyramid",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // ---- Vectors of the Phong model: R, E ----
    Mistake {
        id: "reflection-sign",
        models: BOTH,
        reflections: PHONG_R,
        edits: &[("let r = 2.0 * n_dot_l * n - l;", "let r = reflect(l, n);")],
        exposed_by: &[
            "low-shininess",
            "squashed-torus",
            "back-light-rim",
            "oblique-floor",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // (−R)·E = R·(−E): this one and the next give the same image, pixel for pixel; both are listed because
    // students make both, and a hint should name either cause.
    Mistake {
        id: "eye-vector-sign",
        models: BOTH,
        reflections: SPECULAR,
        edits: &[("let e = normalize(-p);", "let e = normalize(p);")],
        exposed_by: &[
            "low-shininess",
            "tessellation-fine",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    Mistake {
        id: "blinn-half-vector",
        models: BOTH,
        reflections: PHONG_R,
        edits: &[("max(dot(r, e), 0.0)", "max(dot(n, normalize(l + e)), 0.0)")],
        exposed_by: &[
            "high-shininess",
            "low-shininess",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // ---- The reflection model: the specular term of another model ----
    // The contract's Phong term where the assignment is Lambert's (the starter code's highlight kept).
    Mistake {
        id: "specular-in-lambert",
        models: BOTH,
        reflections: LAMBERT_R,
        edits: &[(shaders::LAMBERT_SPECULAR, shaders::PHONG_SPECULAR)],
        exposed_by: &[
            "high-shininess",
            "low-shininess",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // Phong's reflected vector where the assignment is Blinn's half vector (the converse of
    // blinn-half-vector).
    Mistake {
        id: "phong-for-blinn",
        models: BOTH,
        reflections: BLINN_R,
        edits: &[(shaders::BLINN_SPECULAR, shaders::PHONG_SPECULAR)],
        exposed_by: &[
            "high-shininess",
            "low-shininess",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // ---- Clamping and guards ----
    // pow of a negative base is undefined in WGSL; the adapters here return NaN, so the image holds NaN
    // wherever r·e < 0 on the lit side (a NaN pixel is an infinite error).
    Mistake {
        id: "specular-unclamped",
        models: BOTH,
        reflections: PHONG_R,
        edits: &[("pow(max(dot(r, e), 0.0), material.shininess)", "pow(dot(r, e), material.shininess)")],
        exposed_by: &[
            "tessellation-fine",
            "torus",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    Mistake {
        id: "diffuse-unclamped",
        models: BOTH,
        reflections: EVERY,
        edits: &[("* max(n_dot_l, 0.0);", "* n_dot_l;")],
        exposed_by: &[
            "directional-one",
            "obj-pyramid",
            "back-light-rim",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    Mistake {
        id: "specular-unguarded",
        models: BOTH,
        reflections: SPECULAR,
        edits: &[("if SPECULAR && n_dot_l > 0.0 {", "if SPECULAR {")],
        exposed_by: &["behind-light-grazing-view", "back-light-rim"],
    },
    // ---- The shininess exponent ----
    Mistake {
        id: "shininess-off-by-one",
        models: BOTH,
        reflections: SPECULAR,
        edits: &[("material.shininess)", "material.shininess + 1.0)")],
        exposed_by: &["low-shininess", "squashed-torus", "back-light-rim"],
    },
    Mistake {
        id: "shininess-halved",
        models: BOTH,
        reflections: SPECULAR,
        edits: &[("material.shininess)", "material.shininess / 2.0)")],
        exposed_by: &[
            "low-shininess",
            "high-shininess",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // ---- Colours of the terms ----
    Mistake {
        id: "ambient-missing",
        models: BOTH,
        reflections: EVERY,
        edits: &[("var colour = material.ambient * lighting.ambient;", "var colour = vec3<f32>(0.0);")],
        exposed_by: &[
            "ambient-only",
            "behind-light-grazing-view",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    Mistake {
        id: "ambient-uses-diffuse",
        models: BOTH,
        reflections: EVERY,
        edits: &[("material.ambient * lighting.ambient", "material.diffuse * lighting.ambient")],
        exposed_by: &[
            "ambient-only",
            "behind-light-grazing-view",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    Mistake {
        id: "specular-uses-diffuse",
        models: BOTH,
        reflections: SPECULAR,
        edits: &[("material.specular * light.specular", "material.diffuse * light.specular")],
        exposed_by: &[
            "high-shininess",
            "low-shininess",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // ---- Attenuation ----
    Mistake {
        id: "attenuation-ignored",
        models: BOTH,
        reflections: EVERY,
        edits: &[("att = 1.0 / (k.x + k.y * d + k.z * d * d);", "att = 1.0;")],
        exposed_by: &["positional-inverse-distance", "positional-attenuation", "oblique-floor"],
    },
    Mistake {
        id: "attenuation-inverse-square",
        models: BOTH,
        reflections: EVERY,
        edits: &[("att = 1.0 / (k.x + k.y * d + k.z * d * d);", "att = 1.0 / (d * d);")],
        exposed_by: &["positional-attenuation", "mixed-lights", "oblique-floor", "back-light-rim"],
    },
    Mistake {
        id: "directional-attenuated",
        models: BOTH,
        reflections: EVERY,
        edits: &[(
            "l = normalize(-light.position.xyz);",
            "l = normalize(-light.position.xyz); att = 1.0 / dot(light.attenuation, vec3<f32>(1.0));",
        )],
        exposed_by: &[
            "directional-one",
            "non-uniform-scale",
            "back-light-rim",
            "squashed-torus",
            "averaged-normals-cube",
        ],
    },
    Mistake {
        id: "attenuation-kl-kq-swapped",
        models: BOTH,
        reflections: EVERY,
        edits: &[("k.x + k.y * d + k.z * d * d", "k.x + k.z * d + k.y * d * d")],
        exposed_by: &["positional-attenuation", "mixed-lights", "oblique-floor"],
    },
    // ---- Lights ----
    Mistake {
        id: "light-by-modelview",
        models: BOTH,
        reflections: EVERY,
        edits: &[(
            "let light = lighting.lights[j];",
            "var light = lighting.lights[j];\n        light.position = transforms.model_view * light.position;",
        )],
        exposed_by: &[
            "positional-attenuation",
            "positional-inverse-distance",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    Mistake {
        id: "directional-sign",
        models: BOTH,
        reflections: EVERY,
        edits: &[("l = normalize(-light.position.xyz);", "l = normalize(light.position.xyz);")],
        exposed_by: &[
            "directional-one",
            "non-uniform-scale",
            "back-light-rim",
            "squashed-torus",
            "averaged-normals-cube",
        ],
    },
    Mistake {
        id: "only-light-zero",
        models: BOTH,
        reflections: EVERY,
        edits: &[("j < min(lighting.count, MAX_LIGHTS)", "j < min(lighting.count, 1u)")],
        exposed_by: &["mixed-lights", "four-lights", "back-light-rim"],
    },
    Mistake {
        id: "ignores-light-count",
        models: BOTH,
        reflections: EVERY,
        edits: &[("j < min(lighting.count, MAX_LIGHTS)", "j < 4u")],
        exposed_by: &[
            "ambient-only",
            "mixed-lights",
            "back-light-rim",
            "oblique-floor",
            "squashed-torus",
            "averaged-normals-cube",
            "non-uniform-scale",
        ],
    },
    // ---- Interpolation ----
    // The edit must hold in both answers, so it makes the FIRST varying linear: Gouraud's colour, Phong's
    // eye-space position (Phong's normal stays perspective-correct).
    Mistake {
        id: "screen-space-interpolation",
        models: BOTH,
        reflections: EVERY,
        edits: &[(
            "@builtin(position) clip_position: vec4<f32>,\n    @location(0) ",
            "@builtin(position) clip_position: vec4<f32>,\n    @location(0) @interpolate(linear) ",
        )],
        exposed_by: &["near-cube", "oblique-floor"],
    },
];

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    use super::*;
    use outcome::{Lang, Localizer};

    const MESSAGES: &str = include_str!("../../outcome/locales/en/mistakes.ftl");

    /// The ids of the messages `mistake-…` defined in `text` (one message per line, `id = value`).
    fn message_ids(text: &str) -> Vec<String> {
        text.lines()
            .filter(|line| line.starts_with("mistake-"))
            .map(|line| line.split_once('=').map_or(line, |(id, _)| id).trim().to_string())
            .collect()
    }

    #[test]
    fn every_mistake_has_a_name_and_a_hint_and_no_message_is_left_over() {
        let defined = message_ids(MESSAGES);
        let unique: BTreeSet<&String> = defined.iter().collect();
        assert_eq!(unique.len(), defined.len(), "a message is defined twice in mistakes.ftl");
        let wanted: BTreeSet<String> = KNOWN.iter().flat_map(|m| [m.name_id(), m.hint_id()]).collect();
        let defined: BTreeSet<String> = defined.into_iter().collect();
        let missing: Vec<_> = wanted.difference(&defined).collect();
        let extra: Vec<_> = defined.difference(&wanted).collect();
        assert!(missing.is_empty(), "mistakes.ftl lacks {missing:?}");
        assert!(extra.is_empty(), "mistakes.ftl defines messages no mistake has: {extra:?}");
        for line in MESSAGES.lines().filter(|l| l.starts_with("mistake-")) {
            let (_, value) = line.split_once(" = ").unwrap_or_else(|| panic!("not `id = value`: {line}"));
            assert!(!value.trim().is_empty(), "empty message: {line}");
            assert!(!value.contains('{') && !value.contains('}'), "unescaped brace (a Fluent placeable): {line}");
        }
    }

    #[test]
    fn every_weaker_scene_is_one_its_mistake_lists() {
        for &(id, reflection, scene) in super::WEAKER_IN {
            let m = KNOWN.iter().find(|m| m.id == id).unwrap_or_else(|| panic!("WEAKER_IN names {id}, no mistake"));
            assert!(m.exposed_by.contains(&scene), "{id}: {scene} is not in its exposed_by");
            assert!(m.reflections.contains(&reflection), "{id} cannot be made in {reflection}");
            assert!(!m.exposed_by_in(reflection).contains(&scene));
        }
    }

    #[test]
    fn every_mistake_is_exposed_by_two_catalog_scenes() {
        let scenes = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
        for m in KNOWN {
            assert!(m.exposed_by.len() >= 2, "{}: exposed by {:?}; list at least two scenes", m.id, m.exposed_by);
            for scene in m.exposed_by {
                assert!(scenes.join(format!("{scene}.toml")).is_file(), "{}: no catalog scene {scene}", m.id);
            }
            let unique: BTreeSet<_> = m.exposed_by.iter().collect();
            assert_eq!(unique.len(), m.exposed_by.len(), "{}: a scene listed twice", m.id);
        }
    }

    #[test]
    fn every_mistake_applies_to_its_model_answer_and_has_a_unique_id() {
        for m in KNOWN {
            assert!(!m.reflections.is_empty(), "{}: no reflection model", m.id);
            for &model in m.models {
                for &reflection in m.reflections {
                    let (path, source) = shaders::model_answer_in(model, reflection);
                    let wrong =
                        m.apply(source).unwrap_or_else(|| panic!("{}: {path} no longer contains {:?}", m.id, m.edits));
                    assert_ne!(wrong, source);
                    shaders::validate(&wrong, path)
                        .unwrap_or_else(|e| panic!("{}: the mistaken shader must still compile: {e}", m.id));
                }
            }
            assert_eq!(KNOWN.iter().filter(|o| o.id == m.id).count(), 1, "{} twice", m.id);
        }
    }

    #[test]
    fn every_known_mistake_has_a_name_and_a_hint_in_every_language() {
        for lang in Lang::ALL {
            let localizer = Localizer::get(lang);
            for mistake in KNOWN {
                for id in [mistake.name_id(), mistake.hint_id()] {
                    assert!(localizer.has(&id), "{}: no `{id}`", lang.tag());
                }
            }
        }
    }
}
