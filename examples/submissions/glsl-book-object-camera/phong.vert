// Phong shading, the object's and the camera's matrices apart: uMVMatrixObject places the object in
// eye space; uMVMatrix, the camera's, carries the world-space light direction into eye space.
attribute vec3 aVertexPosition;
attribute vec3 aVertexNormal;

uniform mat4 uMVMatrixObject;
uniform mat4 uMVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNMatrix;
uniform vec3 uLightDirection;

varying vec3 vNormal;
varying vec3 vEyeVec;
varying vec3 vLightDir;

void main(void) {
    vec4 vertex = uMVMatrixObject * vec4(aVertexPosition, 1.0);
    vNormal = vec3(uNMatrix * vec4(aVertexNormal, 1.0));
    vLightDir = vec3(uMVMatrix * vec4(uLightDirection, 0.0));
    vEyeVec = -vec3(vertex.xyz);
    gl_Position = uPMatrix * vertex;
}
