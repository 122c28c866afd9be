#version 330 core
// Volumetric stroke meshes: the interpolated Gouraud colour, sRGB-encoded.
in vec3 v_color;
out vec4 o_color;

#include "srgb.glsl"

void main() { o_color = vec4(srgb_encode(v_color), 1.0); }
