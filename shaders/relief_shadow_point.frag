#version 330 core
// The self-shadow pass for a point light: render/shading.h formula 2 on the map's own bilinear heights —
// the march of relief_shadow.frag (relief_shadow.glsl) with every sample at low-pass level 0.
#include "relief_height.glsl"

const bool kLightOfSize = false;

float occluder_height(vec2 xy, vec2 t, float level) { return height_at(xy); }

#include "relief_shadow.glsl"
