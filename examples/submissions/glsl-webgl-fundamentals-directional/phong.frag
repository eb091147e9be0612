precision highp float;

varying vec3 v_normal;

uniform vec3 u_reverseLightDirection;
uniform vec4 u_color;

void main() {
  vec3 normal = normalize(v_normal);
  float light = max(dot(normal, normalize(u_reverseLightDirection)), 0.0);
  gl_FragColor = u_color;
  gl_FragColor.rgb *= light;
}
