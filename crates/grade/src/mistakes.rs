//! The classic mistakes of the lecture's shaders, as data: each is one textual change to the project's
//! model answer plus the catalog scene built to expose it. The conformance tests prove every one is
//! rejected; the grader will render them to name the mistake a wrong submission's image matches best.

use scene::ShadingModel;

/// One known mistake.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mistake {
    /// A stable identifier for reports, e.g. `normal-by-modelview`.
    pub id: &'static str,
    /// What the mistake is, in the lecture's words.
    pub name: &'static str,
    /// What a student should do about it.
    pub hint: &'static str,
    /// Which model answer the change applies to.
    pub model: ShadingModel,
    /// The text of the model answer that the mistake replaces …
    pub from: &'static str,
    /// … and what it replaces it with.
    pub to: &'static str,
    /// The catalog scene (file stem) that exposes it.
    pub exposed_by: &'static str,
}

impl Mistake {
    /// The model answer `source` with this mistake made, or `None` if `source` no longer contains
    /// [`Mistake::from`] (the model answer changed and this entry must follow it).
    pub fn apply(&self, source: &str) -> Option<String> {
        source.contains(self.from).then(|| source.replacen(self.from, self.to, 1))
    }
}

/// Every known mistake.
pub const KNOWN: &[Mistake] = &[
    Mistake {
        id: "normal-by-modelview",
        name: "normal transformed by the modelview instead of K = (M⁻¹)ᵀ",
        hint: "transform normals with the normal matrix K = (M⁻¹)ᵀ (transforms.normal_matrix): under a \
               non-uniform scale M itself tilts them off the surface",
        model: ShadingModel::Phong,
        from: "transforms.normal_matrix * vertex.normal",
        to: "(transforms.model_view * vec4<f32>(vertex.normal, 0.0)).xyz",
        exposed_by: "non-uniform-scale",
    },
    Mistake {
        id: "ignores-light-count",
        name: "all four light slots lit, ignoring lighting.count",
        hint: "loop only over the lights in use, j < lighting.count; the other slots hold no real light",
        model: ShadingModel::Gouraud,
        from: "j < min(lighting.count, MAX_LIGHTS)",
        to: "j < 4u",
        exposed_by: "ambient-only",
    },
    Mistake {
        id: "specular-unguarded",
        name: "specular not guarded by n·l > 0",
        hint: "a light behind the surface (n·l ≤ 0) gives no highlight: add the specular term only when n·l > 0",
        model: ShadingModel::Phong,
        from: "if SPECULAR && n_dot_l > 0.0 {",
        to: "if SPECULAR {",
        exposed_by: "behind-light-grazing-view",
    },
    Mistake {
        id: "shininess-off-by-one",
        name: "shininess exponent off by one",
        hint: "the specular term is max(r·e, 0) raised to exactly the material's shininess n",
        model: ShadingModel::Phong,
        from: "material.shininess)",
        to: "material.shininess + 1.0)",
        exposed_by: "low-shininess",
    },
    Mistake {
        id: "directional-sign",
        name: "directional light taken as pointing towards the light",
        hint: "a directional light's vector is the direction its light travels: l = normalize(-position.xyz)",
        model: ShadingModel::Gouraud,
        from: "l = normalize(-light.position.xyz);",
        to: "l = normalize(light.position.xyz);",
        exposed_by: "directional-one",
    },
    Mistake {
        id: "directional-attenuated",
        name: "directional light attenuated",
        hint: "only positional lights (w = 1) are attenuated by 1/(kc + kl d + kq d²); a directional light has att = 1",
        model: ShadingModel::Phong,
        from: "l = normalize(-light.position.xyz);",
        to: "l = normalize(-light.position.xyz); att = 1.0 / dot(light.attenuation, vec3<f32>(1.0));",
        exposed_by: "directional-one",
    },
    Mistake {
        id: "phong-not-renormalized",
        name: "normal not renormalized per fragment (Phong)",
        hint: "interpolation shortens the normal between vertices: normalize it again in the fragment shader",
        model: ShadingModel::Phong,
        from: "shade(in.eye_position, normalize(in.normal))",
        to: "shade(in.eye_position, in.normal)",
        exposed_by: "tessellation-coarse",
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_mistake_applies_to_its_model_answer_and_has_a_unique_id() {
        for m in KNOWN {
            let (path, source) = shaders::reference(m.model);
            let wrong = m.apply(source).unwrap_or_else(|| panic!("{}: {path} no longer contains `{}`", m.id, m.from));
            assert_ne!(wrong, source);
            shaders::validate(&wrong, path)
                .unwrap_or_else(|e| panic!("{}: the mistaken shader must still compile: {e}", m.id));
            assert_eq!(KNOWN.iter().filter(|o| o.id == m.id).count(), 1, "{} twice", m.id);
        }
    }
}
