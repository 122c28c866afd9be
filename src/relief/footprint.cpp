#include "relief/footprint.h"

#include <algorithm>
#include <cmath>

namespace relievo {

bool stroke_footprint(const Stroke& stroke, float min_width_px, Footprint* out) {
  const float length = stroke.length_px(), width = stroke.width_px();
  const glm::vec2 dir = stroke.direction;
  if (!std::isfinite(stroke.position.x) || !std::isfinite(stroke.position.y) || !std::isfinite(length) ||
      !std::isfinite(width) || !std::isfinite(dir.x) || !std::isfinite(dir.y) || !(stroke.size > 0.0f))
    return false;
  const float w = std::max(width, std::max(min_width_px, 1e-3f));
  const float l = std::max(length, w);
  const float dir_len = glm::length(dir);
  out->center = stroke.position;
  out->direction = dir_len > 1e-6f ? dir / dir_len : glm::vec2(1.0f, 0.0f);
  out->half_length = 0.5f * l;
  out->half_width = 0.5f * w;
  out->color = glm::clamp(stroke.color, glm::vec3(0.0f), glm::vec3(1.0f));
  if (!std::isfinite(out->color.x + out->color.y + out->color.z)) out->color = glm::vec3(0.5f);
  return true;
}

float footprint_distance(const Footprint& f, glm::vec2 p, FootprintShape shape) {
  const glm::vec2 d = p - f.center;
  const float u = glm::dot(d, f.direction), v = f.direction.x * d.y - f.direction.y * d.x;
  if (shape == FootprintShape::capsule) {
    const float half_segment = f.half_length - f.half_width;
    const float along = std::max(std::abs(u) - half_segment, 0.0f);
    return std::sqrt(along * along + v * v) - f.half_width;
  }
  // Ellipse: the distance along the ray from the centre, |d| − r_e, with r_e the ellipse's radius in
  // that direction (|d| / r for r the radius in the unit-circle frame).
  const float eu = u / f.half_length, ev = v / f.half_width;
  const float r = std::sqrt(eu * eu + ev * ev);
  if (r < 1e-12f) return -f.half_width;
  const float axis = std::sqrt(u * u + v * v) / r;
  return (r - 1.0f) * axis;
}

size_t footprint_under(std::span<const Footprint> footprints, glm::vec2 p, FootprintShape shape) {
  size_t best = 0;
  float best_d = footprint_distance(footprints[0], p, shape);
  for (size_t i = 1; i < footprints.size(); ++i) {
    const float d = footprint_distance(footprints[i], p, shape);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

}  // namespace relievo
