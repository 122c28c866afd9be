#include "strokes/group_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace relievo {

namespace {

// Points spread over a stroke's footprint: its centre line offset by −w/2, 0 and +w/2 across it, and the
// two end caps reaching w/2 beyond its ends.
void footprint_points(const Stroke& s, std::vector<glm::vec2>* out) {
  std::vector<glm::vec2> line;
  if (s.path_points >= 2) {
    line.assign(s.path.begin(), s.path.begin() + s.path_points);
  } else {
    const glm::vec2 half = 0.5f * std::max(0.0f, s.length_px() - s.width_px()) * s.direction;
    line = {s.position - half, s.position + half};
  }
  const float hw = 0.5f * s.width_px();
  for (size_t k = 0; k < line.size(); ++k) {
    const glm::vec2 t = line[std::min(k + 1, line.size() - 1)] - line[k > 0 ? k - 1 : 0];
    const float length = glm::length(t);
    const glm::vec2 u = length > 1e-6f ? t / length : s.direction;
    const glm::vec2 n(-u.y, u.x);
    for (const float o : {-hw, 0.0f, hw}) out->push_back(line[k] + o * n);
    if (k == 0) out->push_back(line[k] - hw * u);
    if (k + 1 == line.size()) out->push_back(line[k] + hw * u);
  }
}

float median(std::vector<float> v) {
  if (v.empty()) return 0.0f;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

GroupShape group_shape(const std::vector<Stroke>& strokes, const Group& group) {
  std::vector<glm::vec2> points;
  for (const uint32_t i : group.strokes)
    if (i < strokes.size()) footprint_points(strokes[i], &points);
  GroupShape shape;
  if (points.empty()) return shape;
  glm::dvec2 mean(0.0);
  for (const glm::vec2& p : points) mean += glm::dvec2(p);
  mean /= double(points.size());
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (const glm::vec2& p : points) {
    const glm::dvec2 d = glm::dvec2(p) - mean;
    xx += d.x * d.x, xy += d.x * d.y, yy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
  const glm::vec2 u(float(std::cos(angle)), float(std::sin(angle))), n(-u.y, u.x);
  float lo_u = std::numeric_limits<float>::max(), hi_u = -lo_u, lo_n = lo_u, hi_n = -lo_u;
  for (const glm::vec2& p : points) {
    const float a = glm::dot(p, u), b = glm::dot(p, n);
    lo_u = std::min(lo_u, a), hi_u = std::max(hi_u, a), lo_n = std::min(lo_n, b), hi_n = std::max(hi_n, b);
  }
  shape.length = hi_u - lo_u;
  shape.width = hi_n - lo_n;
  if (shape.width > shape.length) std::swap(shape.width, shape.length);
  return shape;
}

GroupShapeStats group_shape_stats(const std::vector<Stroke>& strokes, const std::vector<Group>& groups,
                                  int canvas_width) {
  GroupShapeStats stats;
  std::vector<float> lengths, widths, aspects;
  const float scale = canvas_width > 0 ? 1.0f / float(canvas_width) : 0.0f;
  for (const Group& g : groups) {
    const GroupShape s = group_shape(strokes, g);
    if (!(s.length > 0.0f)) continue;
    lengths.push_back(s.length * scale);
    widths.push_back(s.width * scale);
    aspects.push_back(s.aspect());
  }
  stats.groups = lengths.size();
  stats.median_length = median(lengths);
  stats.median_width = median(widths);
  stats.median_aspect = median(aspects);
  return stats;
}

}  // namespace relievo
