#include "relief/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.h"

namespace relievo {

void Polygon::add_loop(std::span<const glm::vec2> loop_points) {
  if (loop_starts.empty()) loop_starts.push_back(0);
  points.insert(points.end(), loop_points.begin(), loop_points.end());
  loop_starts.push_back(uint32_t(points.size()));
}

uint32_t Polygon::next(uint32_t i) const {
  const auto it = std::upper_bound(loop_starts.begin(), loop_starts.end(), i);
  const uint32_t end = *it, start = *(it - 1);
  return i + 1 == end ? start : i + 1;
}

double signed_area2(std::span<const glm::vec2> loop) {
  double sum = 0.0;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 a(loop[i]), b(loop[(i + 1) % n]);
    sum += a.x * b.y - a.y * b.x;
  }
  return sum;
}

double perimeter(std::span<const glm::vec2> loop) {
  double sum = 0.0;
  for (size_t i = 0; i < loop.size(); ++i)
    sum += glm::distance(glm::dvec2(loop[i]), glm::dvec2(loop[(i + 1) % loop.size()]));
  return sum;
}

bool contains(std::span<const glm::vec2> loop, glm::vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const glm::vec2 a = loop[i], b = loop[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

namespace {

double point_segment_distance2(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec2 d = p - (a + t * ab);
  return glm::dot(d, d);
}

bool segments_cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 == 0.0 && o2 == 0.0) return false;  // collinear: the endpoint distances decide
  return o1 * o2 <= 0.0 && o3 * o4 <= 0.0;
}

double segment_distance2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance2(a, c, d), point_segment_distance2(b, c, d),
                   point_segment_distance2(c, a, b), point_segment_distance2(d, a, b)});
}

void simplify_range(std::span<const glm::vec2> loop, size_t first, size_t last, double tolerance2,
                    std::vector<uint8_t>* keep) {
  // Iterative Douglas–Peucker over loop indices first..last (last may exceed size: indices wrap).
  std::vector<std::pair<size_t, size_t>> stack{{first, last}};
  const size_t n = loop.size();
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j <= i + 1) continue;
    const glm::dvec2 a(loop[i % n]), b(loop[j % n]);
    double worst = -1.0;
    size_t worst_k = i;
    for (size_t k = i + 1; k < j; ++k) {
      const double d = point_segment_distance2(glm::dvec2(loop[k % n]), a, b);
      if (d > worst) worst = d, worst_k = k;
    }
    if (worst > tolerance2) {
      (*keep)[worst_k % n] = 1;
      stack.push_back({i, worst_k});
      stack.push_back({worst_k, j});
    }
  }
}

}  // namespace

std::vector<glm::vec2> simplify_closed(std::span<const glm::vec2> loop, float tolerance) {
  const size_t n = loop.size();
  if (n < 4) return {loop.begin(), loop.end()};
  // Anchors: point 0 and the point farthest from it, so both halves are open chains.
  size_t far = 0;
  double far_d = -1.0;
  for (size_t k = 1; k < n; ++k) {
    const glm::dvec2 d = glm::dvec2(loop[k]) - glm::dvec2(loop[0]);
    if (glm::dot(d, d) > far_d) far_d = glm::dot(d, d), far = k;
  }
  std::vector<uint8_t> keep(n, 0);
  keep[0] = keep[far] = 1;
  const double tol2 = double(tolerance) * double(tolerance);
  simplify_range(loop, 0, far, tol2, &keep);
  simplify_range(loop, far, n, tol2, &keep);
  std::vector<glm::vec2> out;
  for (size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(loop[k]);
  return out;
}

std::vector<glm::vec2> resample_closed(std::span<const glm::vec2> loop, float edge_length, int min_points,
                                       int max_points) {
  const size_t n = loop.size();
  if (n < 2) return {loop.begin(), loop.end()};
  const double total = perimeter(loop);
  const double wanted = edge_length > 0.0f ? total / double(edge_length) : double(min_points);
  const int count = std::clamp(int(std::lround(wanted)), std::max(3, min_points), std::max(3, max_points));
  const double step = total / double(count);
  std::vector<glm::vec2> out;
  out.reserve(size_t(count));
  size_t edge = 0;
  double edge_start = 0.0;  // arc length at loop[edge]
  for (int k = 0; k < count; ++k) {
    const double s = step * double(k);
    double len = glm::distance(glm::dvec2(loop[edge]), glm::dvec2(loop[(edge + 1) % n]));
    while (edge_start + len < s && edge + 1 < n) {
      edge_start += len;
      ++edge;
      len = glm::distance(glm::dvec2(loop[edge]), glm::dvec2(loop[(edge + 1) % n]));
    }
    const double t = len > 0.0 ? std::clamp((s - edge_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(glm::vec2(glm::mix(glm::dvec2(loop[edge]), glm::dvec2(loop[(edge + 1) % n]), t)));
  }
  return out;
}

float mean_edge_length(const Polygon& polygon) {
  double sum = 0.0;
  for (size_t l = 0; l < polygon.loop_count(); ++l) sum += perimeter(polygon.loop(l));
  return polygon.points.empty() ? 0.0f : float(sum / double(polygon.points.size()));
}

bool is_simple(const Polygon& polygon, float min_separation) {
  const size_t n = polygon.points.size();
  if (polygon.loop_count() == 0) return false;
  for (size_t l = 0; l < polygon.loop_count(); ++l)
    if (polygon.loop(l).size() < 3) return false;
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  double longest = 0.0;
  for (uint32_t i = 0; i < n; ++i) {
    const glm::vec2 p = polygon.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    lo = glm::min(lo, glm::dvec2(p));
    hi = glm::max(hi, glm::dvec2(p));
    longest = std::max(longest, glm::distance(glm::dvec2(p), glm::dvec2(polygon.points[polygon.next(i)])));
  }
  const double sep = double(min_separation), sep2 = sep * sep;
  // Adjacent edges (a→v, v→b) must not fold back: neither far end may come within sep of the other edge.
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t b = polygon.next(v);
    const uint32_t a = [&] {
      const auto it = std::upper_bound(polygon.loop_starts.begin(), polygon.loop_starts.end(), v);
      return v == *(it - 1) ? *it - 1 : v - 1;
    }();
    const glm::dvec2 pa(polygon.points[a]), pv(polygon.points[v]), pb(polygon.points[b]);
    if (glm::distance(pa, pv) <= sep || point_segment_distance2(pb, pa, pv) <= sep2 ||
        point_segment_distance2(pa, pv, pb) <= sep2)
      return false;
  }
  // Non-adjacent edges: a uniform grid of cells at least as large as the longest edge.
  const double cell = std::max({longest, sep, 1e-12, std::max(hi.x - lo.x, hi.y - lo.y) / 512.0});
  const int gx = int((hi.x - lo.x + 2.0 * sep) / cell) + 1, gy = int((hi.y - lo.y + 2.0 * sep) / cell) + 1;
  std::vector<uint32_t> count(size_t(gx) * size_t(gy) + 1, 0);
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> boxes(n);
  for (uint32_t i = 0; i < n; ++i) {
    const glm::dvec2 a(polygon.points[i]), b(polygon.points[polygon.next(i)]);
    const glm::dvec2 mn = glm::min(a, b) - lo, mx = glm::max(a, b) - lo + 2.0 * sep;
    boxes[i] = {std::clamp(int(mn.x / cell), 0, gx - 1), std::clamp(int(mn.y / cell), 0, gy - 1),
                std::clamp(int(mx.x / cell), 0, gx - 1), std::clamp(int(mx.y / cell), 0, gy - 1)};
    for (int y = boxes[i].y0; y <= boxes[i].y1; ++y)
      for (int x = boxes[i].x0; x <= boxes[i].x1; ++x) ++count[size_t(y) * size_t(gx) + size_t(x) + 1];
  }
  for (size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  std::vector<uint32_t> fill(count.begin(), count.end() - 1), items(count.back());
  for (uint32_t i = 0; i < n; ++i)
    for (int y = boxes[i].y0; y <= boxes[i].y1; ++y)
      for (int x = boxes[i].x0; x <= boxes[i].x1; ++x) items[fill[size_t(y) * size_t(gx) + size_t(x)]++] = i;
  for (int y = 0; y < gy; ++y) {
    for (int x = 0; x < gx; ++x) {
      const size_t c = size_t(y) * size_t(gx) + size_t(x);
      for (uint32_t p = count[c]; p < count[c + 1]; ++p) {
        for (uint32_t q = p + 1; q < count[c + 1]; ++q) {
          const uint32_t i = items[p], j = items[q];
          const Box &bi = boxes[i], &bj = boxes[j];
          // Test each pair once: in the first cell their boxes share.
          if (std::max(bi.x0, bj.x0) != x || std::max(bi.y0, bj.y0) != y) continue;
          const uint32_t ni = polygon.next(i), nj = polygon.next(j);
          if (ni == j || nj == i) continue;  // adjacent: checked above
          const glm::dvec2 a(polygon.points[i]), b(polygon.points[ni]);
          const glm::dvec2 c2(polygon.points[j]), d(polygon.points[nj]);
          if (segment_distance2(a, b, c2, d) <= sep2) return false;
        }
      }
    }
  }
  return true;
}

}  // namespace relievo
