#include "strokes/stroke_colors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/rng.h"

namespace relievo {

glm::vec3 linear_to_oklab(glm::vec3 c) {
  const float l = std::cbrt(0.4122214708f * c.r + 0.5363325363f * c.g + 0.0514459929f * c.b);
  const float m = std::cbrt(0.2119034982f * c.r + 0.6806995451f * c.g + 0.1073969566f * c.b);
  const float s = std::cbrt(0.0883024619f * c.r + 0.2817188376f * c.g + 0.6299787005f * c.b);
  return {0.2104542553f * l + 0.7936177850f * m - 0.0040720468f * s,
          1.9779984951f * l - 2.4285922050f * m + 0.4505937099f * s,
          0.0259040371f * l + 0.7827717662f * m - 0.8086757660f * s};
}

glm::vec3 oklab_to_linear(glm::vec3 lab) {
  const float l = lab.x + 0.3963377774f * lab.y + 0.2158037573f * lab.z;
  const float m = lab.x - 0.1055613458f * lab.y - 0.0638541728f * lab.z;
  const float s = lab.x - 0.0894841775f * lab.y - 1.2914855480f * lab.z;
  const float l3 = l * l * l, m3 = m * m * m, s3 = s * s * s;
  return {4.0767416621f * l3 - 3.3077115913f * m3 + 0.2309699292f * s3,
          -1.2684380046f * l3 + 2.6097574011f * m3 - 0.3413193965f * s3,
          -0.0041960863f * l3 - 0.7034186147f * m3 + 1.7076147010f * s3};
}

namespace {

void validate(const StrokeColorParams& p) {
  if (!(p.lightness_jitter >= 0.0f && p.lightness_jitter <= 1.0f))
    throw InputError("stroke colours: lightness_jitter must be in [0, 1]");
  if (!(p.chroma_jitter >= 0.0f && p.chroma_jitter <= 1.0f))
    throw InputError("stroke colours: chroma_jitter must be in [0, 1]");
  if (!(p.hue_jitter >= 0.0f && p.hue_jitter <= 180.0f))
    throw InputError("stroke colours: hue_jitter must be in [0, 180] degrees");
  if (!(p.group_drift >= 0.0f && p.group_drift <= 1.0f))
    throw InputError("stroke colours: group_drift must be in [0, 1]");
}

// Three uniform variates in [−1, 1) from a stroke's key.
glm::vec3 fresh_jitter(uint32_t key) {
  Rng rng(key, 0x636f6c6fu);
  const float a = rng.uniform(-1.0f, 1.0f), b = rng.uniform(-1.0f, 1.0f), c = rng.uniform(-1.0f, 1.0f);
  return {a, b, c};
}

glm::vec3 jittered(glm::vec3 rgb, glm::vec3 jitter, const StrokeColorParams& p) {
  glm::vec3 lab = linear_to_oklab(glm::clamp(rgb, glm::vec3(0.0f), glm::vec3(1.0f)));
  const float chroma = std::hypot(lab.y, lab.z);
  const float hue = std::atan2(lab.z, lab.y) + jitter.z * p.hue_jitter * std::numbers::pi_v<float> / 180.0f;
  const float new_chroma = std::max(0.0f, chroma * (1.0f + jitter.y * p.chroma_jitter));
  lab.x = std::clamp(lab.x + jitter.x * p.lightness_jitter, 0.0f, 1.0f);
  lab.y = new_chroma * std::cos(hue);
  lab.z = new_chroma * std::sin(hue);
  return glm::clamp(oklab_to_linear(lab), glm::vec3(0.0f), glm::vec3(1.0f));
}

}  // namespace

void jitter_stroke_colors(std::vector<Stroke>* strokes, std::vector<Group>* groups, const StrokeColorParams& p) {
  validate(p);
  for (const Group& g : *groups)
    for (const uint32_t i : g.strokes)
      if (i >= strokes->size()) throw InputError("stroke colours: group holds stroke index " + std::to_string(i));
  // An AR(1) walk along each group: the carried share keeps the walk's spread equal to a fresh draw's.
  const float carry = p.group_drift, fresh = std::sqrt(std::max(0.0f, 1.0f - carry * carry));
  for (Group& g : *groups) {
    glm::vec3 walk(0.0f), mean(0.0f);
    for (size_t k = 0; k < g.strokes.size(); ++k) {
      Stroke& s = (*strokes)[g.strokes[k]];
      const glm::vec3 draw = fresh_jitter(s.key);
      walk = k == 0 ? draw : carry * walk + fresh * draw;
      s.color = jittered(s.color, glm::clamp(walk, glm::vec3(-1.0f), glm::vec3(1.0f)), p);
      mean += s.color;
    }
    if (!g.strokes.empty()) g.mean_color = mean / float(g.strokes.size());
  }
}

}  // namespace relievo
