#version 300 es
// Phong shading for three.js's RawShaderMaterial: lightDirection points towards the light.
precision highp float;

uniform vec3 ambientLightColor;
uniform vec3 lightDirection;
uniform vec3 lightColor;
uniform vec3 lightSpecular;
uniform vec3 ambient;
uniform vec3 diffuse;
uniform vec3 specular;
uniform float shininess;

in vec3 vNormal;
in vec3 vViewPosition;

out vec4 fragColor;

void main() {
    vec3 N = vNormal;
    vec3 L = normalize(lightDirection);
    float nl = dot(N, L);
    vec3 colour = ambientLightColor * ambient;
    if (nl > 0.0) {
        colour += lightColor * diffuse * nl;
        vec3 R = reflect(-L, N);
        colour += lightSpecular * specular * pow(max(dot(R, normalize(vViewPosition)), 0.0), shininess);
    }
    fragColor = vec4(colour, 1.0);
}
