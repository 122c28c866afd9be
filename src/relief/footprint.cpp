#include "relief/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "strokes/streamline.h"

namespace relievo {

namespace {

// The centre line as points (a straight footprint gives its two ends).
int centre_line(const Footprint& f, std::array<glm::vec2, kStrokePathPoints>* points) {
  if (f.path_points >= 2) {
    std::copy(f.path.begin(), f.path.begin() + f.path_points, points->begin());
    return f.path_points;
  }
  const glm::vec2 half = (f.half_length - f.half_width) * f.direction;
  (*points)[0] = f.center - half;
  (*points)[1] = f.center + half;
  return 2;
}

}  // namespace

bool stroke_footprint(const Stroke& stroke, float min_width_px, Footprint* out) {
  const float length = stroke.length_px(), width = stroke.width_px();
  const glm::vec2 dir = stroke.direction;
  if (!std::isfinite(stroke.position.x) || !std::isfinite(stroke.position.y) || !std::isfinite(length) ||
      !std::isfinite(width) || !std::isfinite(dir.x) || !std::isfinite(dir.y) || !(stroke.size > 0.0f))
    return false;
  const float w = std::max(width, std::max(min_width_px, 1e-3f));
  const float l = std::max(length, w);
  const float dir_len = glm::length(dir);
  Footprint f;
  f.center = stroke.position;
  f.direction = dir_len > 1e-6f ? dir / dir_len : glm::vec2(1.0f, 0.0f);
  f.half_length = 0.5f * l;
  f.half_width = 0.5f * w;
  f.key = stroke.key;
  f.color = glm::clamp(stroke.color, glm::vec3(0.0f), glm::vec3(1.0f));
  if (!std::isfinite(f.color.x + f.color.y + f.color.z)) f.color = glm::vec3(0.5f);
  const int n = std::min<int>(stroke.path_points, kStrokePathPoints);
  if (n >= 2) {
    float arc = 0.0f;
    for (int k = 0; k + 1 < n; ++k) {
      const glm::vec2 a = stroke.path[size_t(k)], b = stroke.path[size_t(k + 1)];
      if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return false;
      arc += glm::distance(a, b);
    }
    f.path_points = uint8_t(n);
    std::copy(stroke.path.begin(), stroke.path.begin() + n, f.path.begin());
    f.center = point_at_arc(stroke.path.data(), n, 0.5f * arc);
    const glm::vec2 chord = stroke.path[size_t(n - 1)] - stroke.path[0];
    if (glm::length(chord) > 1e-6f) f.direction = glm::normalize(chord);
    f.half_length = 0.5f * arc + f.half_width;
  }
  *out = f;
  return true;
}

FootprintFrame footprint_frame(const Footprint& f, glm::vec2 p) {
  std::array<glm::vec2, kStrokePathPoints> points;
  const int n = centre_line(f, &points);
  FootprintFrame best;
  float best_distance = std::numeric_limits<float>::infinity(), start = 0.0f;
  for (int k = 0; k + 1 < n; ++k) {
    const glm::vec2 a = points[size_t(k)], ab = points[size_t(k + 1)] - a;
    const float segment = glm::length(ab);
    // A segment of no length (a round dab's centre line is a point) runs along the footprint's axis, so
    // its marks stay straight instead of ringing about the point.
    const glm::vec2 u = segment > 1e-6f ? ab / segment : f.direction;
    float s = glm::dot(p - a, u);  // arc length from a
    // The first segment reaches back past the start, the last one on past the end.
    if (k > 0) s = std::max(s, 0.0f);
    if (k + 2 < n) s = std::min(s, segment);
    const glm::vec2 d = p - (a + s * u);
    const float distance = glm::length(p - (a + std::clamp(s, 0.0f, segment) * u));
    // On a tie (points past a joint of zero-length segments) the last segment, which reaches on past the
    // end, frames the point.
    if (distance < best_distance || (k + 2 == n && distance <= best_distance)) {
      best_distance = distance;
      best.along = start + s;
      best.tangent = u;
      const float side = u.x * d.y - u.y * d.x;
      best.across = side < 0.0f ? -glm::length(d) : glm::length(d);
    }
    start += segment;
  }
  best.length = start;
  return best;
}

float centre_segment_distance2(const Footprint& f, int k, glm::vec2 p) {
  const glm::vec2 a = f.path[size_t(k)], ab = f.path[size_t(k + 1)] - a, ap = p - a;
  const float segment2 = glm::dot(ab, ab);
  const float t = segment2 > 0.0f ? std::clamp(glm::dot(ap, ab) / segment2, 0.0f, 1.0f) : 0.0f;
  const glm::vec2 d = ap - t * ab;
  return glm::dot(d, d);
}

float footprint_distance(const Footprint& f, glm::vec2 p, FootprintShape shape) {
  if (f.path_points < 2) {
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
  if (shape == FootprintShape::capsule) {
    // Curved capsule: the centre line swept by the disc, so the distance to the nearest segment.
    float best = std::numeric_limits<float>::infinity();
    for (int k = 0; k + 1 < f.path_points; ++k) best = std::min(best, centre_segment_distance2(f, k, p));
    return std::sqrt(best) - f.half_width;
  }
  // Curved ellipse: the ellipse in the centre line's frame (arc length along it, distance across it).
  const FootprintFrame frame = footprint_frame(f, p);
  const float u = frame.along - 0.5f * frame.length, v = frame.across;
  const float eu = u / f.half_length, ev = v / f.half_width;
  const float r = std::sqrt(eu * eu + ev * ev);
  if (r < 1e-12f) return -f.half_width;
  return (r - 1.0f) * std::sqrt(u * u + v * v) / r;
}

float footprint_distance_bound(const Footprint& f, glm::vec2 p, FootprintShape shape) {
  // Every point of the area lies within half_length of the centre (the centre line's arc midpoint).
  // For the curved ellipse the distance is measured in the (along, across) frame, whose radius is at
  // least |p − centre| / √2.
  const float reach = glm::length(p - f.center);
  const float bound = shape == FootprintShape::ellipse && f.path_points >= 2 ? reach * 0.70710677f : reach;
  // A little slack so rounding never makes the bound exceed the distance it bounds.
  return bound - f.half_length - 1e-5f * (reach + f.half_length);
}

BoundingBox footprint_bounds(const Footprint& f, FootprintShape shape) {
  if (shape == FootprintShape::ellipse || f.path_points < 2)
    return {f.center - glm::vec2(f.half_length), f.center + glm::vec2(f.half_length)};
  BoundingBox box{f.path[0], f.path[0]};
  for (int k = 1; k < f.path_points; ++k) {
    box.lo = glm::min(box.lo, f.path[size_t(k)]);
    box.hi = glm::max(box.hi, f.path[size_t(k)]);
  }
  box.lo -= glm::vec2(f.half_width);
  box.hi += glm::vec2(f.half_width);
  return box;
}

size_t footprint_under(std::span<const Footprint> footprints, glm::vec2 p, FootprintShape shape) {
  // The footprint whose lower bound is least is measured first; the others only where their bound does
  // not already rule them out. The answer is that of measuring them all.
  size_t first = 0;
  float first_bound = footprint_distance_bound(footprints[0], p, shape);
  for (size_t i = 1; i < footprints.size(); ++i) {
    const float bound = footprint_distance_bound(footprints[i], p, shape);
    if (bound < first_bound) first_bound = bound, first = i;
  }
  size_t best = first;
  float best_d = footprint_distance(footprints[first], p, shape);
  for (size_t i = 0; i < footprints.size(); ++i) {
    if (i == first || footprint_distance_bound(footprints[i], p, shape) > best_d) continue;
    const float d = footprint_distance(footprints[i], p, shape);
    if (d < best_d || (d == best_d && i < best)) best_d = d, best = i;
  }
  return best;
}

}  // namespace relievo
