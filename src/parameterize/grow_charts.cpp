#include "parameterize/grow_charts.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

#include "mesh/manifold.h"
#include "mesh/vertex_adjacency.h"

namespace relievo::parameterize_detail {

namespace {

// Growing state of one partition.
struct Growth {
  const ChartGraph& graph;
  VertexCorners at;                     // the corners at each vertex
  std::vector<int32_t> face_chart;      // −1 = not taken
  std::vector<glm::dvec3> normal_sums;  // per chart: Σ area · normal
  std::vector<uint32_t> sizes;          // per chart: faces

  bool vertex_in(uint32_t v, int32_t c) const {
    for (uint32_t i = at.start[v]; i < at.start[v + 1]; ++i)
      if (face_chart[at.corners[i] / 3] == c) return true;
    return false;
  }
  bool in_cone(uint32_t f, int32_t c, double min_cos) const {
    const double length = glm::length(normal_sums[size_t(c)]);
    return length > 0.0 && glm::dot(graph.normals[f], normal_sums[size_t(c)]) >= min_cos * length;
  }
  void take(uint32_t f, int32_t c) {
    face_chart[f] = c;
    normal_sums[size_t(c)] += graph.areas[f] * graph.normals[f];
    ++sizes[size_t(c)];
  }
  int32_t new_chart() {
    normal_sums.push_back(glm::dvec3(0.0));
    sizes.push_back(0);
    return int32_t(sizes.size() - 1);
  }
};

// Whether adding face f to chart c keeps it a disk: glued along one edge whose opposite vertex is new to
// the chart, or along two edges (which meet at a boundary vertex of the chart, interior afterwards).
bool keeps_disk(const Growth& g, uint32_t f, int32_t c) {
  int shared = 0, shared_side = -1;
  for (int k = 0; k < 3; ++k) {
    const int32_t n = g.graph.neighbors[f][k];
    if (n >= 0 && g.face_chart[n] == c) ++shared, shared_side = k;
  }
  if (shared == 2) return true;
  if (shared != 1) return false;  // 0: not adjacent; 3: it would close the chart into a sphere
  return !g.vertex_in(g.graph.triangles[f][(shared_side + 2) % 3], c);
}

void push_free_neighbors(const Growth& g, uint32_t f, std::deque<uint32_t>* queue) {
  for (const int32_t n : g.graph.neighbors[f])
    if (n >= 0 && g.face_chart[n] < 0) queue->push_back(uint32_t(n));
}

void grow_one(Growth* g, uint32_t seed, double min_cos, uint32_t max_faces) {
  const int32_t c = g->new_chart();
  g->take(seed, c);
  std::deque<uint32_t> queue;
  push_free_neighbors(*g, seed, &queue);
  while (!queue.empty() && g->sizes[size_t(c)] < max_faces) {
    const uint32_t f = queue.front();
    queue.pop_front();
    if (g->face_chart[f] >= 0 || !g->in_cone(f, c, min_cos) || !keeps_disk(*g, f, c)) continue;
    g->take(f, c);
    push_free_neighbors(*g, f, &queue);
  }
}

// Frees the faces of the charts below min_faces and lets neighbouring charts take them, breadth first
// from the charts' borders; each face goes to the adjacent chart whose mean normal it is closest to.
void dissolve_small_charts(Growth* g, const GrowthLimits& limits, double min_cos) {
  const uint32_t max_faces = limits.max_faces + limits.max_faces / 2;
  std::vector<bool> small(g->sizes.size());
  for (size_t c = 0; c < small.size(); ++c) small[c] = g->sizes[c] < limits.min_faces;
  for (int32_t& c : g->face_chart)
    if (c >= 0 && small[size_t(c)]) --g->sizes[size_t(c)], c = -1;
  std::deque<uint32_t> queue;
  for (uint32_t f = 0; f < g->graph.face_count(); ++f)
    if (g->face_chart[f] < 0) queue.push_back(f);
  while (!queue.empty()) {
    const uint32_t f = queue.front();
    queue.pop_front();
    if (g->face_chart[f] >= 0) continue;
    int32_t best = -1;
    double best_dot = -2.0;
    for (const int32_t n : g->graph.neighbors[f]) {
      const int32_t c = n >= 0 ? g->face_chart[n] : -1;
      if (c < 0 || g->sizes[size_t(c)] >= max_faces || !g->in_cone(f, c, min_cos) || !keeps_disk(*g, f, c)) continue;
      const double d = glm::dot(g->graph.normals[f], glm::normalize(g->normal_sums[size_t(c)]));
      if (d > best_dot || (d == best_dot && c < best)) best = c, best_dot = d;
    }
    if (best < 0) continue;
    g->take(f, best);
    push_free_neighbors(*g, f, &queue);
  }
}

}  // namespace

std::vector<std::vector<uint32_t>> grow_charts(const ChartGraph& graph, const GrowthLimits& limits) {
  Growth g{graph, vertex_corners(graph.positions.size(), graph.triangles), std::vector<int32_t>(graph.face_count(), -1), {}, {}};
  const double to_radians = std::numbers::pi / 180.0;
  const double min_cos = std::cos(limits.max_normal_angle * to_radians);
  for (uint32_t seed = 0; seed < graph.face_count(); ++seed)
    if (g.face_chart[seed] < 0) grow_one(&g, seed, min_cos, limits.max_faces);
  if (limits.min_faces > 1) {
    dissolve_small_charts(&g, limits, std::cos(std::min(90.0, 1.5 * limits.max_normal_angle) * to_radians));
    for (uint32_t seed = 0; seed < graph.face_count(); ++seed)
      if (g.face_chart[seed] < 0) grow_one(&g, seed, min_cos, limits.max_faces);
  }
  // Charts in the order grown, the dissolved (now empty) ones left out; faces ascending.
  std::vector<std::vector<uint32_t>> charts(g.sizes.size());
  for (uint32_t f = 0; f < graph.face_count(); ++f) charts[size_t(g.face_chart[f])].push_back(f);
  std::erase_if(charts, [](const std::vector<uint32_t>& chart) { return chart.empty(); });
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
