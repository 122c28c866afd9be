#version 330 core
// Line art: the drawing's grey (0 = ink, 1 = paper, already display-encoded as lineart.png) over paper
// that, with u_show_lic, carries the LIC image of the maximum-curvature field in a light tint: the ink
// multiplies the paper, so black stays black and the field shows between the hatches.
in vec2 v_uv;
out vec4 o_color;

uniform sampler2D u_drawing;
uniform sampler2D u_lic;
uniform int u_show_lic;
uniform vec3 u_lic_dark;        // the tint of LIC grey 0 (display-encoded)
uniform float u_lic_strength;   // 0: white paper, 1: the full LIC tint

void main() {
  float ink = texture(u_drawing, v_uv).r;
  vec3 paper = vec3(1.0);
  if (u_show_lic != 0) {
    float lic = texture(u_lic, v_uv).r;
    paper = mix(vec3(1.0), mix(u_lic_dark, vec3(1.0), lic), u_lic_strength);
  }
  o_color = vec4(paper * ink, 1.0);
}
