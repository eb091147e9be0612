#version 300 es
// Gouraud: the colour computed per vertex arrives interpolated.
precision highp float;

in vec3 vColour;

out vec4 fragColor;

void main() {
    fragColor = vec4(vColour, 1.0);
}
