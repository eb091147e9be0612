// Example submission with one known mistake: normal-not-normalized (see crates/grade/src/mistakes_glsl.rs).
#ifdef GL_ES
precision highp float;
#endif

varying vec4 vFinalColor;

void main(void) {
    gl_FragColor = vFinalColor;
}
