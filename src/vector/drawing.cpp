#include "vector/drawing.h"

#include <algorithm>
#include <cmath>

namespace relievo {

namespace {

glm::vec2 perpendicular(glm::vec2 d) {
  return {-d.y, d.x};
}

glm::vec2 unit_or_zero(glm::vec2 v) {
  const float length = glm::length(v);
  return length > 1e-9f ? v / length : glm::vec2(0.0f);
}

}  // namespace

std::vector<glm::vec2> stroke_outline(const StrokePath& stroke) {
  std::vector<glm::vec2> points;
  std::vector<float> widths;
  for (size_t i = 0; i < stroke.points.size(); ++i) {
    if (!points.empty() && glm::length(stroke.points[i] - points.back()) < 1e-4f) continue;
    points.push_back(stroke.points[i]);
    widths.push_back(i < stroke.widths.size() ? std::max(stroke.widths[i], 0.0f) : 0.0f);
  }
  const size_t n = points.size();
  if (n < 2) return {};
  std::vector<glm::vec2> left(n), right(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 before = i > 0 ? unit_or_zero(points[i] - points[i - 1]) : glm::vec2(0.0f);
    const glm::vec2 after = i + 1 < n ? unit_or_zero(points[i + 1] - points[i]) : glm::vec2(0.0f);
    glm::vec2 tangent = unit_or_zero(before + after);
    if (tangent == glm::vec2(0.0f)) tangent = i > 0 ? before : after;
    const glm::vec2 normal = perpendicular(tangent);
    // Miter: the offset that keeps both edges at half the width, limited at sharp turns.
    const float cosine = i > 0 && i + 1 < n ? std::max(glm::dot(normal, perpendicular(after)), 0.5f) : 1.0f;
    const float half = 0.5f * widths[i] / cosine;
    left[i] = points[i] + normal * half;
    right[i] = points[i] - normal * half;
  }
  std::vector<glm::vec2> outline(left);
  outline.insert(outline.end(), right.rbegin(), right.rend());
  return outline;
}

double ink_length(const std::vector<StrokePath>& strokes) {
  double total = 0.0;
  for (const StrokePath& s : strokes)
    for (size_t i = 1; i < s.points.size(); ++i) total += glm::length(s.points[i] - s.points[i - 1]);
  return total;
}

std::vector<StrokePath> split_by_width(const StrokePath& stroke, float min_width) {
  std::vector<StrokePath> pieces;
  StrokePath piece;
  for (size_t i = 0; i < stroke.points.size(); ++i) {
    if (stroke.widths[i] >= min_width) {
      piece.points.push_back(stroke.points[i]);
      piece.widths.push_back(stroke.widths[i]);
      continue;
    }
    if (piece.points.size() >= 2) pieces.push_back(piece);
    piece = StrokePath{};
  }
  if (piece.points.size() >= 2) pieces.push_back(piece);
  return pieces;
}

}  // namespace relievo
