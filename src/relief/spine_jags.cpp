#include "relief/spine_jags.h"

#include <algorithm>
#include <limits>

namespace relievo {

namespace {

struct Adjacency {
  std::vector<uint32_t> start, items;
};

Adjacency adjacency(std::span<const glm::uvec2> edges, size_t vertex_count) {
  Adjacency a;
  a.start.assign(vertex_count + 1, 0);
  for (const glm::uvec2& e : edges) ++a.start[e.x + 1], ++a.start[e.y + 1];
  for (size_t v = 0; v < vertex_count; ++v) a.start[v + 1] += a.start[v];
  a.items.resize(a.start.back());
  std::vector<uint32_t> fill(a.start.begin(), a.start.end() - 1);
  for (const glm::uvec2& e : edges) a.items[fill[e.x]++] = e.y, a.items[fill[e.y]++] = e.x;
  return a;
}

}  // namespace

size_t raise_spine_dips(std::span<const glm::uvec2> spine_edges, std::span<const glm::vec2> xy,
                        std::span<float> height) {
  const Adjacency adj = adjacency(spine_edges, height.size());
  const auto lowest_neighbour = [&](size_t v) {
    float lowest = std::numeric_limits<float>::max();
    for (uint32_t i = adj.start[v]; i < adj.start[v + 1]; ++i)
      lowest = std::min(lowest, height[adj.items[i]]);
    return lowest;
  };
  size_t changes = 0;
  // The paper's fix: a dip takes its neighbours' interpolated height. A raised vertex can leave a neighbour
  // newly below it, so a valley fills over several sweeps, converging only in the limit; a few sweeps do
  // the shaping.
  for (int sweep = 0; sweep < 4; ++sweep) {
    bool changed = false;
    for (size_t v = 0; v < height.size(); ++v) {
      if (adj.start[v + 1] - adj.start[v] < 2) continue;
      const float lowest = lowest_neighbour(v);
      if (!(height[v] < lowest)) continue;
      double weighted = 0.0, weights = 0.0;
      for (uint32_t i = adj.start[v]; i < adj.start[v + 1]; ++i) {
        const uint32_t n = adj.items[i];
        const double w = 1.0 / std::max(1e-12, double(glm::distance(xy[v], xy[n])));
        weighted += w * double(height[n]);
        weights += w;
      }
      height[v] = std::max(lowest, float(weighted / weights));
      ++changes;
      changed = true;
    }
    if (!changed) return changes;
  }
  // Then one pass that guarantees the promise: a remaining dip rises to its lowest neighbour. That ties it
  // with that neighbour, and no neighbour of a raised vertex can become a dip (all stand at least as high),
  // so no new dips appear and one pass suffices.
  for (size_t v = 0; v < height.size(); ++v) {
    if (adj.start[v + 1] - adj.start[v] < 2) continue;
    const float lowest = lowest_neighbour(v);
    if (height[v] < lowest) height[v] = lowest, ++changes;
  }
  return changes;
}

size_t count_spine_dips(std::span<const glm::uvec2> spine_edges, std::span<const float> height,
                        float tolerance) {
  const Adjacency adj = adjacency(spine_edges, height.size());
  size_t dips = 0;
  for (size_t v = 0; v < height.size(); ++v) {
    const uint32_t begin = adj.start[v], end = adj.start[v + 1];
    if (end - begin < 2) continue;
    float lowest = std::numeric_limits<float>::max();
    for (uint32_t i = begin; i < end; ++i) lowest = std::min(lowest, height[adj.items[i]]);
    if (height[v] < lowest - tolerance) ++dips;
  }
  return dips;
}

}  // namespace relievo
