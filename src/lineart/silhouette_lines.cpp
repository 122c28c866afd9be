#include "lineart/silhouette_lines.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "core/rng.h"

namespace relievo {

namespace {

constexpr float kDepthJump = 0.05f;  // as the canvas's silhouette test

// Crossing on the cell edge between corners a and b (values fa, fb of opposite signs).
glm::vec2 crossing(glm::vec2 a, glm::vec2 b, float fa, float fb) {
  const float t = fa / (fa - fb);
  return a + (b - a) * std::clamp(t, 0.0f, 1.0f);
}

struct Segment {
  int64_t edge[2];
  glm::vec2 point[2];
};

// The one or two segments of cell (i, j). Edge ids: 4·cell + side (0 top, 1 right, 2 bottom, 3 left),
// with right and bottom sides renamed to the neighbour's left and top so neighbours share ids.
void cell_segments(const Image<float>& f, int i, int j, std::vector<Segment>& out) {
  const float v[4] = {f(i, j), f(i + 1, j), f(i + 1, j + 1), f(i, j + 1)};
  int code = 0;
  for (int k = 0; k < 4; ++k) code |= (v[k] > 0.0f ? 1 : 0) << k;
  if (code == 0 || code == 15) return;
  const int64_t w = f.width;
  const int64_t side_id[4] = {4 * (int64_t(j) * w + i) + 0, 4 * (int64_t(j) * w + i + 1) + 3,
                              4 * (int64_t(j + 1) * w + i) + 0, 4 * (int64_t(j) * w + i) + 3};
  const glm::vec2 c[4] = {
      {i + 0.5f, j + 0.5f}, {i + 1.5f, j + 0.5f}, {i + 1.5f, j + 1.5f}, {i + 0.5f, j + 1.5f}};
  // Sides whose corners differ in sign, in order around the cell.
  int sides[4], count = 0;
  for (int s = 0; s < 4; ++s)
    if ((v[s] > 0.0f) != (v[(s + 1) % 4] > 0.0f)) sides[count++] = s;
  auto point = [&](int s) { return crossing(c[s], c[(s + 1) % 4], v[s], v[(s + 1) % 4]); };
  if (count == 2) {
    out.push_back({{side_id[sides[0]], side_id[sides[1]]}, {point(sides[0]), point(sides[1])}});
    return;
  }
  // Saddle: join around the positive corners when the mean is positive (they connect), else the negative.
  const bool centre_positive = (v[0] + v[1] + v[2] + v[3]) > 0.0f;
  const bool corner0_positive = v[0] > 0.0f;
  // Sides 0..3 all cross; pair each crossing with its neighbour around the corner that stays cut off.
  if (centre_positive == corner0_positive) {
    out.push_back({{side_id[0], side_id[1]}, {point(0), point(1)}});
    out.push_back({{side_id[2], side_id[3]}, {point(2), point(3)}});
  } else {
    out.push_back({{side_id[3], side_id[0]}, {point(3), point(0)}});
    out.push_back({{side_id[1], side_id[2]}, {point(1), point(2)}});
  }
}

std::vector<glm::vec2> smooth_polyline(std::vector<glm::vec2> p, int passes, bool closed) {
  std::vector<glm::vec2> next(p.size());
  const size_t n = closed ? p.size() - 1 : p.size();  // a closed loop repeats its first point
  for (int pass = 0; pass < passes && n >= 3; ++pass) {
    for (size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n)) {
        next[i] = p[i];
        continue;
      }
      const glm::vec2 a = p[(i + n - 1) % n], b = p[(i + 1) % n];
      next[i] = p[i] + 0.5f * (0.5f * (a + b) - p[i]);
    }
    if (closed) next[n] = next[0];
    p.swap(next);
  }
  return p;
}

std::vector<glm::vec2> resample(const std::vector<glm::vec2>& p, float spacing) {
  std::vector<glm::vec2> out{p.front()};
  float carried = 0.0f;
  for (size_t i = 1; i < p.size(); ++i) {
    const glm::vec2 a = p[i - 1], b = p[i];
    const float length = glm::length(b - a);
    float s = spacing - carried;
    while (s <= length) {
      out.push_back(a + (b - a) * (s / length));
      s += spacing;
    }
    carried = length - (s - spacing);
  }
  if (glm::length(out.back() - p.back()) > 1e-3f) out.push_back(p.back());
  return out;
}

}  // namespace

Image<float> contour_field(const EnhancedFrameBuffer& frame) {
  Image<float> f = frame.facing;
  const int w = frame.width, h = frame.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!frame.covered(x, y)) continue;
      const float d = frame.depth(x, y);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (!frame.depth.contains(nx[k], ny[k]) || !frame.covered(nx[k], ny[k])) continue;
        const float e = frame.depth(nx[k], ny[k]);
        if (frame.silhouette(nx[k], ny[k]) && d > e * (1.0f + kDepthJump)) f(x, y) = -1.0f;
      }
    }
  return f;
}

std::vector<std::vector<glm::vec2>> zero_contours(const Image<float>& field) {
  std::vector<Segment> segments;
  for (int j = 0; j + 1 < field.height; ++j)
    for (int i = 0; i + 1 < field.width; ++i) cell_segments(field, i, j, segments);
  std::unordered_map<int64_t, std::array<int, 2>> at_edge;
  at_edge.reserve(segments.size() * 2);
  for (int s = 0; s < int(segments.size()); ++s)
    for (int e = 0; e < 2; ++e) {
      auto [it, inserted] = at_edge.try_emplace(segments[size_t(s)].edge[e], std::array<int, 2>{-1, -1});
      it->second[it->second[0] < 0 ? 0 : 1] = s;
    }
  std::vector<bool> used(segments.size(), false);
  std::vector<std::vector<glm::vec2>> lines;
  // Walks from segment s out of its end `e` (0 or 1), appending points, until the chain ends or closes.
  auto walk = [&](int s, int e, std::vector<glm::vec2>& line) {
    while (true) {
      const int64_t edge = segments[size_t(s)].edge[e];
      const std::array<int, 2>& pair = at_edge[edge];
      const int next = pair[0] == s ? pair[1] : pair[0];
      if (next < 0 || used[size_t(next)]) return;
      used[size_t(next)] = true;
      const int entry = segments[size_t(next)].edge[0] == edge ? 0 : 1;
      line.push_back(segments[size_t(next)].point[1 - entry]);
      s = next;
      e = 1 - entry;
    }
  };
  for (int s = 0; s < int(segments.size()); ++s) {
    if (used[size_t(s)]) continue;
    used[size_t(s)] = true;
    std::vector<glm::vec2> forward{segments[size_t(s)].point[0], segments[size_t(s)].point[1]};
    walk(s, 1, forward);
    std::vector<glm::vec2> backward;
    walk(s, 0, backward);
    std::vector<glm::vec2> line(backward.rbegin(), backward.rend());
    line.insert(line.end(), forward.begin(), forward.end());
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<StrokePath> silhouette_strokes(const std::vector<std::vector<glm::vec2>>& contours,
                                           const SilhouetteStrokeParams& params, uint64_t seed) {
  std::vector<StrokePath> strokes;
  Rng rng(seed, 0x5111u);
  const float two_pi = 2.0f * std::numbers::pi_v<float>;
  for (const std::vector<glm::vec2>& contour : contours) {
    if (contour.size() < 2) continue;
    const bool closed = contour.size() > 3 && glm::length(contour.front() - contour.back()) < 1e-3f;
    std::vector<glm::vec2> line =
        resample(smooth_polyline(contour, params.smoothing, closed), params.spacing);
    const float length = float(line.size() - 1) * params.spacing;
    if (length < params.min_length || line.size() < 3) continue;
    const float width_phase = rng.uniform(0.0f, two_pi), wave_phase = rng.uniform(0.0f, two_pi);
    StrokePath stroke;
    for (size_t i = 0; i < line.size(); ++i) {
      const float s = float(i) * params.spacing;
      const glm::vec2 tangent =
          glm::normalize(line[std::min(i + 1, line.size() - 1)] - line[i > 0 ? i - 1 : 0]);
      const glm::vec2 normal(-tangent.y, tangent.x);
      const float wave = params.waviness * std::sin(two_pi * s / (2.0f * params.wave_length) + wave_phase);
      float width = params.width *
                    (1.0f + params.wave_amplitude * std::sin(two_pi * s / params.wave_length + width_phase));
      if (!closed) width *= std::min(1.0f, std::min(s, length - s) / (2.0f * params.width) + 0.3f);
      stroke.points.push_back(line[i] + normal * wave);
      stroke.widths.push_back(width);
    }
    strokes.push_back(std::move(stroke));
  }
  return strokes;
}

}  // namespace relievo
