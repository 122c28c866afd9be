#version 330 core
// Line art (mode 5): the drawing's canvas as one quad, corners from gl_VertexID (a triangle strip of 4).
// Canvas pixel space (origin top-left, y down) is mapped to clip space by u_canvas_to_clip.
uniform mat4 u_canvas_to_clip;
uniform vec2 u_canvas_size;  // pixels

out vec2 v_uv;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  v_uv = corner;  // texture row 0 is the image's top row, as canvas y = 0
  gl_Position = u_canvas_to_clip * vec4(corner * u_canvas_size, 0.0, 1.0);
}
