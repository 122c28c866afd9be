#include "parameterize/chart_graph.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/vertex_adjacency.h"

namespace relievo::parameterize_detail {

namespace {

// One triangle side: its welded end points in increasing order, and which face corner starts it.
struct Side {
  uint32_t low, high;
  uint32_t corner;  // 3 · local face + k: the side runs from corner k to corner k + 1
  bool operator<(const Side& o) const {
    if (low != o.low) return low < o.low;
    if (high != o.high) return high < o.high;
    return corner < o.corner;
  }
};

// Joins the faces on each side that exactly two consistently oriented faces of one object share, unless
// the side is a feature edge.
void join_sides(ChartGraph* graph, const Mesh& mesh, double feature_angle) {
  std::vector<Side> sides;
  sides.reserve(3 * graph->face_count());
  for (uint32_t f = 0; f < graph->face_count(); ++f)
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = graph->triangles[f][k], b = graph->triangles[f][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), 3 * f + k});
    }
  std::sort(sides.begin(), sides.end());
  const double min_cos = std::cos(feature_angle * std::numbers::pi / 180.0);
  for (size_t i = 0; i < sides.size();) {
    size_t j = i + 1;
    while (j < sides.size() && sides[j].low == sides[i].low && sides[j].high == sides[i].high) ++j;
    if (j - i == 2) {
      const uint32_t f1 = sides[i].corner / 3, k1 = sides[i].corner % 3;
      const uint32_t f2 = sides[i + 1].corner / 3, k2 = sides[i + 1].corner % 3;
      const bool opposite = graph->triangles[f1][k1] == graph->triangles[f2][(k2 + 1) % 3];
      const bool same_object = mesh.object_of(graph->faces[f1]) == mesh.object_of(graph->faces[f2]);
      const bool smooth = glm::dot(graph->normals[f1], graph->normals[f2]) >= min_cos;
      if (opposite && same_object && smooth) {
        graph->neighbors[f1][k1] = int32_t(f2);
        graph->neighbors[f2][k2] = int32_t(f1);
      }
    }
    i = j;
  }
}

}  // namespace

bool degenerate_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  return !(glm::length(glm::cross(b - a, c - a)) > 1e-10 * longest);
}

ChartGraph mesh_chart_graph(const Mesh& mesh, double feature_angle, std::vector<uint32_t>* degenerate) {
  const VertexAdjacency welded = vertex_adjacency(mesh.positions, mesh.triangles);
  ChartGraph graph;
  graph.positions.reserve(welded.group_count());
  for (const uint32_t v : welded.representative) graph.positions.push_back(glm::dvec3(mesh.positions[v]));
  for (uint32_t f = 0; f < mesh.face_count(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::uvec3 w{welded.group[t.x], welded.group[t.y], welded.group[t.z]};
    const glm::dvec3 &a = graph.positions[w.x], &b = graph.positions[w.y], &c = graph.positions[w.z];
    if (w.x == w.y || w.y == w.z || w.z == w.x || degenerate_triangle(a, b, c)) {
      degenerate->push_back(f);
      continue;
    }
    const glm::dvec3 cross = glm::cross(b - a, c - a);
    graph.faces.push_back(f);
    graph.triangles.push_back(w);
    graph.normals.push_back(glm::normalize(cross));
    graph.areas.push_back(0.5 * glm::length(cross));
  }
  graph.neighbors.assign(graph.face_count(), {-1, -1, -1});
  join_sides(&graph, mesh, feature_angle);
  return graph;
}

std::vector<ChartGraph> subgraphs(const ChartGraph& graph, const std::vector<std::vector<uint32_t>>& parts) {
  // Local numbers in the part being built; the stamps say which part wrote them, so nothing is reset.
  std::vector<int32_t> face_part(graph.face_count(), -1), vertex_part(graph.positions.size(), -1);
  std::vector<uint32_t> face_index(graph.face_count()), vertex_index(graph.positions.size());
  std::vector<ChartGraph> out(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) {
    ChartGraph& part = out[p];
    for (uint32_t i = 0; i < parts[p].size(); ++i) face_part[parts[p][i]] = int32_t(p), face_index[parts[p][i]] = i;
    for (const uint32_t f : parts[p]) {
      part.faces.push_back(graph.faces[f]);
      part.normals.push_back(graph.normals[f]);
      part.areas.push_back(graph.areas[f]);
      glm::uvec3 t;
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = graph.triangles[f][k];
        if (vertex_part[v] != int32_t(p)) {
          vertex_part[v] = int32_t(p);
          vertex_index[v] = uint32_t(part.positions.size());
          part.positions.push_back(graph.positions[v]);
        }
        t[k] = vertex_index[v];
      }
      part.triangles.push_back(t);
      std::array<int32_t, 3> n{-1, -1, -1};
      for (int k = 0; k < 3; ++k) {
        const int32_t g = graph.neighbors[f][k];
        if (g >= 0 && face_part[g] == int32_t(p)) n[k] = int32_t(face_index[g]);
      }
      part.neighbors.push_back(n);
    }
  }
  return out;
}

ChartGraph subgraph(const ChartGraph& graph, std::span<const uint32_t> subset) {
  return std::move(subgraphs(graph, {std::vector<uint32_t>(subset.begin(), subset.end())}).front());
}

}  // namespace relievo::parameterize_detail
