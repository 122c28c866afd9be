#version 330 core
// Inverted hull, pass 1: the outline colour.
uniform vec3 u_outline_color;
out vec4 o_color;

#include "srgb.glsl"

void main() { o_color = vec4(srgb_encode(u_outline_color), 1.0); }
