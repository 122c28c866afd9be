// Polygon: a group's outline in relief space (x right, y up, canvas width = 1) — an outer loop and its
// holes — and the closed-polyline operations the outline stage needs (area, Douglas–Peucker, even
// resampling, simplicity).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

/// Closed loops stored one after the other. Loop 0 is the outer boundary, counter-clockwise; loops 1…
/// are holes inside it, clockwise. Consecutive points of a loop are joined, and its last point to its
/// first (the first point is not repeated).
struct Polygon {
  std::vector<glm::vec2> points;  ///< all loops' points, loop after loop
  std::vector<uint32_t>
      loop_starts;  ///< loop i is points[loop_starts[i], loop_starts[i + 1]); size = loops + 1

  size_t loop_count() const { return loop_starts.empty() ? 0 : loop_starts.size() - 1; }
  std::span<const glm::vec2> loop(size_t i) const {
    return std::span<const glm::vec2>(points).subspan(loop_starts[i], loop_starts[i + 1] - loop_starts[i]);
  }
  /// Appends a loop (no orientation change).
  void add_loop(std::span<const glm::vec2> loop_points);
  /// The index of the point after `i` along its loop.
  uint32_t next(uint32_t i) const;
};

/// Twice the signed area enclosed by a closed loop: positive when counter-clockwise (x right, y up).
double signed_area2(std::span<const glm::vec2> loop);

/// Length of a closed loop.
double perimeter(std::span<const glm::vec2> loop);

/// Even-odd point-in-loop test.
bool contains(std::span<const glm::vec2> loop, glm::vec2 p);

/// Douglas–Peucker simplification of a closed loop: keeps a subset of its points such that every removed
/// point lies within `tolerance` of the kept polyline. Loops of fewer than four points come back as is.
std::vector<glm::vec2> simplify_closed(std::span<const glm::vec2> loop, float tolerance);

/// Resamples a closed loop to n = clamp(round(perimeter / edge_length), min_points, max_points) points
/// evenly spaced by arc length, starting at loop[0].
std::vector<glm::vec2> resample_closed(std::span<const glm::vec2> loop, float edge_length, int min_points,
                                       int max_points);

/// True when the polygon's loops form a valid polygon with holes: each loop has ≥ 3 points; no two
/// non-adjacent edges (of any loops) come closer than `min_separation`; no vertex is closer than
/// `min_separation` to an edge it does not belong to; adjacent edges do not fold back onto each other;
/// the coordinates are finite. Linear expected time (a uniform grid over the edges).
bool is_simple(const Polygon& polygon, float min_separation);

/// Mean edge length over all loops of a polygon (0 when empty).
float mean_edge_length(const Polygon& polygon);

}  // namespace relievo
