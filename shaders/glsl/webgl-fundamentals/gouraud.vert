// Gouraud shading in WebGL Fundamentals' names: the lesson's point light, its colour per vertex.
attribute vec4 a_position;
attribute vec3 a_normal;

uniform mat4 u_worldViewProjection;
uniform mat4 u_world;
uniform mat4 u_worldInverseTranspose;
uniform vec3 u_lightWorldPosition;
uniform vec3 u_viewWorldPosition;
uniform vec4 u_color;
uniform float u_shininess;
uniform vec3 u_lightColor;
uniform vec3 u_specularColor;

varying vec4 v_color;

void main() {
    gl_Position = u_worldViewProjection * a_position;
    vec3 normal = normalize(mat3(u_worldInverseTranspose) * a_normal);
    vec3 surfaceWorldPosition = (u_world * a_position).xyz;
    vec3 toLight = normalize(u_lightWorldPosition - surfaceWorldPosition);
    vec3 toView = normalize(u_viewWorldPosition - surfaceWorldPosition);
    float light = dot(normal, toLight);
    float specular = 0.0;
    if (light > 0.0) {
        specular = pow(max(dot(reflect(-toLight, normal), toView), 0.0), u_shininess);
    }
    v_color = vec4(u_color.rgb * max(light, 0.0) * u_lightColor + specular * u_specularColor, 1.0);
}
