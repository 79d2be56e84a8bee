#version 330 core
// Shaded meshes and instanced markers: one model matrix and colour per instance.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 i_model;  // locations 2..5
layout(location = 6) in vec4 i_color;

uniform mat4 u_view_proj;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;

void main() {
  vec4 world = i_model * vec4(a_position, 1.0);
  // cofactor matrix = inverse transpose up to a scale, right for the non-uniform scales of arrow shafts
  mat3 m = mat3(i_model);
  mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
  v_world = world.xyz;
  v_normal = cofactor * a_normal;
  v_color = i_color;
  gl_Position = u_view_proj * world;
}
