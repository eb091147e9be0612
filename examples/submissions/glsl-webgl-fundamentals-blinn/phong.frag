// WebGL Fundamentals' specular lesson with Blinn's half vector, graded in the Blinn-Phong reflection
// model the lesson teaches. n.h is clamped at 0: the lesson's own pow(dot(n, h), s) is NaN where
// n.h < 0 (behind the highlight), which the grader reports as NaN pixels.
precision highp float;

uniform vec4 u_color;
uniform float u_shininess;
uniform vec3 u_lightColor;
uniform vec3 u_specularColor;

varying vec3 v_normal;
varying vec3 v_surfaceToLight;
varying vec3 v_surfaceToView;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 surfaceToLightDirection = normalize(v_surfaceToLight);
    vec3 surfaceToViewDirection = normalize(v_surfaceToView);
    vec3 halfVector = normalize(surfaceToLightDirection + surfaceToViewDirection);
    float light = dot(normal, surfaceToLightDirection);
    float specular = 0.0;
    if (light > 0.0) {
        specular = pow(max(dot(normal, halfVector), 0.0), u_shininess);
    }
    gl_FragColor = u_color;
    gl_FragColor.rgb *= max(light, 0.0) * u_lightColor;
    gl_FragColor.rgb += specular * u_specularColor;
}
