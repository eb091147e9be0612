//! The f32 uniform blocks converted to `lighting`'s types at the shading precision.

use lighting::{Light, LightSource, Material, Real, ReflectionModel, Terms, Vector3};
use scene::{Frame, Specialisation, Uniforms};

use crate::RenderError;

/// Everything `lighting::shade` needs besides the point and normal, plus the normal matrix K.
#[derive(Clone, Debug)]
pub(crate) struct ShadeInputs<V: Vector3> {
    /// I_a.
    pub ambient_light: V,
    /// The first `Lighting::count` slots only (the rest are decoys a conforming shader never reads).
    pub lights: Vec<Light<V>>,
    pub material: Material<V>,
    /// Which terms the colour equation sums (the assignment's reflection model).
    pub model: ReflectionModel,
    /// The specialisation's colour-equation terms (no specular for a model without one).
    pub terms: Terms,
    /// Whether the colour depends on n at all (some light is in use): if not, no K·n is computed.
    pub normals: bool,
    /// Columns of K = (M⁻¹)ᵀ, as the uniform block holds it.
    pub normal_matrix: [V; 3],
}

fn vec3<V: Vector3>(v: [f32; 3]) -> V {
    V::from_f64s(v.map(f64::from))
}

/// Every uniform a conforming shader reads is finite: the transforms, I_a, the material, and the used
/// light slots (the decoys past `count` may hold anything). A NaN there would make the colour NaN
/// (NaN · 0 is NaN), so it is refused with the field's contract name instead.
fn check_finite(u: &Uniforms) -> Result<(), RenderError> {
    let t = &u.transforms;
    let m = &u.material;
    let mut fields: Vec<(String, Vec<f32>)> = vec![
        ("transforms.model_view".into(), t.model_view.as_flattened().to_vec()),
        ("transforms.projection".into(), t.projection.as_flattened().to_vec()),
        ("transforms.normal_matrix".into(), t.normal_matrix.as_flattened().to_vec()),
        ("lighting.ambient".into(), u.lighting.ambient.to_vec()),
        ("material.ambient".into(), m.ambient.to_vec()),
        ("material.diffuse".into(), m.diffuse.to_vec()),
        ("material.specular".into(), m.specular.to_vec()),
        ("material.shininess".into(), vec![m.shininess]),
    ];
    for (i, l) in u.lighting.lights[..u.lighting.count as usize].iter().enumerate() {
        fields.push((format!("lighting.lights[{i}].position"), l.position.to_vec()));
        fields.push((format!("lighting.lights[{i}].diffuse"), l.diffuse.to_vec()));
        fields.push((format!("lighting.lights[{i}].specular"), l.specular.to_vec()));
        fields.push((format!("lighting.lights[{i}].attenuation"), l.attenuation.to_vec()));
    }
    match fields.into_iter().find_map(|(field, xs)| xs.into_iter().find(|x| !x.is_finite()).map(|value| (field, value)))
    {
        Some((field, value)) => Err(RenderError::NonFiniteUniform { field, value }),
        None => Ok(()),
    }
}

impl<V: Vector3> ShadeInputs<V> {
    /// Converts `frame`'s uniforms, to shade in reflection model `model`. A directional light (w = 0) becomes
    /// `LightSource::Directional { direction: xyz }` (its attenuation field ignored), any other w a
    /// `Positional` light at xyz with (kc, kl, kq).
    pub fn new(frame: &Frame, spec: &Specialisation, model: ReflectionModel) -> Result<Self, RenderError> {
        let Uniforms { transforms, lighting, material } = &frame.uniforms;
        if lighting.count > 4 {
            return Err(RenderError::LightCount { count: lighting.count });
        }
        check_finite(&frame.uniforms)?;
        let lights = lighting.lights[..lighting.count as usize]
            .iter()
            .map(|l| {
                let xyz = [l.position[0], l.position[1], l.position[2]];
                let source = if l.position[3] == 0.0 {
                    LightSource::Directional { direction: vec3(xyz) }
                } else {
                    LightSource::Positional {
                        position: vec3(xyz),
                        attenuation: l.attenuation.map(|k| V::Real::from_f64(f64::from(k))),
                    }
                };
                Light { source, diffuse: vec3(l.diffuse), specular: vec3(l.specular) }
            })
            .collect();
        let terms = Terms { specular: spec.specular && model.has_specular(), attenuation: spec.attenuation };
        Ok(ShadeInputs {
            ambient_light: vec3(lighting.ambient),
            lights,
            material: Material {
                ambient: vec3(material.ambient),
                diffuse: vec3(material.diffuse),
                specular: vec3(material.specular),
                shininess: V::Real::from_f64(f64::from(material.shininess)),
            },
            model,
            terms,
            normals: spec.normals,
            normal_matrix: transforms.normal_matrix.map(vec3),
        })
    }

    /// K·v, column by column as a GPU's mat3 × vec3: k₀ vₓ + k₁ v_y + k₂ v_z.
    pub fn transform_normal(&self, v: V) -> V {
        let [x, y, z] = v.to_array();
        let [k0, k1, k2] = self.normal_matrix;
        k0 * x + k1 * y + k2 * z
    }

    /// `lighting::shade` at eye-space point `p` with unit (or zero) normal `n`.
    pub fn shade(&self, p: V, n: V) -> V {
        lighting::shade(p, n, self.ambient_light, &self.lights, &self.material, self.model, self.terms)
    }
}
