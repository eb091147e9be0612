// Phong shading in WebGL Fundamentals' names: the lesson's colours (u_color the surface's,
// u_lightColor the light's, u_specularColor the highlight's), with Phong's reflection vector where
// the lesson uses the half vector, and n.l clamped at 0 where the lesson leaves it to the canvas.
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
    float light = dot(normal, surfaceToLightDirection);
    float specular = 0.0;
    if (light > 0.0) {
        vec3 reflected = reflect(-surfaceToLightDirection, normal);
        specular = pow(max(dot(reflected, surfaceToViewDirection), 0.0), u_shininess);
    }
    gl_FragColor = u_color;
    gl_FragColor.rgb *= max(light, 0.0) * u_lightColor;
    gl_FragColor.rgb += specular * u_specularColor;
}
