// The CGAL chart map and its failure paths: LSCM on a disk, the refusals (no boundary, a triangle that
// does not fit a manifold), and map_chart cutting a chart that is no disk instead of failing.
#include <gtest/gtest.h>

#include <cmath>

#include "chart_checks.h"
#include "parameterize/chart_graph.h"
#include "parameterize/chart_map.h"
#include "parameterize/grow_charts.h"
#include "parameterize/lscm_chart.h"

namespace relievo {
namespace {

using namespace parameterize_detail;

// A fan of `n` triangles round the origin in the plane z = x² + y² (a curved disk).
void make_fan(int n, std::vector<glm::dvec3>* positions, std::vector<glm::uvec3>* triangles) {
  positions->assign(1, glm::dvec3(0.0));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    positions->push_back({std::cos(a), std::sin(a), 1.0});
  }
  for (int i = 0; i < n; ++i) triangles->push_back({0u, unsigned(1 + i), unsigned(1 + (i + 1) % n)});
}

TEST(LscmChart, MapsADiskWithoutFlips) {
  std::vector<glm::dvec3> positions;
  std::vector<glm::uvec3> triangles;
  make_fan(12, &positions, &triangles);
  std::string error;
  const auto uv = lscm_chart(positions, triangles, &error);
  ASSERT_TRUE(uv) << error;
  ASSERT_EQ(uv->size(), positions.size());
  double signs = 0.0;
  for (const glm::uvec3& t : triangles) {
    const double o = ((*uv)[t.y].x - (*uv)[t.x].x) * ((*uv)[t.z].y - (*uv)[t.x].y) -
                     ((*uv)[t.y].y - (*uv)[t.x].y) * ((*uv)[t.z].x - (*uv)[t.x].x);
    EXPECT_NE(o, 0.0);
    signs += o > 0.0 ? 1.0 : -1.0;
  }
  EXPECT_EQ(std::abs(signs), double(triangles.size()));  // one orientation throughout
}

TEST(LscmChart, RefusesAClosedSurface) {
  const std::vector<glm::dvec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<glm::uvec3> triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::string error;
  EXPECT_FALSE(lscm_chart(positions, triangles, &error));
  EXPECT_EQ(error, "the chart has no boundary");
}

TEST(LscmChart, RefusesANonManifoldTriangle) {
  const std::vector<glm::dvec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const std::vector<glm::uvec3> triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};  // three on edge 0–1
  std::string error;
  EXPECT_FALSE(lscm_chart(positions, triangles, &error));
  EXPECT_EQ(error, "a triangle does not fit a manifold mesh");
}

TEST(MapChart, CutsABandIntoDisks) {
  // A closed band (an annulus: two boundary loops) handed to map_chart whole, as if grown so.
  Mesh band;
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * float(M_PI) * float(i) / float(n);
    band.positions.push_back({std::cos(a), std::sin(a), 0.0f});
    band.positions.push_back({std::cos(a), std::sin(a), 0.5f});
  }
  for (unsigned i = 0; i < unsigned(n); ++i) {
    const unsigned j = (i + 1) % unsigned(n);
    band.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    band.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  std::vector<uint32_t> degenerate;
  const ChartGraph graph = mesh_chart_graph(band, 180.0, &degenerate);
  ASSERT_TRUE(degenerate.empty());
  EXPECT_FALSE(is_disk(graph));
  ParameterizeParams params;
  params.max_normal_angle = 90.0;
  uint32_t splits = 0;
  const std::vector<ChartMap> maps = map_chart(graph, params, &splits);
  EXPECT_GE(maps.size(), 2u);
  EXPECT_GE(splits, 1u);
  size_t faces = 0;
  for (const ChartMap& map : maps) {
    faces += map.faces.size();
    const test::ChartTopology topology = test::chart_topology(band, map.faces);
    EXPECT_TRUE(topology.manifold && topology.euler == 1 && topology.loops == 1);
    EXPECT_EQ(flipped_triangles(map.corner_uv), 0u);
  }
  EXPECT_EQ(faces, band.face_count());
}

}  // namespace
}  // namespace relievo
