#version 330 core
// Inverted hull, pass 1: every vertex pushed out along its (smoothed) outline normal by
// lerp(t_min, t_max, red), in object space; the renderer draws the back faces in the outline colour.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec3 a_outline_normal;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform float u_t_min;               // extrusion at red = 0, model units
uniform float u_t_max;               // extrusion at red = 1, model units
uniform int u_constant_width;        // 1: width multiplied by the view distance, so it stays on screen
uniform float u_reference_distance;  // view distance at which both settings agree

void main() {
  float t = mix(u_t_min, u_t_max, clamp(a_color.r, 0.0, 1.0));
  if (u_constant_width == 1) {
    float distance = length((u_model_view * vec4(a_position, 1.0)).xyz);
    t *= distance / u_reference_distance;
  }
  vec3 extruded = a_position + normalize(a_outline_normal) * t;
  gl_Position = u_projection * u_model_view * vec4(extruded, 1.0);
}
