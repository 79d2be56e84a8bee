#version 330 core
// Two-sided shading: a key light from the camera's upper left, a sky/ground hemisphere, a little specular.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;

uniform vec3 u_eye;
uniform vec3 u_key_light;  // unit, world, toward the light
uniform float u_alpha;     // multiplies the colour's alpha (ghosted passes)

out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  if (dot(n, to_eye) < 0.0) n = -n;  // open meshes are seen from both sides
  float key = max(dot(n, u_key_light), 0.0);
  float hemi = 0.5 + 0.5 * n.z;
  float fill = max(dot(n, to_eye), 0.0);
  vec3 h = normalize(u_key_light + to_eye);
  float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.18;
  vec3 rgb = v_color.rgb * (0.36 + 0.14 * hemi + 0.45 * key + 0.20 * fill) + vec3(spec);
  o_color = vec4(min(rgb, vec3(1.0)), v_color.a * u_alpha);
}
