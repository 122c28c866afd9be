#version 330 core
// Planar strokes: the stroke colour modulated by the brush texture (rgb: bristle tone, a: coverage),
// alpha-blended in painter's order; output sRGB-encoded with premultiplied alpha.
in vec2 v_uv;
in vec3 v_color;
out vec4 o_color;

uniform sampler2D u_brush;

#include "srgb.glsl"

void main() {
  vec4 brush = texture(u_brush, v_uv);
  if (brush.a <= 0.002) discard;
  o_color = vec4(srgb_encode(v_color * brush.rgb) * brush.a, brush.a);
}
