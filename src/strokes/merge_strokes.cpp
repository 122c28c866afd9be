#include "strokes/merge_strokes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "core/error.h"
#include "core/report.h"
#include "strokes/shape_strokes.h"

namespace relievo {

namespace {

void validate(const MergeParams& p) {
  if (!(p.window_length > 0.0f) || !std::isfinite(p.window_length))
    throw InputError("merge_strokes: window_length must be > 0");
  if (!(p.ratio >= 1.0f) || !std::isfinite(p.ratio)) throw InputError("merge_strokes: ratio must be >= 1");
  if (!(p.angle_threshold >= 0.0f && p.angle_threshold <= 90.0f))
    throw InputError("merge_strokes: angle_threshold must be in [0, 90] degrees");
  if (!(p.across_weight >= 1.0f) || !std::isfinite(p.across_weight))
    throw InputError("merge_strokes: across_weight must be >= 1");
}

// An oriented rectangle: centre, unit long axis u, half extents along u and across it.
struct Window {
  glm::vec2 center, u;
  float half_long, half_short;

  glm::vec2 v() const { return {-u.y, u.x}; }
  bool contains(glm::vec2 p) const {
    const glm::vec2 d = p - center;
    return std::abs(glm::dot(d, u)) <= half_long && std::abs(glm::dot(d, v())) <= half_short;
  }
  float radius_along(glm::vec2 n) const {
    return half_long * std::abs(glm::dot(u, n)) + half_short * std::abs(glm::dot(v(), n));
  }
};

// Separating-axis test; touching counts as overlapping.
bool overlap(const Window& a, const Window& b) {
  const glm::vec2 d = b.center - a.center;
  for (const glm::vec2 n : {a.u, a.v(), b.u, b.v()})
    if (std::abs(glm::dot(d, n)) > a.radius_along(n) + b.radius_along(n)) return false;
  return true;
}

glm::vec2 unit_or_x(glm::vec2 v) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : glm::vec2(1.0f, 0.0f);
}

// The strokes bucketed in square cells, compressed rows: cell c owns slots [start[c], start[c] + live[c]).
// A slot holds what the window test needs, so a scan reads contiguous memory; a stroke that joins a group
// is swapped out of its cell's live range, so later scans never see it again.
class StrokeGrid {
 public:
  struct Item {
    glm::vec2 position, direction;  // direction: unit
    int32_t object;
    uint32_t index;
  };

  StrokeGrid(const std::vector<Stroke>& strokes, float cell) : cell_(cell) {
    lo_ = glm::vec2(std::numeric_limits<float>::max());
    glm::vec2 hi(std::numeric_limits<float>::lowest());
    for (const Stroke& s : strokes) {
      lo_ = glm::min(lo_, s.position);
      hi = glm::max(hi, s.position);
    }
    if (strokes.empty()) lo_ = hi = glm::vec2(0.0f);
    columns_ = int(std::floor((hi.x - lo_.x) / cell_)) + 1;
    rows_ = int(std::floor((hi.y - lo_.y) / cell_)) + 1;
    const size_t cells = size_t(columns_) * size_t(rows_);
    start_.assign(cells + 1, 0);
    live_.assign(cells, 0);
    cell_of_.resize(strokes.size());
    for (size_t i = 0; i < strokes.size(); ++i) {
      cell_of_[i] = uint32_t(cell_index(strokes[i].position));
      ++start_[cell_of_[i] + 1];
      ++live_[cell_of_[i]];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    items_.resize(strokes.size());
    slot_of_.resize(strokes.size());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < strokes.size(); ++i) {
      const uint32_t slot = fill[cell_of_[i]]++;
      items_[slot] = {strokes[i].position, unit_or_x(strokes[i].direction), strokes[i].object, uint32_t(i)};
      slot_of_[i] = slot;
    }
  }

  /// Calls f(item) for the live strokes in the cells overlapping the box [lo, hi].
  template <class F>
  void visit(glm::vec2 lo, glm::vec2 hi, F&& f) const {
    const int x0 = std::max(0, int(std::floor((lo.x - lo_.x) / cell_)));
    const int y0 = std::max(0, int(std::floor((lo.y - lo_.y) / cell_)));
    const int x1 = std::min(columns_ - 1, int(std::floor((hi.x - lo_.x) / cell_)));
    const int y1 = std::min(rows_ - 1, int(std::floor((hi.y - lo_.y) / cell_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t c = size_t(y) * size_t(columns_) + size_t(x);
        for (uint32_t k = start_[c], end = start_[c] + live_[c]; k < end; ++k) f(items_[k]);
      }
  }

  /// Takes stroke i out of the live strokes.
  void remove(uint32_t i) {
    const uint32_t c = cell_of_[i];
    const uint32_t slot = slot_of_[i], last = start_[c] + --live_[c];
    std::swap(items_[slot], items_[last]);
    slot_of_[items_[slot].index] = slot;
    slot_of_[i] = last;
  }

 private:
  size_t cell_index(glm::vec2 p) const {
    const int x = std::clamp(int(std::floor((p.x - lo_.x) / cell_)), 0, columns_ - 1);
    const int y = std::clamp(int(std::floor((p.y - lo_.y) / cell_)), 0, rows_ - 1);
    return size_t(y) * size_t(columns_) + size_t(x);
  }

  float cell_;
  glm::vec2 lo_{0.0f};
  int columns_ = 1, rows_ = 1;
  std::vector<uint32_t> start_, live_, cell_of_, slot_of_;
  std::vector<Item> items_;
};

Group summarize(const std::vector<uint32_t>& members, const std::vector<Stroke>& strokes) {
  Group g;
  glm::vec3 color(0.0f);
  glm::vec2 doubled(0.0f);
  for (const uint32_t i : members) {
    const Stroke& s = strokes[i];
    color += s.color;
    const glm::vec2 u = unit_or_x(s.direction);
    doubled += glm::vec2(u.x * u.x - u.y * u.y, 2.0f * u.x * u.y);
  }
  g.mean_color = color / float(members.size());
  const float angle = 0.5f * std::atan2(doubled.y, doubled.x);
  g.direction = glm::length(doubled) > 1e-6f ? canonical_axis({std::cos(angle), std::sin(angle)})
                                             : canonical_axis(unit_or_x(strokes[members[0]].direction));
  g.object = strokes[members[0]].object;
  g.weight = strokes[members[0]].weight;
  g.strokes = members;
  return g;
}

}  // namespace

MergeResult merge_strokes(const std::vector<Stroke>& strokes, const MergeParams& params) {
  Stopwatch clock;
  validate(params);
  MergeResult result;
  const size_t n = strokes.size();
  if (n > size_t(std::numeric_limits<uint32_t>::max())) throw InputError("merge_strokes: too many strokes");
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(strokes[i].position.x) || !std::isfinite(strokes[i].position.y) || std::isnan(strokes[i].weight))
      throw InputError("merge_strokes: stroke " + std::to_string(i) + " has a non-finite position or weight");

  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return strokes[a].weight > strokes[b].weight; });

  const float half_long = 0.5f * params.window_length, half_short = half_long / params.ratio;
  const float across_weight2 = params.across_weight * params.across_weight;
  const float cos_threshold = std::cos(params.angle_threshold * std::numbers::pi_v<float> / 180.0f);
  const auto window_of = [&](uint32_t i) {
    return Window{strokes[i].position, unit_or_x(strokes[i].direction), half_long, half_short};
  };
  StrokeGrid grid(strokes, 0.25f * params.window_length);
  std::vector<uint8_t> checked(n, 0);
  const size_t limit = params.max_group_size == 0 ? n : params.max_group_size;
  std::vector<uint32_t> members;

  for (const uint32_t first : order) {
    if (checked[first]) continue;
    checked[first] = 1;
    grid.remove(first);
    members.assign(1, first);
    const Window first_window = window_of(first);
    const int32_t object = strokes[first].object;
    uint32_t centre = first;
    while (members.size() < limit) {
      const Window w = window_of(centre);
      const glm::vec2 v = w.v();
      const glm::vec2 extent(w.half_long * std::abs(w.u.x) + w.half_short * std::abs(w.u.y),
                             w.half_long * std::abs(w.u.y) + w.half_short * std::abs(w.u.x));
      uint32_t best = 0;
      float best_distance = std::numeric_limits<float>::infinity();
      grid.visit(w.center - extent, w.center + extent, [&](const StrokeGrid::Item& item) {
        const glm::vec2 d = item.position - w.center;
        const float along = glm::dot(d, w.u), across = glm::dot(d, v);
        if (std::abs(along) > w.half_long || std::abs(across) > w.half_short || item.object != object) return;
        if (std::abs(glm::dot(w.u, item.direction)) < cos_threshold) return;
        const float distance = along * along + across_weight2 * across * across;
        if (distance < best_distance || (distance == best_distance && item.index < best)) {
          best_distance = distance;
          best = item.index;
        }
      });
      if (!std::isfinite(best_distance) || !overlap(window_of(best), first_window)) break;
      checked[best] = 1;
      grid.remove(best);
      members.push_back(best);
      centre = best;
    }
    result.report.singletons += members.size() == 1;
    result.report.largest = std::max(result.report.largest, members.size());
    result.groups.push_back(summarize(members, strokes));
  }
  result.report.groups = result.groups.size();
  result.report.mean_size = result.groups.empty() ? 0.0 : double(n) / double(result.groups.size());
  result.report.ms = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
