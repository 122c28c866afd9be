#include "mesh/triangulate_polygon.h"

#include <cmath>
#include <numbers>

#include "core/geometry.h"

namespace relievo {

namespace {

using Point = glm::dvec2;

void add_fan(std::span<const uint32_t> polygon, std::vector<glm::uvec3>& triangles) {
  for (size_t k = 1; k + 1 < polygon.size(); ++k)
    triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
}

// The corners in the plane of the polygon's Newell normal, oriented counter-clockwise. Empty when the
// polygon has no area (all corners on a line, or a figure of eight that cancels out).
std::vector<Point> project(const std::vector<glm::vec3>& positions, std::span<const uint32_t> polygon) {
  glm::dvec3 normal(0.0);
  double extent = 0.0;
  const glm::dvec3 origin(positions[polygon[0]]);
  for (size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec3 a = glm::dvec3(positions[polygon[k]]) - origin;
    const glm::dvec3 b = glm::dvec3(positions[polygon[(k + 1) % polygon.size()]]) - origin;
    normal += glm::cross(a, b);
    extent = std::max(extent, glm::length(a));
  }
  const glm::dvec3 magnitude = glm::abs(normal);
  if (!(glm::length(normal) > 1e-12 * extent * extent)) return {};
  // Drop the dominant axis; the other two, taken in cyclic order, see the polygon counter-clockwise
  // when the normal points along +axis.
  const int axis =
      magnitude.x >= magnitude.y && magnitude.x >= magnitude.z ? 0 : (magnitude.y >= magnitude.z ? 1 : 2);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const bool flip = normal[axis] < 0.0;
  std::vector<Point> points(polygon.size());
  for (size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec3 p = glm::dvec3(positions[polygon[k]]) - origin;
    points[k] = flip ? Point(p[v], p[u]) : Point(p[u], p[v]);
  }
  return points;
}

// Convex: no corner turns clockwise, and the boundary goes around once (a pentagram turns left at
// every corner but twice around).
bool convex(const std::vector<Point>& points) {
  const size_t n = points.size();
  double turning = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const Point a = points[(k + n - 1) % n], b = points[k], c = points[(k + 1) % n];
    const Point in = b - a, out = c - b;
    const double cross = in.x * out.y - in.y * out.x, dot = glm::dot(in, out);
    if (cross < -1e-12 * glm::length(in) * glm::length(out)) return false;
    turning += std::atan2(cross, dot);
  }
  return turning < 3.0 * std::numbers::pi;
}

// Whether two edges that share no corner cross properly (each one's ends strictly on both sides of the
// other). Touching and overlapping edges are left to the ear test.
bool edges_cross(const std::vector<Point>& points) {
  const size_t n = points.size();
  for (size_t i = 0; i < n; ++i) {
    const Point a = points[i], b = points[(i + 1) % n];
    for (size_t j = i + 2; j < n; ++j) {
      if ((j + 1) % n == i) continue;  // the edge before i shares corner i
      const Point c = points[j], d = points[(j + 1) % n];
      const double c_side = orient(a, b, c), d_side = orient(a, b, d);
      const double a_side = orient(c, d, a), b_side = orient(c, d, b);
      if (((c_side > 0.0 && d_side < 0.0) || (c_side < 0.0 && d_side > 0.0)) &&
          ((a_side > 0.0 && b_side < 0.0) || (a_side < 0.0 && b_side > 0.0)))
        return true;
    }
  }
  return false;
}

// Ear clipping over a circular doubly linked list of the corners.
class EarClipper {
 public:
  explicit EarClipper(const std::vector<Point>& points) : points_(points), n_(points.size()) {
    prev_.resize(n_);
    next_.resize(n_);
    reflex_.resize(n_);
    for (size_t k = 0; k < n_; ++k) {
      prev_[k] = (k + n_ - 1) % n_;
      next_[k] = (k + 1) % n_;
    }
    for (size_t k = 0; k < n_; ++k) update(k);
  }

  // Appends the triangles as corner numbers; false when some step finds no ear (`corners` then holds
  // the ears cut so far, for the caller to drop).
  bool run(std::vector<glm::uvec3>& corners) {
    size_t remaining = n_, at = 0, tried = 0;
    corners.reserve(corners.size() + n_ - 2);
    while (remaining > 3) {
      if (tried == remaining) return false;  // a full lap without an ear
      if (steps_ > kEarTestBudget) return false;
      if (!ear(at)) {
        at = next_[at];
        ++tried;
        continue;
      }
      const size_t a = prev_[at], c = next_[at];
      corners.push_back({uint32_t(a), uint32_t(at), uint32_t(c)});
      next_[a] = c;
      prev_[c] = a;
      update(a);
      update(c);
      --remaining;
      at = c;
      tried = 0;
    }
    corners.push_back({uint32_t(prev_[at]), uint32_t(at), uint32_t(next_[at])});
    return true;
  }

 private:
  // A corner is convex when it turns counter-clockwise by more than rounding; reflex (or straight)
  // corners are the only ones that can lie inside an ear.
  void update(size_t k) {
    const Point a = points_[prev_[k]], b = points_[k], c = points_[next_[k]];
    const double scale = glm::length(b - a) * glm::length(c - b);
    reflex_[k] = !(orient(a, b, c) > 1e-12 * scale);
  }

  bool ear(size_t k) {
    if (reflex_[k]) return false;
    const size_t ia = prev_[k], ic = next_[k];
    const Point a = points_[ia], b = points_[k], c = points_[ic];
    for (size_t j = next_[ic]; j != ia; j = next_[j]) {
      ++steps_;
      if (!reflex_[j]) continue;
      const Point p = points_[j];
      if (p == a || p == b || p == c) continue;  // a repeated corner (a bridge to a hole) does not block
      if (orient(a, b, p) >= 0.0 && orient(b, c, p) >= 0.0 && orient(c, a, p) >= 0.0) return false;
    }
    return true;
  }

  const std::vector<Point>& points_;
  size_t n_;
  std::vector<size_t> prev_, next_;
  std::vector<bool> reflex_;
  // Corners looked at by the ear tests so far; a polygon that needs more than the budget (a crafted polygon
  // without ears at most steps would otherwise cost O(n³)) is left to the fan.
  static constexpr size_t kEarTestBudget = 200'000'000;
  size_t steps_ = 0;
};

}  // namespace

PolygonShape triangulate_polygon(const std::vector<glm::vec3>& positions, std::span<const uint32_t> polygon,
                                 std::vector<glm::uvec3>& triangles) {
  if (polygon.size() == 3) {
    add_fan(polygon, triangles);
    return PolygonShape::convex;
  }
  const std::vector<Point> projected = project(positions, polygon);
  // A corner that repeats the one before it adds a zero-length edge, which has no direction to turn
  // from: the turn there is read across it. Such corners are left out (their triangles have no area).
  std::vector<Point> points;
  std::vector<uint32_t> kept;
  for (size_t k = 0; k < projected.size(); ++k)
    if (points.empty() || projected[k] != points.back()) {
      points.push_back(projected[k]);
      kept.push_back(polygon[k]);
    }
  while (points.size() > 1 && points.back() == points.front()) {
    points.pop_back();
    kept.pop_back();
  }
  if (points.size() < 3) {
    add_fan(polygon, triangles);
    return PolygonShape::not_simple;
  }
  if (convex(points)) {
    add_fan(kept, triangles);
    return PolygonShape::convex;
  }
  if (points.size() > kMaxSplitCorners) return PolygonShape::too_large;
  std::vector<glm::uvec3> corners;
  if (edges_cross(points) || !EarClipper(points).run(corners)) {
    add_fan(polygon, triangles);
    return PolygonShape::not_simple;
  }
  for (const glm::uvec3& t : corners) triangles.push_back({kept[t.x], kept[t.y], kept[t.z]});
  return PolygonShape::concave;
}

}  // namespace relievo
