// The height field of the relief maps, shared by relief.frag and relief_shadow.frag.
// Included with #include "relief_height.glsl".
// Relief space: x right, y up, heights z in the same unit (canvas width = 1).

uniform sampler2D u_height;  // relief units (R32F), bilinear, clamped at the border
uniform vec2 u_extent;       // canvas size in relief units: (1, height / width)
uniform vec2 u_texels;       // map size in texels
uniform float u_top;         // the largest height of the field
uniform vec3 u_light;        // point light, relief space

const int kLoopLimit = 256;  // compile-time bound of every loop

vec2 uv_of(vec2 xy) { return vec2(xy.x / u_extent.x, 1.0 - xy.y / u_extent.y); }
float height_at(vec2 xy) { return texture(u_height, uv_of(xy)).r; }
// Texels a relief-space displacement crosses: |d.xy| / cell.
float texel_travel(vec3 d) { return length(d.xy / u_extent * u_texels); }
