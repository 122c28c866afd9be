#include "vector/plotter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace relievo {

namespace {

// Band centreline segments in a uniform grid, with the drawing index of their stroke.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<PaintedStroke>& strokes, float cell) : cell_(std::max(cell, 1.0f)) {
    for (size_t s = 0; s < strokes.size(); ++s) {
      if (!(strokes[s].band_width > 0.0f)) continue;
      const std::vector<glm::vec2>& p = strokes[s].core.points;
      for (size_t i = 1; i < p.size(); ++i) {
        const glm::vec2 lo = glm::min(p[i - 1], p[i]), hi = glm::max(p[i - 1], p[i]);
        for (int y = key(lo.y); y <= key(hi.y); ++y)
          for (int x = key(lo.x); x <= key(hi.x); ++x) cells_[pack(x, y)].push_back({s, i});
      }
    }
  }
  struct Entry {
    size_t stroke, segment;
  };
  const std::vector<Entry>* at(glm::vec2 p) const {
    const auto it = cells_.find(pack(key(p.x), key(p.y)));
    return it == cells_.end() ? nullptr : &it->second;
  }

 private:
  int key(float v) const { return int(std::floor(v / cell_)); }
  static int64_t pack(int x, int y) { return (int64_t(x) << 32) ^ int64_t(uint32_t(y)); }
  float cell_;
  std::unordered_map<int64_t, std::vector<Entry>> cells_;
};

glm::vec2 normal_at(const std::vector<glm::vec2>& p, size_t i) {
  const glm::vec2 t = p[std::min(i + 1, p.size() - 1)] - p[i > 0 ? i - 1 : 0];
  const float length = glm::length(t);
  return length > 0.0f ? glm::vec2(-t.y, t.x) / length : glm::vec2(0.0f, 1.0f);
}

// The widest part of [lo, hi] that none of `covered` overlaps.
glm::vec2 widest_gap(float lo, float hi, std::vector<glm::vec2>& covered) {
  std::sort(covered.begin(), covered.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x; });
  glm::vec2 best(0.0f, -1.0f);
  float start = lo;
  for (glm::vec2 c : covered) {
    if (c.x > start && std::min(c.x, hi) - start > best.y - best.x) best = {start, std::min(c.x, hi)};
    start = std::max(start, c.y);
    if (start >= hi) break;
  }
  if (hi - start > best.y - best.x) best = {start, hi};
  return best;
}

}  // namespace

std::vector<StrokePath> visible_black(const std::vector<PaintedStroke>& strokes) {
  float widest = 0.0f;
  for (const PaintedStroke& s : strokes) widest = std::max(widest, s.band_width);
  const SegmentGrid grid(strokes, widest);
  std::vector<StrokePath> pieces;
  std::vector<glm::vec2> covered;
  for (size_t s = 0; s < strokes.size(); ++s) {
    const StrokePath& core = strokes[s].core;
    StrokePath piece;
    for (size_t i = 0; i < core.points.size(); ++i) {
      const glm::vec2 p = core.points[i], n = normal_at(core.points, i);
      const float half = 0.5f * core.widths[i];
      covered.clear();
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto* entries = grid.at(p + glm::vec2(float(dx), float(dy)) * std::max(widest, 1.0f));
          if (!entries) continue;
          for (const auto& e : *entries) {
            if (e.stroke <= s) continue;  // only bands painted later erase
            const std::vector<glm::vec2>& q = strokes[e.stroke].core.points;
            const glm::vec2 a = q[e.segment - 1], b = q[e.segment];
            const glm::vec2 ab = b - a;
            const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
            const glm::vec2 closest = a + ab * t;
            const float band = 0.5f * strokes[e.stroke].band_width;
            if (glm::length(closest - p) > band + half) continue;
            const float offset = glm::dot(closest - p, n);  // where the band crosses this cross-section
            covered.push_back({offset - band, offset + band});
          }
        }
      const glm::vec2 gap = widest_gap(-half, half, covered);
      if (gap.y - gap.x > 1e-3f) {
        piece.points.push_back(p + n * (0.5f * (gap.x + gap.y)));
        piece.widths.push_back(gap.y - gap.x);
        continue;
      }
      if (piece.points.size() >= 2) pieces.push_back(piece);
      piece = StrokePath{};
    }
    if (piece.points.size() >= 2) pieces.push_back(piece);
  }
  return pieces;
}

std::vector<std::vector<glm::vec2>> pen_passes(const std::vector<StrokePath>& strokes, float pen_width) {
  std::vector<std::vector<glm::vec2>> passes;
  for (const StrokePath& s : strokes) {
    float widest = 0.0f;
    for (float w : s.widths) widest = std::max(widest, w);
    const int count = std::max(1, int(std::ceil(widest / pen_width - 1e-3f)));
    for (int k = 0; k < count; ++k) {
      std::vector<glm::vec2> pass;
      for (size_t i = 0; i < s.points.size(); ++i) {
        const int needed = std::max(1, int(std::ceil(s.widths[i] / pen_width - 1e-3f)));
        if (k >= needed) {
          if (pass.size() >= 2) passes.push_back(pass);
          pass.clear();
          continue;
        }
        // Passes spread evenly so that the outer ones touch the stroke's edges.
        const float span = std::max(s.widths[i] - pen_width, 0.0f);
        const float offset = needed == 1 ? 0.0f : -0.5f * span + span * float(k) / float(needed - 1);
        pass.push_back(s.points[i] + normal_at(s.points, i) * offset);
      }
      if (pass.size() >= 2) passes.push_back(pass);
    }
  }
  return passes;
}

PenPlan plan_pen_order(std::vector<std::vector<glm::vec2>> paths) {
  PenPlan plan;
  glm::vec2 at(0.0f);
  for (const auto& p : paths) {
    plan.pen_up_before += glm::length(p.front() - at);
    at = p.back();
    for (size_t i = 1; i < p.size(); ++i) plan.pen_down += glm::length(p[i] - p[i - 1]);
  }
  // Greedy nearest end: quadratic in the paths, which number a few thousand.
  std::vector<bool> used(paths.size(), false);
  at = glm::vec2(0.0f);
  for (size_t n = 0; n < paths.size(); ++n) {
    size_t best = 0;
    bool reverse = false;
    float best_distance = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < paths.size(); ++i) {
      if (used[i]) continue;
      const float front = glm::length(paths[i].front() - at), back = glm::length(paths[i].back() - at);
      if (front < best_distance) best_distance = front, best = i, reverse = false;
      if (back < best_distance) best_distance = back, best = i, reverse = true;
    }
    used[best] = true;
    std::vector<glm::vec2> path = std::move(paths[best]);
    if (reverse) std::reverse(path.begin(), path.end());
    plan.pen_up_after += best_distance;
    at = path.back();
    plan.paths.push_back(std::move(path));
  }
  return plan;
}

std::string plotter_svg(const PenPlan& plan, int width, int height, float width_mm, float pen_width) {
  char text[160];
  std::snprintf(text, sizeof text, "%.3fmm\" height=\"%.3fmm\" viewBox=\"0 0 %d %d\">\n", double(width_mm),
                double(width_mm) * double(height) / double(width), width, height);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "version=\"1.1\" width=\"";
  out += text;
  std::snprintf(text, sizeof text,
                "<g id=\"pen\" fill=\"none\" stroke=\"#000\" stroke-width=\"%.3f\" stroke-linecap=\"round\" "
                "stroke-linejoin=\"round\">\n",
                double(pen_width));
  out += text;
  for (const auto& path : plan.paths) {
    out += "<polyline points=\"";
    for (size_t i = 0; i < path.size(); ++i) {
      std::snprintf(text, sizeof text, i ? " %.1f,%.1f" : "%.1f,%.1f", double(path[i].x), double(path[i].y));
      out += text;
    }
    out += "\"/>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace relievo
