// The height field of the relief maps and the shadow march toward a point light (render/shading.h,
// formula 2), shared by relief.frag and relief_shadow.frag. Included with #include "relief_height.glsl".
// Relief space: x right, y up, heights z in the same unit (canvas width = 1).

uniform sampler2D u_height;  // relief units (R32F), bilinear, clamped at the border
uniform vec2 u_extent;       // canvas size in relief units: (1, height / width)
uniform vec2 u_texels;       // map size in texels
uniform float u_top;         // the largest height of the field
uniform vec3 u_light;        // point light, relief space
uniform int u_shadow_max;    // shadow-march steps, upper bound

const int kLoopLimit = 256;  // compile-time bound of every loop

vec2 uv_of(vec2 xy) { return vec2(xy.x / u_extent.x, 1.0 - xy.y / u_extent.y); }
float height_at(vec2 xy) { return texture(u_height, uv_of(xy)).r; }
// Texels a relief-space displacement crosses: |d.xy| / cell.
float texel_travel(vec3 d) { return length(d.xy / u_extent * u_texels); }

// 1 when the segment from the surface point p toward the light leaves the slab without passing under the
// height field, else 0; one step per texel crossed, at most u_shadow_max.
float light_visibility(vec3 p) {
  vec3 to_light = u_light - p;
  if (to_light.z <= 0.0) return 0.0;
  float exit = min((u_top - p.z) / to_light.z, 1.0);
  vec3 d = to_light * exit;
  int steps = clamp(int(ceil(texel_travel(d))), 1, u_shadow_max);
  float bias = 0.002 * u_top + 1e-6;
  for (int i = 1; i <= kLoopLimit && i <= steps; ++i) {
    vec3 q = p + (float(i) / float(steps)) * d;
    if (q.z < height_at(q.xy) - bias) return 0.0;
  }
  return 1.0;
}
