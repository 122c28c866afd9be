#version 330 core
// Line-art overlay: region boundaries, backbones and the stroke being drawn (lines), seed markers
// (triangles), in canvas pixels with a colour per vertex.
layout(location = 0) in vec2 a_position;  // canvas pixels
layout(location = 1) in vec4 a_color;     // display-encoded RGB, alpha

uniform mat4 u_canvas_to_clip;

out vec4 v_color;

void main() {
  v_color = a_color;
  gl_Position = u_canvas_to_clip * vec4(a_position, 0.0, 1.0);
}
