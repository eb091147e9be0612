// Example submission with two known mistakes at once, normal-not-normalized and diffuse-unclamped: the
// book's Lambert example (chapter 3: Gouraud shading, Lambert's reflection model) with n.l not clamped
// at 0 and the normal not normalized after the normal matrix, graded with
// `shadecheck grade --reflection lambert`: the hint names both. It declares no ambient and no specular
// uniform: the grader sets what is not declared by one rule (docs/CONTRACT.md) and says so.
attribute vec3 aVertexPosition;
attribute vec3 aVertexNormal;

uniform mat4 uMVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNMatrix;

uniform vec3 uLightDirection;
uniform vec4 uLightDiffuse;
uniform vec4 uMaterialDiffuse;

varying vec4 vFinalColor;

void main(void) {
    // The normal in eye space, and the light's direction (the way it travels).
    vec3 N = vec3(uNMatrix * vec4(aVertexNormal, 1.0));
    vec3 L = normalize(uLightDirection);

    float lambertTerm = dot(N, -L);

    vFinalColor = uMaterialDiffuse * uLightDiffuse * lambertTerm;
    vFinalColor.a = 1.0;

    gl_Position = uPMatrix * uMVMatrix * vec4(aVertexPosition, 1.0);
}
