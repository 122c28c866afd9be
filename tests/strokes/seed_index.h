// Test-side helpers for the stroke tests: a bucket index over points for nearest/within queries, so the
// checks stay independent of the sampler's own grid.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace relievo::test {

/// Points bucketed in square cells of a given size.
class PointIndex {
 public:
  PointIndex(const std::vector<glm::vec2>& points, float cell, int width, int height)
      : points_(points), cell_(cell), columns_(int(std::ceil(float(width) / cell)) + 1),
        rows_(int(std::ceil(float(height) / cell)) + 1), buckets_(size_t(columns_) * size_t(rows_)) {
    for (size_t i = 0; i < points.size(); ++i) buckets_[bucket(points[i])].push_back(i);
  }

  /// Distance from p to the nearest point, searching up to `limit` px (infinity when none is closer).
  float nearest_distance(glm::vec2 p, float limit) const {
    float best = std::numeric_limits<float>::infinity();
    visit(p, limit, [&](size_t i) { best = std::min(best, glm::distance(p, points_[i])); });
    return best <= limit ? best : std::numeric_limits<float>::infinity();
  }

  /// Calls f(index) for every point whose bucket lies within `radius` of p (a superset of the disk).
  template <class F>
  void visit(glm::vec2 p, float radius, F&& f) const {
    const int x0 = std::max(0, int(std::floor((p.x - radius) / cell_)));
    const int x1 = std::min(columns_ - 1, int(std::floor((p.x + radius) / cell_)));
    const int y0 = std::max(0, int(std::floor((p.y - radius) / cell_)));
    const int y1 = std::min(rows_ - 1, int(std::floor((p.y + radius) / cell_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (size_t i : buckets_[size_t(y) * size_t(columns_) + size_t(x)]) f(i);
  }

 private:
  size_t bucket(glm::vec2 p) const {
    const int x = std::clamp(int(std::floor(p.x / cell_)), 0, columns_ - 1);
    const int y = std::clamp(int(std::floor(p.y / cell_)), 0, rows_ - 1);
    return size_t(y) * size_t(columns_) + size_t(x);
  }

  const std::vector<glm::vec2>& points_;
  float cell_;
  int columns_, rows_;
  std::vector<std::vector<size_t>> buckets_;
};

}  // namespace relievo::test
