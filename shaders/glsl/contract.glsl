// Student contract for GLSL ES submissions, v1 (normative): the GLSL ES counterpart of
// shaders/contract.wgsl, in the WebGL Beginner's Guide's names (Cantor & Jones, 2012, chapter 3).
// A submission is a vertex and a fragment shader — a pair of files (phong.vert + phong.frag, .vs/.fs,
// .vert.glsl/.frag.glsl) or one HTML page with <script type="x-shader/x-vertex"> and
// <script type="x-shader/x-fragment"> — in GLSL ES 1.00 (WebGL 1: no #version line, or #version 100)
// or GLSL ES 3.00 (WebGL 2: #version 300 es on the first line). Declare only what you use; every name
// must be one of these, with one of the types shown. The colour equation is the WGSL contract's.

// ---- Vertex inputs (both interfaces) ----
attribute vec3 aVertexPosition;   // object space (vec4 accepted, w = 1); GLSL ES 3.00: `in`
attribute vec3 aVertexNormal;     // object space, unit length

// ---- Transforms (both interfaces) ----
uniform mat4 uMVMatrix;   // M: object space -> eye space (camera at the origin, looking down -z)
uniform mat4 uPMatrix;    // eye space -> clip space, OpenGL conventions (z in [-w, w]), as the book's mat4.perspective
uniform mat4 uNMatrix;    // K = (M^-1)^T; its fourth row and column are (0, 0, 0, 1), so
                          // vec3(uNMatrix * vec4(aVertexNormal, w)) is K * normal for any w (mat3 accepted)

// ---- Material and ambient light (both interfaces); colours vec4 (alpha 1) or vec3 ----
uniform vec4 uMaterialAmbient;    // C of the ambient term
uniform vec4 uMaterialDiffuse;    // C_m of the diffuse term
uniform vec4 uMaterialSpecular;   // C_m of the specular term
uniform float uShininess;         // n, >= 1
uniform vec4 uLightAmbient;       // I_a, the scene's ambient light

// ---- Interface "book": one directional light, as in chapter 3 ----
uniform vec3 uLightDirection;     // eye space, the way the light TRAVELS: n.l is dot(N, -L), R = reflect(L, N)
uniform vec4 uLightDiffuse;       // C_l of the diffuse term
uniform vec4 uLightSpecular;      // C_l of the specular term
// Graded on the scenes with one directional light (a scene without lights is drawn with this light
// black); every other scene is listed as skipped, with the reason.

// ---- Interfaces "book-point" and "book-point-object": one positional light, as in chapter 3 ----
// uniform vec3 uLightPosition;   // book-point: eye space, the book's `vLightRay = vertex.xyz - uLightPosition`;
//                                // book-point-object: object space, the book's
//                                // `vec4 light = uMVMatrix * vec4(uLightPosition, 1.0)` (the grader sets M^-1 * p)
// uniform vec4 uLightDiffuse;    // C_l of the diffuse term
// uniform vec4 uLightSpecular;   // C_l of the specular term
// No attenuation: the light is graded unattenuated (kc = 1, kl = kq = 0). Graded on the scenes with
// one positional light, and those without lights. Both interfaces declare the same names, so the
// grader never guesses which: the instructor names it (`shadecheck grade --interface book-point`).

// ---- Interface "book-object-camera": the object's and the camera's matrices apart ----
// uniform mat4 uMVMatrixObject;  // the object's modelview: object space -> eye space (instead of uMVMatrix's role above)
// uniform mat4 uMVMatrix;        // here the camera's matrix V: world space -> eye space
// uniform vec3 uLightDirection;  // WORLD space, the way the light travels: vec3(uMVMatrix * vec4(uLightDirection, 0.0))
// uniform vec4 uLightDiffuse;    // C_l of the diffuse term
// uniform vec4 uLightSpecular;   // C_l of the specular term
// uNMatrix is uMVMatrixObject's normal matrix. World space is the grader's: a fixed camera V (see
// docs/INTERFACES.md). Recognised by uMVMatrixObject; graded like "book".

// ---- Interface "lights": up to four lights, directional or positional (instead of the book's three) ----
// const int MAX_LIGHTS = 4;      // loops must be bounded by a constant (WebGL 1, GLSL ES 1.00 Appendix A):
//                                // for (int i = 0; i < MAX_LIGHTS; i++) { if (i >= uNumLights) break; ... }
// uniform int uNumLights;                      // lights in use, 0..4
// uniform vec4 uLightPosition[MAX_LIGHTS];     // eye space. w == 1: positional at xyz;
//                                              // w == 0: directional, xyz the way the light travels
// uniform vec4 uLightDiffuse[MAX_LIGHTS];      // C_l of the diffuse term (vec3 accepted)
// uniform vec4 uLightSpecular[MAX_LIGHTS];     // C_l of the specular term (vec3 accepted)
// uniform vec3 uLightAttenuation[MAX_LIGHTS];  // (kc, kl, kq): positional lights are scaled by
//                                              // 1 / (kc + kl*d + kq*d*d); directional ones by 1
// Graded on the whole catalog. The interface is recognised from the declarations: any of these names
// (or an array uLightDiffuse/uLightSpecular) makes it "lights"; `vec3 uLightPosition` needs
// --interface (above); else it is "book". --interface NAME always decides.

// ---- What an interface leaves out ----
// A colour your shaders declare in neither stage is graded as: uMaterialAmbient, uMaterialDiffuse,
// uMaterialSpecular = 1; uLightDiffuse, uLightSpecular = white; uLightAmbient = none (I_a = 0). The
// report names each one it applied. A one-light interface with no light colour declared cannot turn
// its light off, so scenes without lights are then skipped.

// ---- Output ----
// Vertex stage: gl_Position = uPMatrix * (eye-space position). Fragment stage: gl_FragColor (GLSL ES 1.00)
// or one `out vec4` (GLSL ES 3.00), alpha 1. Varyings are your choice; the stages pair them by name.
