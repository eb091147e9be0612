#version 300 es
// Gouraud shading for three.js's RawShaderMaterial: the colour per vertex, the light in view space.
in vec3 position;
in vec3 normal;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec3 ambientLightColor;
uniform vec3 lightDirection;
uniform vec3 lightColor;
uniform vec3 lightSpecular;
uniform vec3 ambient;
uniform vec3 diffuse;
uniform vec3 specular;
uniform float shininess;

out vec3 vColour;

void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vec3 N = normalize(normalMatrix * normal);
    vec3 L = normalize(lightDirection);
    float nl = dot(N, L);
    vColour = ambientLightColor * ambient;
    if (nl > 0.0) {
        vColour += lightColor * diffuse * nl;
        vec3 R = reflect(-L, N);
        vColour += lightSpecular * specular * pow(max(dot(R, normalize(-mvPosition.xyz)), 0.0), shininess);
    }
    gl_Position = projectionMatrix * mvPosition;
}
