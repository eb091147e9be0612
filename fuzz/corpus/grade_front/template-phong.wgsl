// Sombreamento de Phong (Phong shading): your submission, starting from this template.
//
// The lighting model is evaluated once per FRAGMENT: the vertex shader passes the eye-space position
// and normal as varyings, the rasterizer interpolates them (perspective-correct, WGSL's default), and
// the fragment shader computes the colour with the interpolated normal, renormalized.
//
// As handed out this file is valid and follows the contract, but it only draws the ambient term:
// grading it says which scenes still fail. Fill in every TODO. The contract (bindings, fields, the
// colour equation and the conventions) is docs/CONTRACT.md. Check your file before handing it in:
//     shadecheck grade phong.wgsl --expect phong

// ---- Uniforms (the lecture's uniforms): the same for every vertex and fragment of a draw ----
// Do not change these declarations: the grader fills exactly these bindings, with this layout.

struct Transforms {
    model_view: mat4x4<f32>,     // M: object space -> eye space (camera at the origin, looking down -z)
    projection: mat4x4<f32>,     // eye space -> clip space (wgpu conventions: z in [0, 1])
    normal_matrix: mat3x3<f32>,  // K = (M^-1)^T of M's upper-left 3x3
};

struct Light {
    position: vec4<f32>,     // eye space. w == 1: positional light at xyz.
                             // w == 0: directional light; xyz is the direction the light travels.
    diffuse: vec3<f32>,      // C_l of the diffuse term
    specular: vec3<f32>,     // C_l of the specular term
    attenuation: vec3<f32>,  // (kc, kl, kq): positional lights are scaled by 1 / (kc + kl*d + kq*d*d)
};

struct Lighting {
    ambient: vec3<f32>,       // I_a, the scene's ambient light
    count: u32,               // lights in use, 0..=4
    lights: array<Light, 4>,
};

struct Material {
    ambient: vec3<f32>,    // C of the ambient term
    diffuse: vec3<f32>,    // C_m of the diffuse term
    specular: vec3<f32>,   // C_m of the specular term
    shininess: f32,        // n, >= 1
};

@group(0) @binding(0) var<uniform> transforms: Transforms;
@group(0) @binding(1) var<uniform> lighting: Lighting;
@group(0) @binding(2) var<uniform> material: Material;

// ---- Attributes: one value per vertex, from the vertex buffers (the lecture's ARRAY BUFFERs) ----

struct VertexInput {
    @location(0) position: vec3<f32>,  // object space
    @location(1) normal: vec3<f32>,    // object space, unit length
};

// ---- Varyings: written per vertex, interpolated, read per fragment. Your choice, but both sides must match. ----

struct Varyings {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) eye_position: vec3<f32>,  // p, in eye space
    @location(1) normal: vec3<f32>,        // N, in eye space
};

// The colour equation (the Phong reflection model: ambient + diffuse + specular) at the eye-space
// point p with the unit normal n. Everything here is in EYE SPACE: the camera sits at the origin.
fn shade(p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    // TODO E: the unit vector from the surface point towards the eye, E = normalize(-p).

    // Ambient term: R(i) = C(i) * I_a(i) for each channel i in {r, g, b}. Already done.
    var colour = material.ambient * lighting.ambient;

    // TODO: for each light j < lighting.count (only the lights in use, never all four slots):
    //   let light = lighting.lights[j];
    //   L: the unit vector from the surface point TOWARDS the light, and its attenuation att:
    //     directional light (light.position.w == 0): xyz is the direction its light TRAVELS,
    //       so L = normalize(-light.position.xyz), and att = 1 (a directional light is never attenuated).
    //     positional light (light.position.w == 1): L = normalize(light.position.xyz - p);
    //       with d = distance(light.position.xyz, p) and (kc, kl, kq) = light.attenuation,
    //       att = 1 / (kc + kl d + kq d^2). (light.position is already in eye space: do not multiply it by M.)
    //   Diffuse term (Lambert): C_m,d * C_l,d * max(N.L, 0), with material.diffuse and light.diffuse
    //     (max: a surface facing away from the light gets no diffuse light, never a negative one).
    //   Specular term (Phong), only where the light is in front of the surface (N.L > 0):
    //     C_m,s * C_l,s * max(R.E, 0)^n, with material.specular, light.specular and the shininess
    //     n = material.shininess; R = 2 (L.N) N - L is L reflected about N.
    //     (WGSL's reflect(l, n) is l - 2 (n.l) n = -R: mind the sign.)
    //   colour += att * (diffuse + specular)   (the terms are per channel: products of colours)

    return colour;
}

@vertex
fn vs_main(vertex: VertexInput) -> Varyings {
    // The position: object space -> eye space (M) -> clip space. Already done.
    let eye = transforms.model_view * vec4<f32>(vertex.position, 1.0);
    var out: Varyings;
    out.clip_position = transforms.projection * eye;
    out.eye_position = eye.xyz;
    // TODO: the normal in eye space. Normals are transformed by the normal matrix K = (M^-1)^T
    // (transforms.normal_matrix), not by M (under a non-uniform scale M tilts them off the surface).
    out.normal = vertex.normal;
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    // TODO: interpolation shortens the normal between the vertices: renormalize it here, then
    // compute the colour per fragment at the interpolated eye-space position.
    let colour = shade(in.eye_position, in.normal);
    return vec4<f32>(colour, 1.0);  // opaque: alpha 1
}
