#version 330 core
// Line-art overlay: the vertex colour, alpha-blended over the drawing.
in vec4 v_color;
out vec4 o_color;

void main() {
  o_color = v_color;
}
