#version 330 core
// Inverted hull, pass 2: toon (N quantised bands), Lambert, or the vertex-colour view RGB(1, 1-r, 1-r) of
// the adaptive-stylization paper's Fig. 17, where r is the red (outline weight) channel.
in vec3 v_normal;
in vec3 v_position;
in vec4 v_color;
out vec4 o_color;

uniform int u_shading;          // 0 toon, 1 Lambert, 2 vertex-colour view
uniform int u_bands;            // toon bands, >= 2
uniform vec3 u_light_direction; // unit, view space, toward the light
uniform vec3 u_base_color;      // linear RGB of the surface
uniform float u_ambient;        // light in the darkest band / unlit side

#include "srgb.glsl"

void main() {
  if (u_shading == 2) {
    float r = clamp(v_color.r, 0.0, 1.0);
    o_color = vec4(1.0, 1.0 - r, 1.0 - r, 1.0);  // display values, as in the figure
    return;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float lambert = max(dot(n, u_light_direction), 0.0);
  if (u_shading == 0) {
    float bands = float(max(u_bands, 2));
    lambert = min(floor(lambert * bands), bands - 1.0) / (bands - 1.0);
  }
  o_color = vec4(srgb_encode(u_base_color * (u_ambient + (1.0 - u_ambient) * lambert)), 1.0);
}
