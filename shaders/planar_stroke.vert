#version 330 core
// Planar strokes (mode 4): one textured quad per stroke, instanced. Canvas pixel space (origin top-left,
// y down) is mapped to clip space by u_canvas_to_clip.
layout(location = 0) in vec2 a_corner;      // quad corner in [-1, 1]^2: x along the stroke, y across
layout(location = 1) in vec2 a_center;      // per stroke: pixels
layout(location = 2) in vec2 a_direction;   // per stroke: unit long axis
layout(location = 3) in vec2 a_half_size;   // per stroke: half length, half width, pixels
layout(location = 4) in vec3 a_color;       // per stroke: linear RGB

uniform mat4 u_canvas_to_clip;

out vec2 v_uv;
out vec3 v_color;

void main() {
  vec2 across = vec2(-a_direction.y, a_direction.x);
  vec2 p = a_center + a_corner.x * a_half_size.x * a_direction + a_corner.y * a_half_size.y * across;
  v_uv = a_corner * 0.5 + 0.5;
  v_color = a_color;
  gl_Position = u_canvas_to_clip * vec4(p, 0.0, 1.0);
}
