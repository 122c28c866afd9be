// shading: the exact lighting maths of Relievo's CPU renders. The viewer's GLSL (shaders/lighting.glsl,
// relief.frag, outline.vert/.frag) computes the same expressions, so a relief screenshot matches
// preview.png and the GL outline matches outline.png. Everything here is linear light; images are
// sRGB-encoded only when written (core/srgb.h).
//
// 1. Point light, Lambert + Blinn-Phong (shade_point), per texel of the relief maps:
//      n          unit normal decoded from normal.png: normalize(rgb / 255 · 2 − 1)
//      albedo     linear: srgb_decode(albedo.png rgb / 255)
//      p          the surface point in relief space: the texel centre's xy, z = the decoded height there
//      l          normalize(light − p), light a relief-space point (x right, y up, z above the canvas,
//                 canvas width = 1); no distance attenuation
//      v          unit direction to the eye; the preview looks straight down: v = (0, 0, 1)
//      h          normalize(l + v)
//      n·l        max(dot(n, l), 0)
//      highlight  n·l > 0 ? max(dot(n, h), 0)^shininess : 0
//      colour     albedo · (ambient + diffuse · n·l · lit) + specular · highlight · lit · mix(1, albedo,
//      metallic)
//    and the pixel is srgb_encode(clamp(colour, 0, 1)), rounded to 8 bits.
//
// 2. Self-shadowing (light_visibility): lit = 1 unless n·l > 0 and the segment toward the light passes
//    under the height field:
//      top        the largest height of the field (ReliefMaps::height_scale when the field is not flat)
//      t          light − p; if t.z ≤ 0 then lit = 0
//      d          t · min((top − p.z) / t.z, 1)                 (up to the slab top, or the light)
//      steps      clamp(ceil(|d.xy| / cell), 1, shadow_max)      (one step per texel crossed)
//      bias       0.002 · top + 1e-6
//      for i = 1..steps: q = p + (i / steps) · d; if q.z < H(q.xy) − bias then lit = 0
//    where H is the decoded height bilinearly interpolated between texel centres, clamped at the border
//    (GL_LINEAR + GL_CLAMP_TO_EDGE on a float texture; texture v = 1 − y / aspect, u = x).
//
// 2b. A light of size (the CPU preview; render/shadow_march.h): the same march, but sample i, s_i = (i /
//    steps) · |d.xy| / cell texels from p, tests q.z < H_ρ(q.xy) − bias, where H_ρ is H low-passed over
//    ρ = light_size · s_i texels (the penumbra of a light of angular radius atan(light_size) at that
//    distance): H itself for ρ ≤ 1, else the pyramid of H (each level [1 3 3 1] / 8 per axis of the one
//    below, halved) at level ℓ + ρ / 2^ℓ − 1 for 2^ℓ ≤ ρ < 2^(ℓ+1), bilinear within and linear between
//    the two levels around it, up to the coarsest level. light_size = 0 is formula 2. The viewer's shadow
//    pass (shaders/relief_shadow.frag) marches the same, on the same pyramid (low_pass_pyramid).
//
// 3. Inverted hull (adaptive-stylization-vertex-attributes.txt §3), pass 1: every vertex moves along its
//    outline normal (render/outline_normals.h: split normals averaged per position) by
//      e = lerp(t_min, t_max, clamp(red, 0, 1)) · R                 R = the model's bounding-sphere radius
//      constant width: e · |eye − vertex| / |eye − target|          (view distance, equal at the target)
//    and the back faces of the extruded mesh are drawn in the outline colour (depth-tested; with
//    "silhouette only" without depth test or write). Pass 2 draws the front faces unextruded, toon-shaded:
//      lambert    max(dot(n, l), 0), n the interpolated view-space normal (flipped toward the eye on a back
//                 face), l the unit view-space direction toward a directional light
//      band       min(floor(lambert · bands), bands − 1) / (bands − 1),  bands ≥ 2
//      colour     base · (ambient + (1 − ambient) · band)
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace relievo {

/// The Lambert + Blinn-Phong parameters of one material (what shaders/lighting.glsl calls Material).
struct Material {
  float ambient = 0.25f;    ///< constant term, fraction of the albedo
  float diffuse = 0.75f;    ///< Lambert weight
  float specular = 0.3f;    ///< Blinn-Phong weight
  float shininess = 40.0f;  ///< Blinn-Phong exponent
  float metallic = 0.0f;    ///< 0: white highlights, 1: highlights tinted by the albedo
};

/// Formula 1 above: the linear colour of a surface point.
/// @param albedo  linear RGB; n, l, v unit vectors (normal, toward the light, toward the eye)
/// @param lit     1 lit, 0 in shadow (light_visibility)
inline glm::vec3 shade_point(glm::vec3 albedo, glm::vec3 n, glm::vec3 l, glm::vec3 v, float lit,
                             const Material& m) {
  const float n_dot_l = std::max(glm::dot(n, l), 0.0f);
  const glm::vec3 h = glm::normalize(l + v);
  const float highlight = n_dot_l > 0.0f ? std::pow(std::max(glm::dot(n, h), 0.0f), m.shininess) : 0.0f;
  const glm::vec3 highlight_color = glm::mix(glm::vec3(1.0f), albedo, m.metallic);
  return albedo * (m.ambient + m.diffuse * n_dot_l * lit) + m.specular * highlight * lit * highlight_color;
}

/// Formula 2 above, over any height lookup `height(xy)` (relief units at a relief-space point, bilinear).
/// @param p     surface point, relief space; light: point light, relief space
/// @param top   the largest height of the field; cell: relief units per texel; shadow_max ≥ 1
template <class HeightAt>
float light_visibility(const HeightAt& height, glm::vec3 p, glm::vec3 light, float top, float cell,
                       int shadow_max) {
  const glm::vec3 to_light = light - p;
  if (to_light.z <= 0.0f) return 0.0f;
  const float exit = std::min((top - p.z) / to_light.z, 1.0f);
  const glm::vec3 d = to_light * exit;
  const int steps = std::clamp(int(std::ceil(glm::length(glm::vec2(d)) / cell)), 1, shadow_max);
  const float bias = 0.002f * top + 1e-6f;
  for (int i = 1; i <= steps; ++i) {
    const glm::vec3 q = p + (float(i) / float(steps)) * d;
    if (q.z < height(glm::vec2(q)) - bias) return 0.0f;
  }
  return 1.0f;
}

/// Formula 3, pass 1: the extrusion distance of one vertex, model units.
/// @param radius  bounding-sphere radius; view_distance = |eye − vertex|, reference = |eye − target|
inline float hull_extrusion(float red, float t_min, float t_max, float radius, bool constant_width,
                            float view_distance, float reference_distance) {
  const float t = (t_min + (t_max - t_min) * std::clamp(red, 0.0f, 1.0f)) * radius;
  return constant_width && reference_distance > 0.0f ? t * view_distance / reference_distance : t;
}

/// Formula 3, pass 2: the toon band of a Lambert term, in [0, 1].
inline float toon_band(float lambert, int bands) {
  const float b = float(std::max(bands, 2));
  return std::min(std::floor(std::max(lambert, 0.0f) * b), b - 1.0f) / (b - 1.0f);
}

/// Formula 3, pass 2: the linear toon colour of a front face.
inline glm::vec3 shade_toon(glm::vec3 base, glm::vec3 n, glm::vec3 l, int bands, float ambient) {
  return base * (ambient + (1.0f - ambient) * toon_band(glm::dot(n, l), bands));
}

}  // namespace relievo
