// Example submission with two known mistakes at once: specular-unguarded and ambient-missing (see crates/outcome/locales/en/mistakes.ftl); the hint names both.
// Sombreamento de Phong: the project's reference shader and a model answer.
// The vertex shader passes the eye-space position and normal as varyings; the rasterizer interpolates
// them, and the colour equation is evaluated once per FRAGMENT with the renormalized normal.
// Bindings, attributes and the colour equation are those of shaders/contract.wgsl.

// ---- Uniforms: the same for every vertex and fragment of a draw ----

struct Transforms {
    model_view: mat4x4<f32>,     // M: object space -> eye space
    projection: mat4x4<f32>,     // eye space -> clip space
    normal_matrix: mat3x3<f32>,  // K = (M^-1)^T, for normals
};

struct Light {
    position: vec4<f32>,     // eye space; w == 0: directional (xyz = direction of travel), w == 1: positional
    diffuse: vec3<f32>,
    specular: vec3<f32>,
    attenuation: vec3<f32>,  // (kc, kl, kq)
};

struct Lighting {
    ambient: vec3<f32>,  // I_a
    count: u32,          // lights in use
    lights: array<Light, 4>,
};

struct Material {
    ambient: vec3<f32>,   // C
    diffuse: vec3<f32>,   // C_m,d
    specular: vec3<f32>,  // C_m,s
    shininess: f32,       // n
};

@group(0) @binding(0) var<uniform> transforms: Transforms;
@group(0) @binding(1) var<uniform> lighting: Lighting;
@group(0) @binding(2) var<uniform> material: Material;

// Pipeline constants: the renderer may specialise this shader for one scene. The defaults compute
// everything; a specialised pipeline skips only terms that are exactly zero (or a factor exactly 1).
override MAX_LIGHTS: u32 = 4u;      // the loop never goes past this many lights
override SPECULAR: bool = true;     // false: no light in use has a specular contribution
override ATTENUATION: bool = true;  // false: every positional light in use has (kc, kl, kq) = (1, 0, 0)
override NORMALS: bool = true;      // false: no light is in use, so the colour does not depend on n

// ---- Attributes: one value per vertex, from the vertex buffers (the lecture's ARRAY BUFFERs) ----

struct VertexInput {
    @location(0) position: vec3<f32>,  // object space
    @location(1) normal: vec3<f32>,    // object space, unit length
};

// ---- Varyings: written per vertex, interpolated, read per fragment ----

struct Varyings {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) eye_position: vec3<f32>,  // p, in eye space
    @location(1) normal: vec3<f32>,        // K * normal, unit length at the vertices (not in between)
};

// The colour equation at the eye-space point p with unit normal n.
fn shade(p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    let e = normalize(-p);  // towards the eye (the camera sits at the origin)
    var colour = vec3<f32>(0.0);
    for (var j = 0u; j < min(lighting.count, MAX_LIGHTS); j++) {
        let light = lighting.lights[j];
        var l: vec3<f32>;  // towards the light
        var att = 1.0;
        if light.position.w == 0.0 {
            l = normalize(-light.position.xyz);  // directional: never attenuated
        } else {
            l = normalize(light.position.xyz - p);
            if ATTENUATION {
                let d = distance(light.position.xyz, p);
                let k = light.attenuation;
                att = 1.0 / (k.x + k.y * d + k.z * d * d);
            }
        }
        let n_dot_l = dot(n, l);
        var term = material.diffuse * light.diffuse * max(n_dot_l, 0.0);
        if SPECULAR {
            let r = 2.0 * n_dot_l * n - l;  // l reflected about n
            term += material.specular * light.specular * pow(max(dot(r, e), 0.0), material.shininess);
        }
        colour += att * term;
    }
    return colour;
}

@vertex
fn vs_main(vertex: VertexInput) -> Varyings {
    let eye = transforms.model_view * vec4<f32>(vertex.position, 1.0);
    var out: Varyings;
    out.clip_position = transforms.projection * eye;
    out.eye_position = eye.xyz;
    out.normal = vec3<f32>(0.0);
    if NORMALS {
        out.normal = normalize(transforms.normal_matrix * vertex.normal);
    }
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    // Interpolation shortens the normal between the vertices: renormalize before lighting.
    return vec4<f32>(shade(in.eye_position, normalize(in.normal)), 1.0);  // lighting per fragment
}
