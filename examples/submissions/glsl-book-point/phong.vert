// Example submission: the book's positional light in eye space (chapter 3), graded with
// `shadecheck grade --interface book-point`.
// Phong shading: the model answer in the WebGL Beginner's Guide's conventions (chapter 3),
// book-point interface (one positional light, eye space). The vertex stage passes the eye-space
// normal, the ray from the light to the vertex and the vector to the eye; each is affine in the
// vertex's eye position, so interpolating it is exact.
attribute vec3 aVertexPosition;
attribute vec3 aVertexNormal;

uniform mat4 uMVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNMatrix;

uniform vec3 uLightPosition;

varying vec3 vNormal;
varying vec3 vLightRay;
varying vec3 vEyeVec;

void main(void) {
    vec4 vertex = uMVMatrix * vec4(aVertexPosition, 1.0);
    vNormal = vec3(uNMatrix * vec4(aVertexNormal, 1.0));
    vLightRay = vertex.xyz - uLightPosition;
    vEyeVec = -vec3(vertex.xyz);
    gl_Position = uPMatrix * vertex;
}
