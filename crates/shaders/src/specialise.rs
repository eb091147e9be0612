//! Pipeline constants: the values of the reference shaders' WGSL `override`s that specialise a pipeline
//! for one scene (fewer lights in the loop, no specular or attenuation code where the scene has none).

use scene::Specialisation;

use crate::{ShaderError, Validated};

/// `override MAX_LIGHTS: u32`: the light loop runs `min(lighting.count, MAX_LIGHTS)` times.
pub const MAX_LIGHTS: &str = "MAX_LIGHTS";
/// `override SPECULAR: bool`: false skips the specular term.
pub const SPECULAR: &str = "SPECULAR";
/// `override ATTENUATION: bool`: false makes `att = 1` for every light.
pub const ATTENUATION: &str = "ATTENUATION";
/// `override NORMALS: bool`: false (no light in use) computes no K·n and passes a zero normal.
pub const NORMALS: &str = "NORMALS";

/// The contract's `array<Light, 4>`: no loop ever needs more.
const LIGHT_SLOTS: u32 = 4;

/// The pipeline constants for `spec`, as `(name, value)` pairs for wgpu's
/// `PipelineCompilationOptions::constants` (booleans are 0 or 1). The light count is clamped to the
/// four slots of the contract. Only pass the constants a module declares: see
/// [`Validated::pipeline_constants`].
pub fn override_constants(spec: &Specialisation) -> Vec<(String, f64)> {
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    vec![
        (MAX_LIGHTS.to_string(), f64::from(spec.light_count.min(LIGHT_SLOTS))),
        (SPECULAR.to_string(), flag(spec.specular)),
        (ATTENUATION.to_string(), flag(spec.attenuation)),
        (NORMALS.to_string(), flag(spec.normals)),
    ]
}

impl Validated {
    /// The names of the module's `override` declarations.
    pub fn declared_overrides(&self) -> Vec<String> {
        self.module.overrides.iter().filter_map(|(_, o)| o.name.clone()).collect()
    }

    /// The pipeline constants for `spec` that this module declares (a student's shader usually declares
    /// none, and then gets none: setting an undeclared constant is a pipeline error). `None`: no
    /// constants, every `override` keeps its default.
    pub fn pipeline_constants(&self, spec: Option<&Specialisation>) -> Vec<(String, f64)> {
        let Some(spec) = spec else { return Vec::new() };
        let declared = self.declared_overrides();
        override_constants(spec).into_iter().filter(|(name, _)| declared.contains(name)).collect()
    }
}

/// Applies `constants` to the module with naga's `process_overrides`, as a backend does when it builds
/// a pipeline, and returns the folded module (every use of an `override` replaced by a constant of the same name). Proves the constants have the
/// right names and types before a GPU sees them.
pub fn fold_overrides(validated: &Validated, constants: &[(String, f64)]) -> Result<naga::Module, ShaderError> {
    let mut map = naga::back::PipelineConstants::default();
    for (name, value) in constants {
        map.insert(name.clone(), *value);
    }
    naga::back::pipeline_constants::process_overrides(&validated.module, &validated.info, None, &map)
        .map(|(module, _info)| module.into_owned())
        .map_err(|e| ShaderError::Overrides {
            path: validated.path.clone(),
            constants: constants.to_vec(),
            message: e.to_string(),
        })
}

impl Validated {
    /// The module a GPU compiles for `specialisation`: a copy of this one with the pipeline constants
    /// folded in ([`fold_overrides`] with [`Validated::pipeline_constants`]) and the varyings
    /// canonical ([`crate::canonicalise`]). The source is parsed once; each specialisation costs a copy.
    pub fn for_pipeline(&self, specialisation: Option<&Specialisation>) -> Result<naga::Module, ShaderError> {
        let mut module = fold_overrides(self, &self.pipeline_constants(specialisation))?;
        crate::canonicalise(&mut module);
        Ok(module)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate;

    fn reference_shaders() -> Vec<Validated> {
        [(crate::GOURAUD_PATH, crate::GOURAUD_WGSL), (crate::PHONG_PATH, crate::PHONG_WGSL)]
            .into_iter()
            .map(|(path, source)| validate(source, path).unwrap())
            .collect()
    }

    #[test]
    fn reference_shaders_declare_every_constant() {
        for shader in reference_shaders() {
            let mut declared = shader.declared_overrides();
            declared.sort();
            assert_eq!(declared, [ATTENUATION, MAX_LIGHTS, NORMALS, SPECULAR], "{}", shader.path);
        }
    }

    #[test]
    fn constants_fold_for_every_specialisation() {
        for shader in reference_shaders() {
            for light_count in 0..=5 {
                for specular in [false, true] {
                    for attenuation in [false, true] {
                        let normals = light_count > 0;
                        let spec =
                            Specialisation { light_count, specular, attenuation, normals, ..Specialisation::FULL };
                        let constants = shader.pipeline_constants(Some(&spec));
                        assert_eq!(constants.len(), 4);
                        let folded = fold_overrides(&shader, &constants)
                            .unwrap_or_else(|e| panic!("{}: {spec:?} does not fold: {e}", shader.path));
                        // Every use of an override is now a constant with the value we set.
                        let value = |name: &str| {
                            let (_, c) =
                                folded.constants.iter().find(|(_, c)| c.name.as_deref() == Some(name)).unwrap();
                            folded.global_expressions[c.init].clone()
                        };
                        use naga::{Expression::Literal, Literal as L};
                        assert_eq!(value(MAX_LIGHTS), Literal(L::U32(light_count.min(4))), "{}", shader.path);
                        assert_eq!(value(SPECULAR), Literal(L::Bool(specular)), "{}", shader.path);
                        assert_eq!(value(ATTENUATION), Literal(L::Bool(attenuation)), "{}", shader.path);
                        assert_eq!(value(NORMALS), Literal(L::Bool(normals)), "{}", shader.path);
                        // The folded module is what a backend compiles: no override may be left in it.
                        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), Default::default())
                            .validate_resolved_overrides(&folded)
                            .unwrap_or_else(|e| panic!("{}: folded {spec:?} is invalid: {e}", shader.path));
                    }
                }
            }
        }
    }

    #[test]
    fn light_count_is_clamped_to_the_four_slots() {
        let spec = Specialisation { light_count: 9, specular: true, attenuation: false, ..Specialisation::FULL };
        let constants = override_constants(&spec);
        assert_eq!(constants[0], (MAX_LIGHTS.to_string(), 4.0));
        assert_eq!(constants[1], (SPECULAR.to_string(), 1.0));
        assert_eq!(constants[2], (ATTENUATION.to_string(), 0.0));
    }

    #[test]
    fn a_shader_without_overrides_gets_no_constants_and_undeclared_ones_are_rejected() {
        let source = "@fragment fn fs_main() -> @location(0) vec4<f32> { return vec4<f32>(1.0); }";
        let shader = validate(source, "student.wgsl").unwrap();
        assert!(shader.pipeline_constants(Some(&Specialisation::FULL)).is_empty());
        assert!(fold_overrides(&shader, &[]).is_ok());
        let err = fold_overrides(&shader, &override_constants(&Specialisation::FULL)).unwrap_err();
        assert!(err.to_string().contains("MAX_LIGHTS"), "{err}");
    }

    #[test]
    fn a_module_for_a_pipeline_is_folded_and_valid() {
        for shader in reference_shaders() {
            let spec = Specialisation { light_count: 2, specular: false, attenuation: true, ..Specialisation::FULL };
            let module = shader.for_pipeline(Some(&spec)).unwrap_or_else(|e| panic!("{}: {e}", shader.path));
            let max_lights = module.constants.iter().find(|(_, c)| c.name.as_deref() == Some(MAX_LIGHTS)).unwrap().1;
            assert_eq!(module.global_expressions[max_lights.init], naga::Expression::Literal(naga::Literal::U32(2)));
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), Default::default())
                .validate_resolved_overrides(&module)
                .unwrap_or_else(|e| panic!("{}: {e}", shader.path));
            // The validated module itself is untouched: the next specialisation starts from it.
            assert_eq!(shader.declared_overrides().len(), 4);
        }
    }
}
