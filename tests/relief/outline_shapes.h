// Outlines and stroke groups built in code for the relief tests, the stress tool and the benchmark:
// discs, rectangles, annuli, noisy stars, thin slivers, near-touching lobes, spirals (relief space), and
// stroke groups along a path (pixels).
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <vector>

#include "core/rng.h"
#include "relief/polygon.h"
#include "strokes/stroke.h"

namespace relievo::test {

inline constexpr float kPi = std::numbers::pi_v<float>;

/// A closed loop through r(θ) around c, n points, counter-clockwise.
template <class Radius>
std::vector<glm::vec2> radial_loop(glm::vec2 c, int n, Radius&& radius) {
  std::vector<glm::vec2> loop;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * kPi * float(i) / float(n);
    loop.push_back(c + radius(a) * glm::vec2(std::cos(a), std::sin(a)));
  }
  return loop;
}

inline Polygon polygon_of(const std::vector<glm::vec2>& outer) {
  Polygon p;
  p.add_loop(outer);
  return p;
}

/// A regular n-gon of radius r.
inline Polygon disc_polygon(glm::vec2 c, float r, int n) {
  return polygon_of(radial_loop(c, n, [&](float) { return r; }));
}

/// An axis-aligned w × h rectangle with about `per_unit` points per unit of perimeter, evenly spaced.
inline Polygon rectangle_polygon(glm::vec2 lo, float w, float h, float edge) {
  const glm::vec2 corners[4] = {lo, lo + glm::vec2(w, 0), lo + glm::vec2(w, h), lo + glm::vec2(0, h)};
  std::vector<glm::vec2> loop;
  for (int s = 0; s < 4; ++s) {
    const glm::vec2 a = corners[s], b = corners[(s + 1) % 4];
    const int n = std::max(1, int(std::lround(glm::distance(a, b) / edge)));
    for (int i = 0; i < n; ++i) loop.push_back(glm::mix(a, b, float(i) / float(n)));
  }
  return polygon_of(loop);
}

/// An annulus: outer radius r1 (n1 points) with a hole of radius r0 (n0 points).
inline Polygon annulus_polygon(glm::vec2 c, float r0, float r1, int n0, int n1) {
  Polygon p = disc_polygon(c, r1, n1);
  std::vector<glm::vec2> hole = radial_loop(c, n0, [&](float) { return r0; });
  std::reverse(hole.begin(), hole.end());
  p.add_loop(hole);
  return p;
}

/// A star with `arms` arms between radii r0 and r1, n points, radial noise of relative amplitude `noise`.
inline Polygon noisy_star(Rng& rng, glm::vec2 c, float r0, float r1, int arms, int n, float noise) {
  const float phase = rng.uniform(0.0f, 2.0f * kPi);
  std::vector<float> jitter(static_cast<size_t>(n));
  for (float& j : jitter) j = 1.0f + noise * rng.uniform(-1.0f, 1.0f);
  int i = 0;
  return polygon_of(radial_loop(c, n, [&](float a) {
    const float s = 0.5f + 0.5f * std::cos(float(arms) * a + phase);
    return (r0 + (r1 - r0) * s) * jitter[size_t(i++)];
  }));
}

/// A thin sliver: an ellipse of semi-axes a ≫ b rotated by `angle`, n points evenly spaced by arc length
/// (as the outline stage resamples).
inline Polygon sliver(glm::vec2 c, float a, float b, float angle, int n) {
  std::vector<glm::vec2> dense;
  const glm::vec2 u(std::cos(angle), std::sin(angle)), v(-u.y, u.x);
  for (int i = 0; i < 16 * n; ++i) {
    const float t = 2.0f * kPi * float(i) / float(16 * n);
    dense.push_back(c + a * std::cos(t) * u + b * std::sin(t) * v);
  }
  return polygon_of(resample_closed(dense, 0.0f, n, n));
}

/// A band of half-width w along a polyline (the left side forward, the right side back, round caps of
/// `cap_points` points at both ends). Simple when the polyline turns slowly relative to w.
inline Polygon band(const std::vector<glm::vec2>& path, float w, int cap_points = 6) {
  std::vector<glm::vec2> left, right;
  for (size_t i = 0; i < path.size(); ++i) {
    const glm::vec2 d = glm::normalize(path[std::min(i + 1, path.size() - 1)] - path[i > 0 ? i - 1 : 0]);
    const glm::vec2 n(-d.y, d.x);
    left.push_back(path[i] + w * n);
    right.push_back(path[i] - w * n);
  }
  std::vector<glm::vec2> loop(right.begin(), right.end());
  const auto cap = [&](glm::vec2 centre, glm::vec2 from) {
    const glm::vec2 r = from - centre;
    for (int k = 1; k < cap_points; ++k) {
      const float a = kPi * float(k) / float(cap_points);
      loop.push_back(centre +
                     glm::vec2(r.x * std::cos(a) - r.y * std::sin(a), r.x * std::sin(a) + r.y * std::cos(a)));
    }
  };
  cap(path.back(), right.back());
  loop.insert(loop.end(), left.rbegin(), left.rend());
  cap(path.front(), left.front());
  if (signed_area2(loop) < 0.0) std::reverse(loop.begin(), loop.end());
  return polygon_of(loop);
}

/// An Archimedean spiral band: `turns` turns, spacing `pitch` between turns, band half-width w < pitch/2.
inline Polygon spiral(glm::vec2 c, float pitch, float w, float turns, int n) {
  std::vector<glm::vec2> path;
  const int m = std::max(int(20.0f * turns) + 8, n / 2 - 10);  // ≥ 20 points a turn keep the band simple
  for (int i = 0; i < m; ++i) {
    const float t = (0.6f + turns * float(i) / float(m - 1)) * 2.0f * kPi;
    const float r = pitch * t / (2.0f * kPi);
    path.push_back(c + r * glm::vec2(std::cos(t), std::sin(t)));
  }
  return band(path, w);
}

/// Two round lobes of radius r joined by a neck, bent so that their far sides nearly touch (gap `gap`).
inline Polygon near_touching_lobes(glm::vec2 c, float r, float gap, int n) {
  // A C-shaped band whose two ends (the lobes' rims) come within `gap` of each other.
  std::vector<glm::vec2> path;
  const float w = r * 0.45f, radius = 2.0f * r;
  const float open = std::asin(std::min(0.99f, (gap + 2.0f * w) / (2.0f * radius)));
  const int m = std::max(8, n / 2 - 10);
  for (int i = 0; i < m; ++i) {
    const float t = open + (2.0f * kPi - 2.0f * open) * float(i) / float(m - 1);
    path.push_back(c + radius * glm::vec2(std::cos(t), std::sin(t)));
  }
  return band(path, w);
}

/// Strokes along a path (pixels): one every `spacing` px, pointing along it, size `size` px, relative
/// length `length` (width 1 − length), colours cycling through `colors`.
inline std::vector<Stroke> strokes_along(const std::vector<glm::vec2>& path, float size, float length,
                                         const std::vector<glm::vec3>& colors) {
  std::vector<Stroke> out;
  for (size_t i = 0; i < path.size(); ++i) {
    Stroke s;
    s.position = path[i];
    const glm::vec2 d = path[std::min(i + 1, path.size() - 1)] - path[i > 0 ? i - 1 : 0];
    s.direction = glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec2(1.0f, 0.0f);
    s.size = size;
    s.length = length;
    s.width = 1.0f - length;
    s.color = colors[i % colors.size()];
    s.weight = 1.0f;
    out.push_back(s);
  }
  return out;
}

/// A group of all the given strokes (indices first … first + count).
inline Group group_of(uint32_t first, uint32_t count, glm::vec3 color = glm::vec3(0.5f),
                      float weight = 1.0f) {
  Group g;
  for (uint32_t i = 0; i < count; ++i) g.strokes.push_back(first + i);
  g.mean_color = color;
  g.weight = weight;
  return g;
}

/// A realistic group of merged strokes: 3–8 strokes of size 12–30 px along a gently curving path.
inline std::vector<Stroke> random_group_strokes(Rng& rng, glm::vec2 start) {
  const int count = 3 + int(rng.below(6));
  const float size = rng.uniform(12.0f, 30.0f), length = rng.uniform(0.6f, 0.8f);
  float heading = rng.uniform(0.0f, 2.0f * kPi);
  const float turn = rng.uniform(-0.3f, 0.3f);
  std::vector<glm::vec2> path{start};
  for (int i = 1; i < count; ++i) {
    heading += turn;
    path.push_back(path.back() + 0.35f * size * glm::vec2(std::cos(heading), std::sin(heading)));
  }
  std::vector<glm::vec3> colors;
  for (int i = 0; i < 3; ++i) colors.push_back({rng.uniform(), rng.uniform(), rng.uniform()});
  return strokes_along(path, size, length, colors);
}

}  // namespace relievo::test
