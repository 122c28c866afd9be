#include "lineart/filler_ribs.h"

#include <algorithm>

namespace relievo {

namespace {

// A polyline as a rib: its first point the origin, the rest forward.
Rib rib_of(std::vector<glm::vec2> line) {
  Rib rib;
  rib.origin = line.front();
  rib.forward.assign(line.begin() + 1, line.end());
  return rib;
}

// Fills the gap between two vertex sequences a[k], b[k] (one side of two neighbouring ribs, k outward).
void fill_gap(const std::vector<glm::vec2>& a, const std::vector<glm::vec2>& b, const TraceDomain& domain,
              const FillerParams& params, int depth, std::vector<Rib>* out) {
  if (depth <= 0) return;
  const size_t n = std::min(a.size(), b.size());
  const float wide = 2.0f * params.spacing;
  size_t k = 0;
  while (k < n) {
    if (glm::length(a[k] - b[k]) <= wide) {
      ++k;
      continue;
    }
    // A run of wide gap, cut where its midpoints leave the domain.
    std::vector<glm::vec2> mid, run_a, run_b;
    for (; k < n && glm::length(a[k] - b[k]) > wide; ++k) {
      const glm::vec2 m = 0.5f * (a[k] + b[k]);
      if (!domain.inside(m)) {
        ++k;
        break;
      }
      mid.push_back(m);
      run_a.push_back(a[k]);
      run_b.push_back(b[k]);
    }
    if (mid.size() < size_t(std::max(params.min_vertices, 2))) continue;
    fill_gap(run_a, mid, domain, params, depth - 1, out);
    out->push_back(rib_of(mid));
    fill_gap(mid, run_b, domain, params, depth - 1, out);
  }
}

}  // namespace

std::vector<Rib> filler_ribs(const std::vector<Rib>& ribs, const TraceDomain& domain, const FillerParams& params) {
  std::vector<Rib> fillers;
  for (size_t i = 0; i + 1 < ribs.size(); ++i) {
    const Rib &a = ribs[i], &b = ribs[i + 1];
    if (a.forward.empty() && a.backward.empty()) continue;
    if (b.forward.empty() && b.backward.empty()) continue;
    fill_gap(a.forward, b.forward, domain, params, params.depth, &fillers);
    fill_gap(a.backward, b.backward, domain, params, params.depth, &fillers);
  }
  return fillers;
}

}  // namespace relievo
