#include "lineart/segment_edit.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "lineart/fishbone.h"

namespace relievo {

namespace {

// Where the stroke meets the polygon's boundary: at stroke parameter t (segment index + fraction) and
// boundary parameter u (edge index + fraction).
struct Crossing {
  float t = 0.0f, u = 0.0f;
  glm::vec2 point{0.0f};
};

float cross2(glm::vec2 a, glm::vec2 b) {
  return a.x * b.y - a.y * b.x;
}

bool inside_polygon(const std::vector<glm::vec2>& polygon, glm::vec2 p) {
  bool in = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const glm::vec2 a = polygon[i], b = polygon[j];
    if ((a.y <= p.y) != (b.y <= p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

// The stroke with its ends extended straight by `reach` pixels.
std::vector<glm::vec2> extended(const std::vector<glm::vec2>& stroke, float reach) {
  std::vector<glm::vec2> line = stroke;
  const auto away = [&](glm::vec2 end, glm::vec2 before) {
    const glm::vec2 d = end - before;
    const float length = glm::length(d);
    return length > 0.0f ? end + d * (reach / length) : end;
  };
  line.insert(line.begin(), away(stroke.front(), stroke[1]));
  line.push_back(away(stroke.back(), stroke[stroke.size() - 2]));
  return line;
}

// Every crossing of the line with the polygon's boundary, by increasing t (half-open segments, so a
// crossing through a vertex counts once).
std::vector<Crossing> crossings(const std::vector<glm::vec2>& line, const std::vector<glm::vec2>& polygon) {
  std::vector<Crossing> found;
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const glm::vec2 a = line[k], ab = line[k + 1] - a;
    for (size_t e = 0; e < polygon.size(); ++e) {
      const glm::vec2 p = polygon[e], pq = polygon[(e + 1) % polygon.size()] - p;
      const float denominator = cross2(ab, pq);
      if (std::abs(denominator) < 1e-12f) continue;
      const float t = cross2(p - a, pq) / denominator, u = cross2(p - a, ab) / denominator;
      if (t >= 0.0f && t < 1.0f && u >= 0.0f && u < 1.0f)
        found.push_back({float(k) + t, float(e) + u, a + ab * t});
    }
  }
  std::sort(found.begin(), found.end(), [](const Crossing& x, const Crossing& y) { return x.t < y.t; });
  return found;
}

glm::vec2 point_at(const std::vector<glm::vec2>& line, float t) {
  const size_t k = std::min(size_t(t), line.size() - 2);
  return glm::mix(line[k], line[k + 1], t - float(k));
}

float length_between(const std::vector<glm::vec2>& line, float t0, float t1) {
  float length = 0.0f;
  glm::vec2 previous = point_at(line, t0);
  for (size_t k = size_t(t0) + 1; float(k) < t1; ++k) {
    length += glm::length(line[k] - previous);
    previous = line[k];
  }
  return length + glm::length(point_at(line, t1) - previous);
}

// The polygon's vertices strictly after boundary parameter `from` up to `to`, going forward.
std::vector<glm::vec2> arc(const std::vector<glm::vec2>& polygon, float from, float to) {
  const size_t n = polygon.size(), a = size_t(from), b = size_t(to);
  size_t count = (b + n - a) % n;
  if (count == 0 && to < from) count = n;
  std::vector<glm::vec2> points;
  for (size_t i = 1; i <= count; ++i) points.push_back(polygon[(a + i) % n]);
  return points;
}

void append_distinct(std::vector<glm::vec2>& polygon, glm::vec2 p) {
  if (polygon.empty() || glm::length(polygon.back() - p) > 1e-3f) polygon.push_back(p);
}

// The two polygons the cut from crossing `in` to crossing `out` makes of `polygon`.
std::pair<std::vector<glm::vec2>, std::vector<glm::vec2>> split_polygon(const std::vector<glm::vec2>& polygon,
                                                                        const std::vector<glm::vec2>& line,
                                                                        const Crossing& in,
                                                                        const Crossing& out) {
  std::vector<glm::vec2> cut;  // the stroke's own points between the crossings
  for (size_t k = size_t(in.t) + 1; float(k) < out.t; ++k) cut.push_back(line[k]);
  std::vector<glm::vec2> first, second;
  append_distinct(first, in.point);
  for (glm::vec2 p : arc(polygon, in.u, out.u)) append_distinct(first, p);
  append_distinct(first, out.point);
  for (auto p = cut.rbegin(); p != cut.rend(); ++p) append_distinct(first, *p);
  append_distinct(second, out.point);
  for (glm::vec2 p : arc(polygon, out.u, in.u)) append_distinct(second, p);
  append_distinct(second, in.point);
  for (glm::vec2 p : cut) append_distinct(second, p);
  return {first, second};
}

// The region holding the most of the stroke's length (points a pixel apart; −1 for none).
int32_t region_under(const Segmentation& segmentation, const std::vector<glm::vec2>& stroke) {
  std::map<int32_t, size_t> votes;
  for (glm::vec2 p : resample_polyline(stroke, 1.0f))
    if (const int32_t r = region_at(segmentation, p); r >= 0) ++votes[r];
  int32_t best = -1;
  size_t most = 0;
  for (const auto& [region, count] : votes)
    if (count > most) best = region, most = count;
  return best;
}

}  // namespace

int32_t region_at(const Segmentation& segmentation, glm::vec2 p) {
  const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
  return segmentation.labels.contains(x, y) ? segmentation.labels(x, y) : -1;
}

int32_t place_backbone_seed(glm::vec2 p, Segmentation* segmentation) {
  const int32_t r = region_at(*segmentation, p);
  if (r >= 0) segmentation->regions[size_t(r)].backbone_seed = p;
  return r;
}

int32_t add_key_rib_seed(glm::vec2 p, Segmentation* segmentation) {
  const int32_t r = region_at(*segmentation, p);
  if (r >= 0) segmentation->regions[size_t(r)].key_rib_seeds.push_back(p);
  return r;
}

int32_t remove_key_rib_seed(glm::vec2 p, float radius, Segmentation* segmentation) {
  int32_t region = -1;
  size_t index = 0;
  float nearest = radius;
  for (size_t r = 0; r < segmentation->regions.size(); ++r)
    for (size_t k = 0; k < segmentation->regions[r].key_rib_seeds.size(); ++k)
      if (const float d = glm::length(segmentation->regions[r].key_rib_seeds[k] - p); d <= nearest)
        region = int32_t(r), index = k, nearest = d;
  if (region >= 0) {
    std::vector<glm::vec2>& seeds = segmentation->regions[size_t(region)].key_rib_seeds;
    seeds.erase(seeds.begin() + std::ptrdiff_t(index));
  }
  return region;
}

int32_t cut_region(const std::vector<glm::vec2>& stroke, const Image<int32_t>& object_id,
                   Segmentation* segmentation, const CutParams& params) {
  if (stroke.size() < 2) return -1;
  const int32_t r = region_under(*segmentation, stroke);
  if (r < 0) return -1;
  const Region& region = segmentation->regions[size_t(r)];
  if (region.boundary.size() < 3) return -1;
  const std::vector<glm::vec2> line = extended(stroke, params.reach);
  const std::vector<Crossing> found = crossings(line, region.boundary);
  // The longest piece of the line inside the polygon between consecutive crossings.
  size_t best = found.size();
  float longest = 0.0f;
  for (size_t i = 0; i + 1 < found.size(); ++i) {
    if (!inside_polygon(region.boundary, point_at(line, 0.5f * (found[i].t + found[i + 1].t)))) continue;
    if (const float length = length_between(line, found[i].t, found[i + 1].t); length > longest)
      best = i, longest = length;
  }
  if (best == found.size()) return -1;
  auto [first, second] = split_polygon(region.boundary, line, found[best], found[best + 1]);
  if (first.size() < 3 || second.size() < 3) return -1;

  Segmentation edited = *segmentation;
  edited.regions[size_t(r)].boundary = std::move(first);
  Region added;
  added.boundary = std::move(second);
  edited.regions.insert(edited.regions.begin() + r + 1, added);
  edited.labels = polygon_labels(edited.regions, object_id);
  Region* kept = &edited.regions[size_t(r)];
  if (region_at(edited, kept->backbone_seed) == r + 1) {  // the seed lies in the second piece: swap
    std::swap(kept->boundary, edited.regions[size_t(r) + 1].boundary);
    edited.labels = polygon_labels(edited.regions, object_id);
  }
  count_areas(&edited);
  if (edited.regions[size_t(r)].area < params.min_pixels ||
      edited.regions[size_t(r) + 1].area < params.min_pixels)
    return -1;
  Region& a = edited.regions[size_t(r)];
  Region& b = edited.regions[size_t(r) + 1];
  if (region_at(edited, a.backbone_seed) != r) a.backbone_seed = deepest_pixel(edited.labels, r);
  b.backbone_seed = deepest_pixel(edited.labels, r + 1);
  std::vector<glm::vec2> keys = std::move(a.key_rib_seeds);
  a.key_rib_seeds.clear();
  for (glm::vec2 p : keys) {
    const int32_t holder = region_at(edited, p);
    if (holder == r) a.key_rib_seeds.push_back(p);
    if (holder == r + 1) b.key_rib_seeds.push_back(p);
  }
  *segmentation = std::move(edited);
  return r;
}

}  // namespace relievo
