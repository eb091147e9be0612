#version 300 es
// Phong shading, lights profile (GLSL ES 3.00, WebGL 2): the vertex stage passes the eye-space
// position and normal; the fragment stage lights up to four lights.
in vec3 aVertexPosition;
in vec3 aVertexNormal;

uniform mat4 uMVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNMatrix;

out vec3 vNormal;
out vec3 vPosition;

void main(void) {
    vec4 vertex = uMVMatrix * vec4(aVertexPosition, 1.0);
    vNormal = normalize(vec3(uNMatrix * vec4(aVertexNormal, 0.0)));
    vPosition = vertex.xyz;
    gl_Position = uPMatrix * vertex;
}
