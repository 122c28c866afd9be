#version 330 core
// The self-shadow pass: light visibility (0 or 1) at every texel centre of the relief maps for the current
// light, so the relief pass reads it instead of marching toward the light for every screen pixel. It runs
// again only when the light, the maps or the settings change. Texel centres are where the CPU preview
// shades.
//
// The march is render/shading.h formula 2b exactly, as render/shadow_march.h runs it for the CPU preview —
// the same sample points, one per texel crossed, up to u_shadow_max, the same test — with a light of size
// u_light_size: sample i, s texels from the shaded point, is tested against the occluder height low-passed
// over light_size · s texels, read from the low-pass levels in u_low_pass (view/height_pyramid.h: level ℓ
// is mip level ℓ, level 0 the map; one trilinear lookup is bilinear within the two levels around the
// sample's level and linear between them). A point light (light size 0: formula 2, on the map's own
// heights) is relief_shadow_point.frag, the same march.
//
// Runs of samples that provably pass are skipped: layer ℓ of u_height_max holds, per mip level L, the
// largest height any sample reading low-pass level ℓ or a coarser one inside each 2^L-texel cell can read
// (view/height_pyramid.h). A sample's level only grows along the ray and the ray rises toward the light,
// so once a sample is above its cell's maximum in the layer of its level, every later sample inside that
// cell is too, and the march jumps to the first sample past the cell. The result is the brute-force one
// (u_skip = 0 marches every sample, for tests); open canvas and tall, steep reliefs cost a few lookups
// instead of hundreds. The march itself is relief_shadow.glsl.
#include "relief_height.glsl"

uniform sampler2D u_low_pass;    // the low-pass levels as mip levels, trilinear, clamped to the edge
uniform vec2 u_low_pass_texels;  // its level-0 size P × Q (≥ the map's), texels

const bool kLightOfSize = true;

// The occluder height at map texel position t for a sample at low-pass level `level`: bilinear within
// the two levels around it, linear between them (trilinear filtering over the levels as mip levels; level
// 0 is the map's own bilinear height).
float occluder_height(vec2 xy, vec2 t, float level) {
  return textureLod(u_low_pass, t / u_low_pass_texels, level).r;
}

#include "relief_shadow.glsl"
