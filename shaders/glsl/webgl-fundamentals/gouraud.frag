// Gouraud: the colour computed per vertex arrives interpolated.
precision highp float;

varying vec4 v_color;

void main() {
    gl_FragColor = v_color;
}
