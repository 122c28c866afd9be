#include "strokes/depth_layers.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relievo {

void assign_depth_layers(const std::vector<Stroke>& strokes, std::vector<Group>* groups, int layers) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (Group& g : *groups) {
    double sum = 0.0;
    size_t count = 0;
    for (const uint32_t i : g.strokes)
      if (i < strokes.size() && std::isfinite(strokes[i].depth)) sum += double(strokes[i].depth), ++count;
    g.depth = count ? float(sum / double(count)) : 0.0f;
    g.layer = 0;
    lo = std::min(lo, g.depth);
    hi = std::max(hi, g.depth);
  }
  if (layers <= 1 || !(hi > lo)) return;
  const float scale = float(layers) / (hi - lo);
  for (Group& g : *groups) g.layer = std::clamp(int((hi - g.depth) * scale), 0, layers - 1);
}

}  // namespace relievo
