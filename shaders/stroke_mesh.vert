#version 330 core
// Volumetric stroke meshes (mode 3), Gouraud-shaded as in the volumetric-strokes paper §4: the point-light
// shading of lighting.glsl evaluated per vertex, the colour interpolated across each triangle.
#include "lighting.glsl"

layout(location = 0) in vec3 a_position;  // relief space
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;     // linear RGB

uniform mat4 u_view_projection;
uniform vec3 u_eye;     // relief space
uniform vec3 u_light;   // point light, relief space
uniform Material u_material;

out vec3 v_color;

void main() {
  vec3 n = normalize(a_normal);
  vec3 l = normalize(u_light - a_position);
  vec3 v = normalize(u_eye - a_position);
  v_color = shade_point(a_color.rgb, n, l, v, 1.0, u_material);
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
