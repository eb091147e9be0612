#version 300 es
precision highp float;

uniform vec3 uLightPos;
uniform vec3 uEye;
uniform vec3 uAmbient;
uniform vec3 uLightColor;
uniform vec3 uLightSpecular;
uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

in vec3 vWorldPosition;
in vec3 vWorldNormal;

out vec4 colour;

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPosition);
    vec3 E = normalize(uEye - vWorldPosition);
    float nl = dot(N, L);
    vec3 c = uKa * uAmbient;
    if (nl > 0.0) {
        c += uKd * uLightColor * nl;
        c += uKs * uLightSpecular * pow(max(dot(reflect(-L, N), E), 0.0), uShininess);
    }
    colour = vec4(c, 1.0);
}
