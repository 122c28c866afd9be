#include "parameterize/grow_charts.h"

#include <cmath>
#include <deque>
#include <numbers>

#include "mesh/manifold.h"

namespace relievo::parameterize_detail {

namespace {

// Growing state shared by the charts of one partition.
struct Growth {
  const ChartGraph& graph;
  std::vector<int32_t> face_chart;      // −1 = not taken yet
  std::vector<int32_t> vertex_stamp;    // the last chart that used the vertex
};

// Whether adding face f to chart c keeps it a disk: glued along one edge whose opposite vertex is new,
// or along two edges (which then meet at a boundary vertex of the chart and become interior there).
bool keeps_disk(const Growth& g, uint32_t f, int32_t c) {
  int shared = 0, shared_side = -1;
  for (int k = 0; k < 3; ++k) {
    const int32_t n = g.graph.neighbors[f][k];
    if (n >= 0 && g.face_chart[n] == c) ++shared, shared_side = k;
  }
  if (shared == 2) return true;
  if (shared != 1) return false;  // 0: not adjacent; 3: it would close the chart into a sphere
  const uint32_t opposite = g.graph.triangles[f][(shared_side + 2) % 3];
  return g.vertex_stamp[opposite] != c;
}

void take(Growth* g, uint32_t f, int32_t c, std::vector<uint32_t>* chart, glm::dvec3* normal_sum) {
  g->face_chart[f] = c;
  for (int k = 0; k < 3; ++k) g->vertex_stamp[g->graph.triangles[f][k]] = c;
  chart->push_back(f);
  *normal_sum += g->graph.areas[f] * g->graph.normals[f];
}

std::vector<uint32_t> grow_one(Growth* g, uint32_t seed, int32_t c, double min_cos, uint32_t max_faces) {
  std::vector<uint32_t> chart;
  glm::dvec3 normal_sum(0.0);
  take(g, seed, c, &chart, &normal_sum);
  std::deque<uint32_t> queue;
  const auto push_neighbors = [&](uint32_t f) {
    for (const int32_t n : g->graph.neighbors[f])
      if (n >= 0 && g->face_chart[n] < 0) queue.push_back(uint32_t(n));
  };
  push_neighbors(seed);
  while (!queue.empty() && chart.size() < max_faces) {
    const uint32_t f = queue.front();
    queue.pop_front();
    if (g->face_chart[f] >= 0) continue;
    const double length = glm::length(normal_sum);
    const bool in_cone = length > 0.0 && glm::dot(g->graph.normals[f], normal_sum) >= min_cos * length;
    if (!in_cone || !keeps_disk(*g, f, c)) continue;
    take(g, f, c, &chart, &normal_sum);
    push_neighbors(f);
  }
  return chart;
}

}  // namespace

std::vector<std::vector<uint32_t>> grow_charts(const ChartGraph& graph, double max_normal_angle, uint32_t max_faces) {
  Growth g{graph, std::vector<int32_t>(graph.face_count(), -1), std::vector<int32_t>(graph.positions.size(), -1)};
  const double min_cos = std::cos(max_normal_angle * std::numbers::pi / 180.0);
  std::vector<std::vector<uint32_t>> charts;
  for (uint32_t seed = 0; seed < graph.face_count(); ++seed)
    if (g.face_chart[seed] < 0) charts.push_back(grow_one(&g, seed, int32_t(charts.size()), min_cos, max_faces));
  return charts;
}

bool is_disk(const ChartGraph& chart) {
  const EdgeTopology topology = edge_topology(chart.positions.size(), chart.triangles);
  if (!topology.manifold || topology.boundary_edges == 0) return false;
  // Count the boundary loops by walking boundary_next from each unvisited boundary vertex.
  std::vector<bool> seen(chart.positions.size(), false);
  size_t loops = 0;
  for (size_t v = 0; v < chart.positions.size(); ++v) {
    if (topology.boundary_next[v] < 0 || seen[v]) continue;
    ++loops;
    for (int64_t w = int64_t(v); w >= 0 && !seen[size_t(w)]; w = topology.boundary_next[size_t(w)]) seen[size_t(w)] = true;
  }
  const int64_t euler = int64_t(chart.positions.size()) - int64_t(topology.edges.size()) + int64_t(chart.face_count());
  return loops == 1 && euler == 1;
}

}  // namespace relievo::parameterize_detail
