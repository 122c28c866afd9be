#version 330 core
// Relief mapping (Policarpo, Oliveira & Comba 2005) of a height field over the canvas. The march runs in
// relief space itself, where height and canvas share one unit (canvas width = 1): this is the length
// normalisation, so depth never exaggerates with the quad's size. Linear search for the first sample under
// the height field, binary refinement between the last two samples, then a second march toward the point
// light for self-shadowing. Step counts follow the distance the ray travels across the texture (more at
// grazing angles) and are bounded by the u_*_max uniforms.
#include "lighting.glsl"
#include "srgb.glsl"

in vec3 v_position;
out vec4 o_color;

uniform sampler2D u_height;   // relief units (R32F)
uniform sampler2D u_normal;   // unit normal, relief space, stored as n * 0.5 + 0.5
uniform sampler2D u_albedo;   // linear RGB (decoded on upload)
uniform vec2 u_extent;        // canvas size in relief units: (1, height / width)
uniform vec2 u_texels;        // map size in texels
uniform float u_top;          // z of the slab top: the largest height
uniform vec3 u_eye;           // perspective: eye position, relief space
uniform vec3 u_view_direction;// orthographic: unit viewing direction
uniform int u_orthographic;
uniform int u_linear_min;     // linear-search steps, lower and upper bound
uniform int u_linear_max;
uniform int u_binary_steps;
uniform int u_shadow_max;     // shadow-march steps, upper bound
uniform int u_self_shadowing;
uniform vec3 u_light;         // point light, relief space
uniform Material u_material;
uniform vec3 u_background;

const int kLoopLimit = 256;   // compile-time bound of every loop

vec2 uv_of(vec2 xy) { return vec2(xy.x / u_extent.x, 1.0 - xy.y / u_extent.y); }
float height_at(vec2 xy) { return texture(u_height, uv_of(xy)).r; }
float texel_travel(vec3 delta) { return length(delta.xy / u_extent * u_texels); }

// Ray parameter of the first intersection with the height field along p + t * d, t in [0, 1].
float intersect(vec3 p, vec3 d) {
  int steps = clamp(int(ceil(texel_travel(d))), u_linear_min, u_linear_max);
  float dt = 1.0 / float(steps);
  float before = 0.0, after = 1.0;
  for (int i = 1; i <= kLoopLimit && i <= steps; ++i) {
    float t = float(i) * dt;
    vec3 q = p + t * d;
    if (q.z <= height_at(q.xy)) { after = t; break; }
    before = t;
  }
  for (int i = 0; i < kLoopLimit && i < u_binary_steps; ++i) {
    float middle = 0.5 * (before + after);
    vec3 q = p + middle * d;
    if (q.z <= height_at(q.xy)) after = middle; else before = middle;
  }
  return after;
}

// 1 when the segment from the surface point p toward the light leaves the slab without passing under the
// height field, else 0.
float light_visibility(vec3 p) {
  vec3 to_light = u_light - p;
  if (to_light.z <= 0.0) return 0.0;
  float exit = min((u_top - p.z) / to_light.z, 1.0);
  vec3 d = to_light * exit;
  int steps = clamp(int(ceil(texel_travel(d))), 1, u_shadow_max);
  float bias = 0.002 * u_top + 1e-6;
  for (int i = 1; i <= kLoopLimit && i <= steps; ++i) {
    vec3 q = p + (float(i) / float(steps)) * d;
    if (q.z < height_at(q.xy) - bias) return 0.0;
  }
  return 1.0;
}

void main() {
  vec3 direction = u_orthographic == 1 ? u_view_direction : normalize(v_position - u_eye);
  if (direction.z >= -1e-4) discard;  // looking at the slab from below or edge-on
  // From the slab top down to the canvas (z = 0), where every ray ends at the latest.
  vec3 d = direction * (-v_position.z / direction.z);
  vec3 hit = v_position + intersect(v_position, d) * d;
  if (hit.x < 0.0 || hit.y < 0.0 || hit.x > u_extent.x || hit.y > u_extent.y) {
    o_color = vec4(srgb_encode(u_background), 1.0);
    return;
  }
  vec2 uv = uv_of(hit.xy);
  hit.z = texture(u_height, uv).r;
  vec3 n = normalize(texture(u_normal, uv).xyz * 2.0 - 1.0);
  vec3 albedo = texture(u_albedo, uv).rgb;
  vec3 l = normalize(u_light - hit);
  float lit = u_self_shadowing == 1 && dot(n, l) > 0.0 ? light_visibility(hit) : 1.0;
  o_color = vec4(srgb_encode(shade_point(albedo, n, l, -direction, lit, u_material)), 1.0);
}
