#include "lineart/tone_map.h"

#include <algorithm>
#include <cmath>

namespace relievo {

uint32_t bit_reverse(uint32_t j, int bits) {
  uint32_t r = 0;
  for (int b = 0; b < bits; ++b) r |= ((j >> b) & 1u) << (bits - 1 - b);
  return r;
}

std::vector<size_t> bit_reversed_order(size_t n) {
  int bits = 0;
  while ((size_t(1) << bits) < n) ++bits;
  std::vector<size_t> order;
  order.reserve(n);
  for (uint32_t j = 0; j < (uint32_t(1) << bits); ++j) {
    const uint32_t r = bit_reverse(j, bits);
    if (r < n) order.push_back(r);
  }
  return order;
}

namespace {

float shade_at(const Image<float>& shade, glm::vec2 p) {
  return std::clamp(sample_bilinear(shade, p), 0.0f, 1.0f);
}

// The cross hatches along column k of the rib matrix: pieces over consecutive ribs that have vertex k
// and lie close together.
void cross_column(const Fishbone& fish, int k, const Image<float>& shade, const ToneParams& params,
                  float max_gap, std::vector<StrokePath>* out) {
  StrokePath column;
  auto flush = [&] {
    if (column.points.size() >= 2)
      for (StrokePath& piece : split_by_width(column, params.min_width)) out->push_back(std::move(piece));
    column = StrokePath{};
  };
  for (const Rib& rib : fish.ribs) {
    const glm::vec2* p = rib.vertex(k);
    if (!p || (!column.points.empty() && glm::length(*p - column.points.back()) > max_gap)) {
      flush();
      if (!p) continue;
    }
    const float c = shade_at(shade, *p);
    const float offset = c - params.c_min;  // c′ < 0 where cross hatches belong
    const float tone = std::clamp(1.0f + offset / params.c_min, params.c_min, 1.0f);
    column.points.push_back(*p);
    column.widths.push_back(offset < 0.0f ? (1.0f - tone) * params.width : 0.0f);
  }
  flush();
}

}  // namespace

HatchStrokes tone_map(const Fishbone& fish, const Image<float>& shade, const ToneParams& params,
                      const std::vector<size_t>& order) {
  HatchStrokes strokes;
  auto hatch = [&](const Rib& rib) {
    StrokePath band, core;
    band.points = rib.polyline();
    if (band.points.size() < 2) return;
    band.widths.assign(band.points.size(), params.width);
    core.points = band.points;
    for (glm::vec2 p : core.points) {
      const float c = std::clamp(shade_at(shade, p), params.c_min, params.c_max);
      core.widths.push_back((1.0f - c) * params.width);
    }
    strokes.bands.push_back(std::move(band));
    strokes.cores.push_back(std::move(core));
  };
  for (size_t index : order) hatch(fish.ribs[index]);
  // The fillers after the ribs they lie between, in their own bit-reversed order.
  for (size_t index : bit_reversed_order(fish.fillers.size())) hatch(fish.fillers[index]);
  if (params.cross_hatches && !fish.ribs.empty()) {
    int reach = 0;
    for (const Rib& rib : fish.ribs)
      reach = std::max({reach, int(rib.forward.size()), int(rib.backward.size())});
    const float spacing =
        fish.backbone.size() > 1 ? glm::length(fish.backbone[1] - fish.backbone[0]) : params.width;
    const int every = std::max(params.cross_every, 1);
    for (int k = -(reach / every) * every; k <= reach; k += every)
      cross_column(fish, k, shade, params, 3.0f * spacing, &strokes.cross);
  }
  return strokes;
}

DrawingGroup hatch_group(const HatchStrokes& strokes, const std::string& id) {
  DrawingGroup group{id, {}};
  for (size_t i = 0; i < strokes.cores.size(); ++i) {
    std::vector<glm::vec2> band = stroke_outline(strokes.bands[i]);
    if (band.size() >= 3) group.polygons.push_back({std::move(band), Ink::white});
    std::vector<glm::vec2> core = stroke_outline(strokes.cores[i]);
    if (core.size() >= 3) group.polygons.push_back({std::move(core), Ink::black});
  }
  return group;
}

DrawingGroup black_group(const std::vector<StrokePath>& strokes, const std::string& id) {
  DrawingGroup group{id, {}};
  for (const StrokePath& s : strokes) {
    std::vector<glm::vec2> outline = stroke_outline(s);
    if (outline.size() >= 3) group.polygons.push_back({std::move(outline), Ink::black});
  }
  return group;
}

}  // namespace relievo
