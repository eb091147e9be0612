// Example submission with one known mistake: normal-not-normalized (see crates/grade/src/mistakes_glsl.rs).
// Gouraud shading, lights profile (GLSL ES 1.00, WebGL 1): the colour per vertex from up to four
// lights. The loop is bounded by a constant, as WebGL 1 requires (GLSL ES 1.00, Appendix A).
attribute vec3 aVertexPosition;
attribute vec3 aVertexNormal;

uniform mat4 uMVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNMatrix;

const int MAX_LIGHTS = 4;

uniform int uNumLights;
uniform vec4 uLightPosition[MAX_LIGHTS];
uniform vec4 uLightDiffuse[MAX_LIGHTS];
uniform vec4 uLightSpecular[MAX_LIGHTS];
uniform vec3 uLightAttenuation[MAX_LIGHTS];
uniform vec4 uLightAmbient;

uniform vec4 uMaterialAmbient;
uniform vec4 uMaterialDiffuse;
uniform vec4 uMaterialSpecular;
uniform float uShininess;

varying vec4 vFinalColor;

void main(void) {
    vec4 vertex = uMVMatrix * vec4(aVertexPosition, 1.0);
    vec3 P = vertex.xyz;
    vec3 N = vec3(uNMatrix * vec4(aVertexNormal, 0.0));
    vec3 E = normalize(-P);
    vec4 color = uLightAmbient * uMaterialAmbient;
    for (int i = 0; i < MAX_LIGHTS; i++) {
        if (i >= uNumLights) break;
        vec3 L;
        float attenuation = 1.0;
        if (uLightPosition[i].w == 0.0) {
            L = normalize(-uLightPosition[i].xyz);
        } else {
            vec3 toLight = uLightPosition[i].xyz - P;
            float d = length(toLight);
            L = normalize(toLight);
            vec3 k = uLightAttenuation[i];
            attenuation = 1.0 / (k.x + k.y * d + k.z * d * d);
        }
        float lambertTerm = dot(N, L);
        if (lambertTerm > 0.0) {
            vec3 R = reflect(-L, N);
            float specular = pow(max(dot(R, E), 0.0), uShininess);
            color += attenuation * (uLightDiffuse[i] * uMaterialDiffuse * lambertTerm
                                    + uLightSpecular[i] * uMaterialSpecular * specular);
        }
    }
    color.a = 1.0;
    vFinalColor = color;
    gl_Position = uPMatrix * vertex;
}
