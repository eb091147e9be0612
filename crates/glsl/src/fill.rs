//! What the grader puts in each name of an interface, as GLSL 4.50 over the contract's blocks: the
//! statements at the start of the lowered `main` that fill the student's uniform copies. The contract
//! holds the scene in eye space (M, P in WebGPU's depth range, K, lights in eye space, a directional
//! light's xyz the way it travels); each role is that value carried into its variable's space and
//! sign, and world space is V⁻¹·eye with the fixed camera [`crate::interface::VIEW`].

use crate::declarations::Declaration;
use crate::interface::{Role, Sign, Space, Variable, VIEW, VIEW_INVERSE};

/// The OpenGL projection D⁻¹·P from WebGPU's P, column-major: z_gl = 2 z − w.
const GL_FROM_WEBGPU: &str = "mat4(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0, 1.0)";

const M: &str = "shadecheck_transforms.model_view";
const K: &str = "shadecheck_transforms.normal_matrix";
/// M's translation t: M·p = A·p + t.
const T: &str = "shadecheck_transforms.model_view[3].xyz";

fn mat4(m: [[f32; 4]; 4]) -> String {
    let values: Vec<String> = m.iter().flatten().map(|v| format!("{v:?}")).collect();
    format!("mat4({})", values.join(", "))
}

fn colour(declared: &str, rgb: &str) -> String {
    if declared == "vec4" {
        format!("vec4({rgb}, 1.0)")
    } else {
        rgb.to_string()
    }
}

/// An eye-space point `p` (vec3) in `space`: object space is M⁻¹·p = A⁻¹·(p − t) with A⁻¹ = Kᵀ (no
/// `inverse`: naga has none), world space V⁻¹·p.
fn point(p: &str, space: Space) -> String {
    match space {
        Space::Eye => p.to_string(),
        Space::Object => format!("(transpose({K}) * ({p} - {T}))"),
        Space::World => format!("({} * vec4({p}, 1.0)).xyz", mat4(VIEW_INVERSE)),
    }
}

/// An eye-space direction `d` (vec3, the way the light travels) in `space` with `sign`.
fn direction(d: &str, space: Space, sign: Sign) -> String {
    let carried = match space {
        Space::Eye => d.to_string(),
        Space::Object => format!("(transpose({K}) * {d})"),
        Space::World => format!("(mat3({}) * {d})", mat4(VIEW_INVERSE)),
    };
    match sign {
        Sign::Travels => carried,
        Sign::Towards => format!("(-{carried})"),
    }
}

/// The value of `v` (declared as `d`) for light `#` (replaced by `shadecheck_lighting.lights[i]`).
fn light_value(v: &Variable, ty: &str) -> (String, String) {
    let l = "#";
    match v.role {
        Role::LightDirection => (
            direction(&format!("{l}.position.xyz"), v.space, v.sign),
            direction("vec3(0.0, 0.0, -1.0)", Space::Eye, Sign::Travels),
        ),
        Role::LightPosition if ty == "vec4" => (
            format!(
                "({l}.position.w != 0.0 ? vec4({}, 1.0) : vec4({}, 0.0))",
                point(&format!("{l}.position.xyz"), v.space),
                direction(&format!("{l}.position.xyz"), v.space, v.sign)
            ),
            "vec4(0.0, 0.0, -1.0, 0.0)".into(),
        ),
        Role::LightPosition => (point(&format!("{l}.position.xyz"), v.space), "vec3(0.0)".into()),
        Role::LightDiffuse => (colour(ty, &format!("{l}.diffuse")), colour(ty, "vec3(0.0)")),
        Role::LightSpecular => (colour(ty, &format!("{l}.specular")), colour(ty, "vec3(0.0)")),
        Role::SpecularColour => {
            (colour(ty, &format!("(shadecheck_material.specular * {l}.specular)")), colour(ty, "vec3(0.0)"))
        }
        Role::LightAttenuation => (format!("{l}.attenuation"), "vec3(1.0, 0.0, 0.0)".into()),
        _ => unreachable!("only a light's roles are per light"),
    }
}

/// The value of a scene-wide role.
fn value(v: &Variable, ty: &str) -> String {
    let world = format!("({} * {M})", mat4(VIEW_INVERSE));
    match v.role {
        Role::ModelView => M.into(),
        Role::Projection => format!("{GL_FROM_WEBGPU} * shadecheck_transforms.projection"),
        Role::NormalMatrix if ty == "mat3" => K.into(),
        Role::NormalMatrix => format!("mat4({K})"),
        Role::View => mat4(VIEW),
        Role::World => world,
        Role::WorldViewProjection => format!("{GL_FROM_WEBGPU} * shadecheck_transforms.projection * {M}"),
        // (W⁻¹)ᵀ with W = V⁻¹·M = [Rᵀ·A | t_W]: its linear part N = (A_W⁻¹)ᵀ = Rᵀ·K, and its bottom row
        // the transposed translation of W⁻¹, −Nᵀ·t_W.
        Role::WorldInverseTranspose => {
            let n = format!("(mat3({}) * {K})", mat4(VIEW_INVERSE));
            if ty == "mat3" {
                n
            } else {
                format!("shadecheck_inverse_transpose({n}, {world}[3].xyz)")
            }
        }
        Role::CameraPosition => point("vec3(0.0)", v.space),
        Role::LightCount => "int(shadecheck_lighting.count)".into(),
        Role::LightAmbient => colour(ty, "shadecheck_lighting.ambient"),
        Role::MaterialAmbient => colour(ty, "shadecheck_material.ambient"),
        Role::MaterialDiffuse => colour(ty, "shadecheck_material.diffuse"),
        Role::MaterialSpecular => colour(ty, "shadecheck_material.specular"),
        Role::Shininess => "shadecheck_material.shininess".into(),
        Role::Position | Role::Normal => unreachable!("attributes are not filled"),
        _ => unreachable!("a light's roles are filled per light"),
    }
}

/// The helper functions the statements may call, declared before the student's code.
pub const HELPERS: &str = "\
mat4 shadecheck_inverse_transpose(mat3 n, vec3 t) { vec3 s = -(transpose(n) * t); return mat4(vec4(n[0], s.x), vec4(n[1], s.y), vec4(n[2], s.z), vec4(0.0, 0.0, 0.0, 1.0)); }
";

/// The statement that fills the uniform copy `d` of interface variable `v`.
pub fn statement(v: &Variable, d: &Declaration) -> String {
    let ty = d.base_type.as_str();
    let name = &d.name;
    if !v.role.per_light() {
        return format!("    {name} = {};\n", value(v, ty));
    }
    let (each, none) = light_value(v, ty);
    match v.array {
        Some(n) => (0..n)
            .map(|i| format!("    {name}[{i}] = {};\n", each.replace('#', &format!("shadecheck_lighting.lights[{i}]"))))
            .collect(),
        None => format!(
            "    {name} = (shadecheck_lighting.count > 0u ? {} : {none});\n",
            each.replace('#', "shadecheck_lighting.lights[0]")
        ),
    }
}
