#version 300 es
// Phong shading in an instructor's own names (interface.toml beside this file), world space.
in vec3 inPosition;
in vec3 inNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vWorldPosition;
out vec3 vWorldNormal;

void main() {
    vec4 world = uModel * vec4(inPosition, 1.0);
    vWorldPosition = world.xyz;
    vWorldNormal = uNormalMatrix * inNormal;
    gl_Position = uProjection * uView * world;
}
