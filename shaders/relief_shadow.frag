#version 330 core
// The self-shadow pass: light visibility (0 or 1) at every texel centre of the relief maps, for the current
// light, so the relief pass reads it instead of marching toward the light for every screen pixel. It runs
// again only when the light, the maps or the settings change. Texel centres are where the CPU preview
// shades, so both agree exactly there.
#include "relief_height.glsl"

in vec2 v_uv;           // 0..1 over the map, t = 0 at the image's top row (the framebuffer's bottom)
out vec4 o_visibility;

uniform sampler2D u_normal;  // normal.png bytes: n = normalize(rgb * 2 - 1), relief space

void main() {
  vec2 uv = v_uv;
  vec2 xy = vec2(uv.x * u_extent.x, (1.0 - uv.y) * u_extent.y);
  vec3 p = vec3(xy, texture(u_height, uv).r);
  vec3 n = normalize(texture(u_normal, uv).xyz * 2.0 - 1.0);
  // Texels facing away from the light are unlit anyway: skip their march.
  o_visibility = vec4(dot(n, normalize(u_light - p)) > 0.0 ? light_visibility(p) : 1.0);
}
