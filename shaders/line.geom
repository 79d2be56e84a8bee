#version 330 core
// Wide lines in a core profile: each segment becomes a quad `width` pixels across, pulled slightly toward the camera
// so that edges win over the faces they lie on.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec4 g_color[];
in float g_width[];

uniform vec2 u_viewport;    // pixels
uniform float u_depth_bias; // in NDC depth

out vec4 f_color;

void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  if (p0.w <= 1e-6 || p1.w <= 1e-6) return;  // behind the camera
  vec2 s0 = p0.xy / p0.w * u_viewport * 0.5;
  vec2 s1 = p1.xy / p1.w * u_viewport * 0.5;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 perp = vec2(-dir.y, dir.x);
  float half_width = 0.5 * g_width[0];
  // extend by half a width at each end so that joints close up
  vec2 ext = dir * half_width;
  vec2 off = perp * half_width;
  vec2 to_ndc = 2.0 / u_viewport;
  vec4 q[4];
  q[0] = vec4((s0 - ext - off) * to_ndc * p0.w, p0.z - u_depth_bias * p0.w, p0.w);
  q[1] = vec4((s0 - ext + off) * to_ndc * p0.w, p0.z - u_depth_bias * p0.w, p0.w);
  q[2] = vec4((s1 + ext - off) * to_ndc * p1.w, p1.z - u_depth_bias * p1.w, p1.w);
  q[3] = vec4((s1 + ext + off) * to_ndc * p1.w, p1.z - u_depth_bias * p1.w, p1.w);
  for (int i = 0; i < 4; ++i) {
    gl_Position = q[i];
    f_color = g_color[i < 2 ? 0 : 1];
    EmitVertex();
  }
  EndPrimitive();
}
