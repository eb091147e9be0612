// Sombreamento de Gouraud: a sua entrega, a partir deste template.
//
// O modelo de iluminação é aplicado uma vez por VÉRTICE, no vertex shader; a cor é passada ao
// fragment shader como um varying, que o rasterizador interpola sobre o triângulo
// (correta em perspectiva, o padrão do WGSL).
//
// Como é entregue, este arquivo é válido e segue o contrato, mas só desenha a componente ambiente:
// avaliá-lo diz quais cenas ainda falham. Complete cada TODO. O contrato (bindings, campos, a equação
// da cor e as convenções) está em docs/CONTRACT.pt-BR.md. Confira o seu arquivo antes de entregá-lo:
//     shadecheck grade gouraud.wgsl --expect gouraud --lang pt-BR

// ---- Uniforms (os uniforms da aula): os mesmos para todo vértice e fragmento de um desenho ----
// Não mude estas declarações: o corretor preenche exatamente estes bindings, com este layout.
// Elas são o texto do próprio contrato (shaders/contract.wgsl), por isso os comentários dentro dos
// structs ficam em inglês. Em português:
//   Transforms: model_view = M, a matriz modelview (espaço do objeto -> espaço do olho; a câmera fica
//               na origem olhando para -z); projection = espaço do olho -> espaço de recorte (z em [0, 1]);
//               normal_matrix = K = (M^-1)^T da parte 3x3 superior esquerda de M, a matriz normal.
//   Light:      position = no espaço do olho; w == 1: luz posicional em xyz; w == 0: luz direcional,
//               xyz é a direção em que a luz segue. diffuse / specular = C_l da componente difusa /
//               especular. attenuation = (kc, kl, kq): as luzes posicionais são multiplicadas por
//               1 / (kc + kl*d + kq*d*d).
//   Lighting:   ambient = I_a, a luz ambiente da cena; count = luzes em uso, de 0 a 4; lights = as 4 posições.
//   Material:   ambient = C da componente ambiente; diffuse / specular = C_m da componente difusa /
//               especular; shininess = o brilho, o expoente n, >= 1.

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

// ---- Attributes: um valor por vértice, dos vertex buffers (os ARRAY BUFFERs da aula) ----
// position: no espaço do objeto; normal: o vetor normal, no espaço do objeto, de comprimento 1.

struct VertexInput {
    @location(0) position: vec3<f32>,  // object space
    @location(1) normal: vec3<f32>,    // object space, unit length
};

// ---- Varyings: escritos por vértice, interpolados, lidos por fragmento. À sua escolha, mas os dois lados precisam bater. ----

struct Varyings {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) colour: vec3<f32>,  // a cor iluminada do vértice
};

// A equação da cor (o modelo de reflexão de Phong: ambiente + difusa + especular) no ponto p do espaço
// do olho com a normal unitária n. Tudo aqui está no ESPAÇO DO OLHO: a câmera fica na origem.
fn shade(p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    // TODO E: o vetor unitário do ponto da superfície para o olho, E = normalize(-p).

    // Componente ambiente: R(i) = C(i) * I_a(i) para cada canal i em {r, g, b}. Já está feita.
    var colour = material.ambient * lighting.ambient;

    // TODO: para cada luz j < lighting.count (só as luzes em uso, nunca as quatro posições):
    //   let light = lighting.lights[j];
    //   L: o vetor unitário do ponto da superfície PARA a luz, e a sua atenuação att:
    //     luz direcional (light.position.w == 0): xyz é a direção em que a sua luz SEGUE,
    //       então L = normalize(-light.position.xyz), e att = 1 (uma luz direcional nunca é atenuada).
    //     luz posicional (light.position.w == 1): L = normalize(light.position.xyz - p);
    //       com d = distance(light.position.xyz, p) e (kc, kl, kq) = light.attenuation,
    //       att = 1 / (kc + kl d + kq d^2). (light.position já está no espaço do olho: não a multiplique por M.)
    //   Reflexão difusa (Lambert): C_m,d * C_l,d * max(N.L, 0), com material.diffuse e light.diffuse
    //     (max: uma superfície voltada para o lado oposto da luz não recebe luz difusa, nunca uma negativa).
    //   Componente especular (Phong), só onde a luz está na frente da superfície (N.L > 0):
    //     C_m,s * C_l,s * max(R.E, 0)^n, com material.specular, light.specular e o brilho
    //     n = material.shininess; R = 2 (L.N) N - L é L refletido em torno de N.
    //     (O reflect(l, n) do WGSL é l - 2 (n.l) n = -R: cuidado com o sinal.)
    //   colour += att * (difusa + especular)   (as componentes são por canal: produtos de cores)

    return colour;
}

@vertex
fn vs_main(vertex: VertexInput) -> Varyings {
    // A posição: espaço do objeto -> espaço do olho (M) -> espaço de recorte. Já está feita.
    let eye = transforms.model_view * vec4<f32>(vertex.position, 1.0);
    // TODO: a normal unitária no espaço do olho. As normais são transformadas pela matriz normal
    // K = (M^-1)^T (transforms.normal_matrix), não por M (com uma escala não uniforme, M faz com que
    // deixem de ser perpendiculares à superfície); K não preserva comprimentos, então normalize o resultado.
    let n = vertex.normal;
    var out: Varyings;
    out.clip_position = transforms.projection * eye;
    out.colour = shade(eye.xyz, n);  // iluminação por vértice
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    return vec4<f32>(in.colour, 1.0);  // a cor interpolada, opaca: alfa 1
}
