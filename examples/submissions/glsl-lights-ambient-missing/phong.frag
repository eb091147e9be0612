#version 300 es
// Example submission with one known mistake: ambient-missing (see crates/grade/src/mistakes_glsl.rs).
// Phong shading, lights profile: up to four lights, directional (w = 0: xyz is the way the light
// travels) or positional (w = 1) with attenuation 1 / (kc + kl d + kq d^2), all in eye space.
precision highp float;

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

in vec3 vNormal;
in vec3 vPosition;

out vec4 fragColor;

void main(void) {
    vec3 N = normalize(vNormal);
    vec3 E = normalize(-vPosition);
    vec4 color = vec4(0.0);
    for (int i = 0; i < MAX_LIGHTS; i++) {
        if (i >= uNumLights) break;
        vec3 L;
        float attenuation = 1.0;
        if (uLightPosition[i].w == 0.0) {
            L = normalize(-uLightPosition[i].xyz);
        } else {
            vec3 toLight = uLightPosition[i].xyz - vPosition;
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
    fragColor = color;
}
