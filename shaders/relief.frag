#version 330 core
// Relief mapping (Policarpo, Oliveira & Comba 2005) of a height field over the canvas. The march runs in
// relief space itself, where height and canvas share one unit (canvas width = 1): this is the length
// normalisation, so depth never exaggerates with the quad's size. Linear search for the first sample under
// the height field, binary refinement between the last two samples. The step count follows the texels the
// view ray crosses in the slab (more at grazing angles), bounded by u_linear_max; a ray that crosses less
// than one texel (the straight top view) needs no search. Self-shadowing reads the visibility the shadow
// pass (relief_shadow.frag) marched toward the light; shading is lighting.glsl, as the CPU preview.
#include "lighting.glsl"
#include "relief_height.glsl"
#include "srgb.glsl"

in vec3 v_position;  // on the slab top
out vec4 o_color;

uniform sampler2D u_normal;   // normal.png bytes: n = normalize(rgb * 2 - 1), relief space
uniform sampler2D u_albedo;   // albedo.png bytes, sRGB-encoded
uniform sampler2D u_shadow;   // light visibility per texel (shadow pass)
uniform vec3 u_eye;           // perspective: eye position, relief space
uniform vec3 u_view_direction;// orthographic: unit viewing direction
uniform int u_orthographic;
uniform int u_linear_min;     // linear-search steps, lower and upper bound
uniform int u_linear_max;
uniform int u_binary_steps;
uniform int u_self_shadowing;
uniform Material u_material;
uniform vec3 u_background;

// Ray parameter of the first intersection with the height field along p + t * d, t in [0, 1].
float intersect(vec3 p, vec3 d) {
  float travel = texel_travel(d);
  if (travel < 1.0) return 1.0;  // stays within a texel: the hit is straight below
  int steps = clamp(int(ceil(travel)), u_linear_min, u_linear_max);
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
  vec3 albedo = srgb_decode(texture(u_albedo, uv).rgb);
  vec3 l = normalize(u_light - hit);
  float lit = u_self_shadowing == 1 && dot(n, l) > 0.0 ? texture(u_shadow, uv).r : 1.0;
  o_color = vec4(srgb_encode(shade_point(albedo, n, l, -direction, lit, u_material)), 1.0);
}
