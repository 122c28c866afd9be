#version 330 core
// The canvas quad at the top of the relief slab (z = u_top), in relief space: x right, y up, canvas width 1.
layout(location = 0) in vec3 a_position;

uniform mat4 u_view_projection;

out vec3 v_position;

void main() {
  v_position = a_position;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
