// The self-shadow pass's march, shared by relief_shadow.frag (a light of size) and relief_shadow_point.frag
// (a point light); see relief_shadow.frag. Included after relief_height.glsl and the including file's
//   const bool kLightOfSize;                               whether samples read low-pass levels
//   float occluder_height(vec2 xy, vec2 t, float level);   the height a sample at relief point xy (map
//                                                          texel position t, low-pass level `level`) tests
// Two programs rather than a uniform switch: a GPU (and llvmpipe) runs both sides of a branch wherever
// neighbouring texels diverge, so the point light's lookups would pay for the soft light's.
in vec2 v_uv;  // 0..1 over the map, t = 0 at the image's top row (the framebuffer's bottom)
out vec4 o_visibility;

uniform sampler2D u_normal;           // normal.png bytes: n = normalize(rgb * 2 - 1), relief space
uniform int u_levels;                 // low-pass levels the march reads, 1 … (1: a point light)
uniform float u_light_size;           // the light's angular radius as a slope (formula 2b), ≥ 0
uniform sampler2DArray u_height_max;  // conservative maxima per low-pass level (layer) and mip level L ≥ 1
                                      // (relief_shadow.frag), mip level L stored as level L − 1
uniform int u_max_level;              // the coarsest mip level L, ≥ 1
uniform int u_shadow_max;             // shadow-march steps, upper bound
uniform int u_skip;                   // 1: skip through u_height_max; 0: test every sample

// Position of relief point xy in texel units (x right, y down, texel (i, j) spans [i, i+1) × [j, j+1)).
vec2 texel_position(vec2 xy) { return vec2(xy.x, u_extent.y - xy.y) / u_extent * u_texels; }

// The low-pass level (0 … u_levels − 1, fractional) for a sample s texels away: 0 while the penumbra
// light_size · s is at most a texel, beyond it log2 of the penumbra interpolated linearly between powers
// of two — for 2^ℓ ≤ r < 2^(ℓ+1), ℓ + r / 2^ℓ − 1, read off the float's exponent and mantissa as the CPU
// does.
float level_at(float s) {
  float radius = u_light_size * s;
  if (!(radius > 1.0)) return 0.0;
  uint bits = floatBitsToUint(radius);
  float exponent = float(int(bits >> 23u) - 127);
  float mantissa = uintBitsToFloat((bits & 0x007fffffu) | 0x3f800000u);
  return min(exponent + (mantissa - 1.0), float(u_levels - 1));
}

// The first sample index at or after i + 1 whose position may leave mip cell `cell` of level `mip` (taken
// one early when in doubt: that sample is then simply tested).
int leave_cell(ivec2 cell, int mip, int i, int steps, vec2 at, vec2 start, vec2 per_step) {
  vec2 low = vec2(cell << mip), high = vec2((cell + 1) << mip);
  // Beyond the map's edge the heights are the edge texels' (clamped): the cell extends outward.
  if (at.x < 0.0) low.x = -1e30;
  if (at.y < 0.0) low.y = -1e30;
  if (at.x >= u_texels.x) high.x = 1e30;
  if (at.y >= u_texels.y) high.y = 1e30;
  vec2 bound = mix(low, high, step(0.0, per_step));
  vec2 safe = vec2(abs(per_step.x) > 1e-9 ? per_step.x : 1e-9, abs(per_step.y) > 1e-9 ? per_step.y : 1e-9);
  vec2 leave = (bound - start) / safe;
  float next = floor(min(per_step.x == 0.0 ? 1e9 : leave.x, per_step.y == 0.0 ? 1e9 : leave.y));
  return max(i + 1, int(min(next, float(steps) + 1.0)));
}

float light_visibility(vec3 p) {
  vec3 to_light = u_light - p;
  if (to_light.z <= 0.0) return 0.0;
  float exit = min((u_top - p.z) / to_light.z, 1.0);
  vec3 d = to_light * exit;
  float reach = texel_travel(d);  // texels from p to the last sample
  int steps = clamp(int(ceil(reach)), 1, u_shadow_max);
  float bias = 0.002 * u_top + 1e-6;
  vec2 start = texel_position(p.xy);
  vec2 per_step = (texel_position(p.xy + d.xy) - start) / float(steps);  // texel motion per sample
  ivec2 last = ivec2(u_texels) - 1;
  int i = 1, mip = 1;
  // A pass skips a cell (and climbs a mip level), retries a failed cell one mip level finer, or tests a
  // sample (after a failed mip-1 check). Skips and tests each advance i, and every retry follows a climb:
  // at most 2 × 256 passes, so the bound never cuts a march short. (Both branches of the pass cost a
  // lookup wherever neighbouring texels' marches diverge, so the check and the test share one pass.)
  for (int pass = 0; pass < 4 * kLoopLimit && i <= steps; ++pass) {
    float f = float(i) / float(steps);
    vec3 q = p + f * d;
    vec2 at = start + float(i) * per_step;
    float level = kLightOfSize ? level_at(f * reach) : 0.0;
    if (u_skip != 0) {
      ivec2 cell = clamp(ivec2(floor(at)), ivec2(0), last) >> mip;
      if (q.z >= texelFetch(u_height_max, ivec3(cell, int(level)), mip - 1).r) {
        i = leave_cell(cell, mip, i, steps, at, start, per_step);
        mip = min(mip + 1, u_max_level);
        continue;
      }
      if (mip > 1) {
        --mip;
        continue;
      }
    }
    if (q.z < occluder_height(q.xy, at, level) - bias) return 0.0;
    ++i;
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
