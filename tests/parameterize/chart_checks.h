// Independent checks of a parameterisation for the tests: every chart a topological disk (counted here
// with plain maps, not through the stage's own topology code), finite uvs, per-chart areas.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <vector>

#include "mesh/mesh.h"
#include "parameterize/parameterize.h"

namespace relievo::test {

using PositionKey = std::tuple<float, float, float>;

inline PositionKey position_key(glm::vec3 p) { return {p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}; }

inline double triangle_area(const Mesh& mesh, size_t f) {
  const glm::uvec3 t = mesh.triangles[f];
  return 0.5 * glm::length(glm::cross(glm::dvec3(mesh.positions[t.y] - mesh.positions[t.x]),
                                      glm::dvec3(mesh.positions[t.z] - mesh.positions[t.x])));
}

inline double uv_area(const std::array<glm::vec2, 3>& q) {
  return 0.5 * ((double(q[1].x) - q[0].x) * (double(q[2].y) - q[0].y) - (double(q[1].y) - q[0].y) * (double(q[2].x) - q[0].x));
}

inline std::vector<std::vector<uint32_t>> chart_faces(const Parameterization& p) {
  std::vector<std::vector<uint32_t>> faces(p.chart_count);
  for (uint32_t f = 0; f < p.face_chart.size(); ++f) faces[p.face_chart[f]].push_back(f);
  return faces;
}

/// Euler characteristic V − E + F and boundary loop count of a face set over positions welded exactly;
/// `manifold` false when an edge has more than two faces or a boundary vertex more than two boundary edges.
struct ChartTopology {
  long euler = 0;
  int loops = 0;
  bool manifold = true;
};

inline ChartTopology chart_topology(const Mesh& mesh, const std::vector<uint32_t>& faces) {
  std::map<PositionKey, int> vertex;
  std::map<std::pair<int, int>, int> edges;
  for (const uint32_t f : faces) {
    int v[3];
    for (int k = 0; k < 3; ++k) v[k] = vertex.try_emplace(position_key(mesh.positions[mesh.triangles[f][k]]), int(vertex.size())).first->second;
    for (int k = 0; k < 3; ++k) ++edges[{std::min(v[k], v[(k + 1) % 3]), std::max(v[k], v[(k + 1) % 3])}];
  }
  ChartTopology topology;
  topology.euler = long(vertex.size()) - long(edges.size()) + long(faces.size());
  std::vector<int> parent(vertex.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)];
    return x;
  };
  std::map<int, int> boundary_degree;  // a pinched vertex has four boundary edges or more
  for (const auto& [edge, count] : edges) {
    if (count > 2) topology.manifold = false;
    if (count != 1) continue;
    ++boundary_degree[edge.first], ++boundary_degree[edge.second];
    parent[size_t(find(edge.first))] = find(edge.second);
  }
  std::set<int> roots;
  for (const auto& [v, degree] : boundary_degree) {
    roots.insert(find(v));
    if (degree != 2) topology.manifold = false;
  }
  topology.loops = int(roots.size());
  return topology;
}

/// Every face in a chart with finite uvs; every computed chart a disk whose uv area equals its 3D area.
inline void expect_complete_disk_charts(const Mesh& mesh, const Parameterization& p) {
  ASSERT_EQ(p.corner_uv.size(), mesh.face_count());
  ASSERT_EQ(p.face_chart.size(), mesh.face_count());
  ASSERT_EQ(p.report.charts.size(), p.chart_count);
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    ASSERT_LT(p.face_chart[f], p.chart_count) << "face " << f;
    for (const glm::vec2 q : p.corner_uv[f]) ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y)) << "face " << f;
  }
  const auto faces = chart_faces(p);
  for (uint32_t c = 0; c < p.chart_count; ++c) {
    ASSERT_FALSE(faces[c].empty()) << "chart " << c << " is empty";
    if (p.report.charts[c].method == ChartMethod::degenerate) continue;
    const ChartTopology topology = chart_topology(mesh, faces[c]);
    EXPECT_TRUE(topology.manifold && topology.euler == 1 && topology.loops == 1)
        << "chart " << c << " (" << faces[c].size() << " faces) is no disk: euler " << topology.euler << ", loops "
        << topology.loops;
    double area_3d = 0.0, area_uv = 0.0;
    for (const uint32_t f : faces[c]) area_3d += triangle_area(mesh, f), area_uv += std::abs(uv_area(p.corner_uv[f]));
    EXPECT_NEAR(area_uv, area_3d, 1e-4 * area_3d) << "chart " << c;
  }
}

}  // namespace relievo::test
