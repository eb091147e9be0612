//! The model answers in each reflection model. The shipped answers (`shaders/gouraud.wgsl`,
//! `shaders/phong.wgsl`) implement the contract's Phong reflection; the Lambert and Blinn–Phong
//! answers are the same files with their specular term removed or replaced, so the code the three
//! share (normals, light directions, attenuation, the loop) is written once and a fix lands in all.

use std::sync::OnceLock;

use scene::{ReflectionModel, ShadingModel};

use crate::{GOURAUD_PATH, GOURAUD_WGSL, PHONG_PATH, PHONG_WGSL};

/// Phong's specular term as both model answers write it in `fn shade`.
pub const PHONG_SPECULAR: &str = "        if SPECULAR && n_dot_l > 0.0 {
            let r = 2.0 * n_dot_l * n - l;  // l reflected about n
            term += material.specular * light.specular * pow(max(dot(r, e), 0.0), material.shininess);
        }
";

/// Blinn's: the half vector in place of the reflected one, under the same guard.
pub const BLINN_SPECULAR: &str = "        if SPECULAR && n_dot_l > 0.0 {
            let h = normalize(l + e);  // the half vector, between the light and the eye (Blinn)
            term += material.specular * light.specular * pow(max(dot(n, h), 0.0), material.shininess);
        }
";

/// Lambert's: none.
pub const LAMBERT_SPECULAR: &str = "        // Lambert: a matte surface, no specular term.
";

/// `source` (a Phong-reflection model answer) in reflection model `reflection`, with a first line
/// saying which; `None` if `source` does not hold the specular term as the model answers write it.
pub fn in_reflection_model(source: &str, reflection: ReflectionModel) -> Option<String> {
    let (term, said) = match reflection {
        ReflectionModel::Phong => return Some(source.to_string()),
        ReflectionModel::Lambert => (LAMBERT_SPECULAR, "ambient + Lambert diffuse, no specular"),
        ReflectionModel::BlinnPhong => (BLINN_SPECULAR, "ambient + diffuse + Blinn's half-vector specular"),
    };
    if source.matches(PHONG_SPECULAR).count() != 1 {
        return None;
    }
    Some(format!("// Reflection model: {reflection} ({said}).\n{}", source.replacen(PHONG_SPECULAR, term, 1)))
}

/// The project's model answer for shading method `model` in reflection model `reflection`, as
/// `(path, source)`: [`crate::model_answer`] for Phong reflection, [`in_reflection_model`] of it
/// otherwise (the path names the file it is made from and the model, e.g. `shaders/phong.wgsl
/// (lambert)`).
pub fn model_answer_in(model: ShadingModel, reflection: ReflectionModel) -> (&'static str, &'static str) {
    static DERIVED: OnceLock<Vec<(ShadingModel, ReflectionModel, String, String)>> = OnceLock::new();
    if reflection == ReflectionModel::Phong {
        return crate::model_answer(model);
    }
    let derived = DERIVED.get_or_init(|| {
        let mut all = Vec::new();
        for (m, path, source) in
            [(ShadingModel::Gouraud, GOURAUD_PATH, GOURAUD_WGSL), (ShadingModel::Phong, PHONG_PATH, PHONG_WGSL)]
        {
            for r in [ReflectionModel::Lambert, ReflectionModel::BlinnPhong] {
                // The shipped answers hold the term (a test checks it): a failure here is a build bug.
                let text = in_reflection_model(source, r).expect("the model answers write Phong's specular term");
                all.push((m, r, format!("{path} ({r})"), text));
            }
        }
        all
    });
    derived
        .iter()
        .find(|(m, r, _, _)| (*m, *r) == (model, reflection))
        .map(|(_, _, path, source)| (path.as_str(), source.as_str()))
        .unwrap_or_else(|| crate::model_answer(model))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_model_answer_exists_in_every_reflection_model_and_validates() {
        for model in ShadingModel::ALL {
            for reflection in ReflectionModel::ALL {
                let (path, source) = model_answer_in(model, reflection);
                let validated = crate::validate(source, path).unwrap_or_else(|e| panic!("{path}: {e}"));
                assert!(crate::lint(&validated).is_empty(), "{path}");
                assert_eq!(source.contains("pow("), reflection.has_specular(), "{path}");
                assert_eq!(source.contains("normalize(l + e)"), reflection == ReflectionModel::BlinnPhong, "{path}");
                assert_eq!(path.ends_with(&format!("({reflection})")), reflection != ReflectionModel::Phong, "{path}");
            }
        }
        assert_eq!(
            model_answer_in(ShadingModel::Phong, ReflectionModel::Phong),
            crate::model_answer(ShadingModel::Phong)
        );
        assert_eq!(in_reflection_model("fn shade() {}", ReflectionModel::Lambert), None);
    }
}
