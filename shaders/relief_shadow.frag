#version 330 core
// The self-shadow pass: light visibility (0 or 1) at every texel centre of the relief maps for the current
// light, so the relief pass reads it instead of marching toward the light for every screen pixel. It runs
// again only when the light, the maps or the settings change. Texel centres are where the CPU preview
// shades.
//
// The march is render/shading.h formula 2 exactly — the same sample points, one per texel crossed, up to
// u_shadow_max, the same test — but skips runs of samples that provably pass: u_height_max holds, per
// mip level L, the largest height any bilinear sample inside each 2^L-texel cell can read (level 0 is the
// 3×3 maximum). The ray rises toward the light, so once a sample is above its cell's maximum, every later
// sample inside that cell is too, and the march jumps to the first sample past the cell. The result is the
// brute-force one; open canvas and tall, steep reliefs cost a few lookups instead of hundreds.
#include "relief_height.glsl"

in vec2 v_uv;  // 0..1 over the map, t = 0 at the image's top row (the framebuffer's bottom)
out vec4 o_visibility;

uniform sampler2D u_normal;      // normal.png bytes: n = normalize(rgb * 2 - 1), relief space
uniform sampler2D u_height_max;  // conservative maxima per mip level (see above), texel-addressed
uniform int u_max_level;         // its coarsest level
uniform int u_shadow_max;        // shadow-march steps, upper bound

// Position of relief point xy in texel units (x right, y down, texel (i, j) spans [i, i+1) × [j, j+1)).
vec2 texel_position(vec2 xy) { return vec2(xy.x, u_extent.y - xy.y) / u_extent * u_texels; }

float light_visibility(vec3 p) {
  vec3 to_light = u_light - p;
  if (to_light.z <= 0.0) return 0.0;
  float exit = min((u_top - p.z) / to_light.z, 1.0);
  vec3 d = to_light * exit;
  int steps = clamp(int(ceil(texel_travel(d))), 1, u_shadow_max);
  float bias = 0.002 * u_top + 1e-6;
  vec2 start = texel_position(p.xy);
  vec2 per_step = (texel_position(p.xy + d.xy) - start) / float(steps);  // texel motion per sample
  ivec2 last = ivec2(u_texels) - 1;
  int i = 1, level = 1;
  // Each sample costs at most two passes of this loop (a failed level-1 check, then the sample), plus
  // the climbs after skips: 4 × 256 covers every case, so the bound never cuts a march short.
  for (int pass = 0; pass < 4 * kLoopLimit && i <= steps; ++pass) {
    vec3 q = p + (float(i) / float(steps)) * d;
    if (level > 0) {
      vec2 at = start + float(i) * per_step;
      ivec2 cell = clamp(ivec2(floor(at)), ivec2(0), last) >> level;
      if (q.z >= texelFetch(u_height_max, cell, level).r) {
        // The first sample index whose position leaves this cell (taken one early when in doubt: that
        // sample is then simply tested).
        vec2 low = vec2(cell << level), high = vec2((cell + 1) << level);
        // Beyond the map's edge the heights are the edge texels' (clamped): the cell extends outward.
        if (at.x < 0.0) low.x = -1e30;
        if (at.y < 0.0) low.y = -1e30;
        if (at.x >= u_texels.x) high.x = 1e30;
        if (at.y >= u_texels.y) high.y = 1e30;
        vec2 bound = mix(low, high, step(0.0, per_step));
        vec2 safe = vec2(abs(per_step.x) > 1e-9 ? per_step.x : 1e-9, abs(per_step.y) > 1e-9 ? per_step.y : 1e-9);
        vec2 leave = (bound - start) / safe;
        float next = floor(min(per_step.x == 0.0 ? 1e9 : leave.x, per_step.y == 0.0 ? 1e9 : leave.y));
        i = max(i + 1, int(min(next, float(steps) + 1.0)));
        level = min(level + 1, u_max_level);
        continue;
      }
      --level;
      continue;
    }
    if (q.z < height_at(q.xy) - bias) return 0.0;
    ++i;
    level = 1;
  }
  return 1.0;
}

void main() {
  vec2 uv = v_uv;
  vec2 xy = vec2(uv.x * u_extent.x, (1.0 - uv.y) * u_extent.y);
  vec3 p = vec3(xy, texture(u_height, uv).r);
  vec3 n = normalize(texture(u_normal, uv).xyz * 2.0 - 1.0);
  // Texels facing away from the light are unlit anyway: skip their march.
  o_visibility = vec4(dot(n, normalize(u_light - p)) > 0.0 ? light_visibility(p) : 1.0);
}
