#version 330 core
in vec4 f_color;
uniform float u_alpha;
out vec4 o_color;
void main() { o_color = vec4(f_color.rgb, f_color.a * u_alpha); }
