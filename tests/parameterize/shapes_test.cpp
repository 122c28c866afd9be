// The computed parameterisation on shapes built in code: a plane, a hemisphere, an open cylinder (all
// with known flattenings), a closed UV sphere, and inputs with zero-area triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "chart_checks.h"
#include "core/error.h"
#include "helpers.h"
#include "parameterize/parameterize.h"

namespace relievo {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A grid of (n + 1)² vertices over [0, 1]² mapped through `at`, two counter-clockwise triangles a cell.
template <class At>
Mesh make_grid(int n, int m, At at) {
  Mesh mesh;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) mesh.positions.push_back(at(float(i) / float(n), float(j) / float(m)));
  const auto id = [&](int i, int j) { return unsigned(j * (n + 1) + i); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

// An open cylinder of radius 1 and height 2 around z: the grid wrapped round, its seam welded (the last
// column's vertices are bit-identical to the first's).
Mesh make_cylinder(int segments, int rings) {
  return make_grid(segments, rings, [](float s, float t) {
    const float phi = s >= 1.0f ? 0.0f : 2.0f * kPi * s;
    return glm::vec3(std::cos(phi), std::sin(phi), 2.0f * t);
  });
}

// The upper hemisphere of radius 1, as a polar grid: rings of latitude from the pole down to the equator.
Mesh make_hemisphere(int segments, int rings) {
  Mesh mesh;
  mesh.positions.push_back({0.0f, 0.0f, 1.0f});
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float theta = 0.5f * kPi * float(r) / float(rings), phi = 2.0f * kPi * float(s) / float(segments);
      mesh.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  const auto id = [&](int r, int s) { return unsigned(1 + (r - 1) * segments + s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.push_back({0u, id(1, s), id(1, s + 1)});
    for (int r = 1; r < rings; ++r) {
      mesh.triangles.push_back({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
      mesh.triangles.push_back({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
    }
  }
  return mesh;
}

TEST(ComputeParameterization, PlaneIsOneUndistortedChart) {
  const Mesh plane = make_grid(20, 10, [](float s, float t) { return glm::vec3(3.0f * s, 1.5f * t, 0.0f); });
  const Parameterization p = compute_parameterization(plane);
  test::expect_complete_disk_charts(plane, p);
  EXPECT_EQ(p.chart_count, 1u);
  EXPECT_EQ(p.report.lscm_charts, 1u);
  EXPECT_EQ(p.report.flipped_faces, 0u);
  EXPECT_LT(p.report.mean_angle_distortion, 1e-3);
  EXPECT_LT(p.report.max_area_distortion, 1.0 + 1e-4);
  // A similarity of the plane: every uv edge as long as its 3D edge (uv area = 3D area fixes the scale).
  for (size_t f = 0; f < plane.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const float d3 = glm::distance(plane.positions[plane.triangles[f][k]], plane.positions[plane.triangles[f][(k + 1) % 3]]);
      EXPECT_NEAR(glm::distance(p.corner_uv[f][k], p.corner_uv[f][(k + 1) % 3]), d3, 1e-4f);
    }
}

TEST(ComputeParameterization, HemisphereChartsAreDisksWithoutFlips) {
  const Mesh hemisphere = make_hemisphere(48, 16);
  const Parameterization p = compute_parameterization(hemisphere);
  test::expect_complete_disk_charts(hemisphere, p);
  EXPECT_GE(p.chart_count, 1u);
  EXPECT_EQ(p.report.flipped_faces, 0u);
  EXPECT_EQ(p.report.lscm_charts, p.chart_count);
  EXPECT_LT(p.report.mean_angle_distortion, 2.0);
}

TEST(ComputeParameterization, CylinderIsDevelopedWithoutAngleDistortion) {
  const Mesh cylinder = make_cylinder(64, 16);
  const Parameterization p = compute_parameterization(cylinder);
  test::expect_complete_disk_charts(cylinder, p);
  // A closed band is no disk: it has to be cut, at least once round.
  EXPECT_GE(p.chart_count, 2u);
  EXPECT_EQ(p.report.flipped_faces, 0u);
  EXPECT_LT(p.report.mean_angle_distortion, 1.0);
  EXPECT_LT(p.report.mean_area_distortion, 1.01);
}

TEST(ComputeParameterization, ChartsTurnUpAlongV) {
  // The cylinder's axis as `up`: developed exactly, each chart's v is then the height and u the arc.
  ParameterizeParams params;
  params.up = {0.0f, 0.0f, 1.0f};
  const Mesh cylinder = make_cylinder(64, 16);
  const Parameterization p = compute_parameterization(cylinder, params);
  ASSERT_GE(p.chart_count, 2u);
  double worst = 0.0;
  for (size_t f = 0; f < cylinder.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      const float dz = cylinder.positions[cylinder.triangles[f][l]].z - cylinder.positions[cylinder.triangles[f][k]].z;
      worst = std::max(worst, double(std::abs(p.corner_uv[f][l].y - p.corner_uv[f][k].y - dz)));
    }
  EXPECT_LT(worst, 1e-3);
}

TEST(ComputeParameterization, WideConeStillCutsTheCylinderOpen) {
  // A 90° cone cannot hold the whole band either; the disk rule still cuts it open (no annulus charts).
  ParameterizeParams params;
  params.max_normal_angle = 90.0;
  const Mesh cylinder = make_cylinder(64, 4);
  const Parameterization p = compute_parameterization(cylinder, params);
  test::expect_complete_disk_charts(cylinder, p);
  EXPECT_LT(p.report.mean_angle_distortion, 1.0);
}

TEST(ComputeParameterization, ClosedSphereIsCutIntoDisks) {
  const Mesh sphere = test::make_sphere(1.0f, 24, 48);
  const Parameterization p = compute_parameterization(sphere);
  test::expect_complete_disk_charts(sphere, p);
  EXPECT_GE(p.chart_count, 2u);
  EXPECT_EQ(p.report.flipped_faces, 0u);
  EXPECT_LT(p.report.mean_angle_distortion, 3.0);
}

TEST(ComputeParameterization, FaceBudgetBoundsCharts) {
  ParameterizeParams params;
  params.max_chart_faces = 50;  // 75 while absorbing the leftovers of growing
  const Mesh plane = make_grid(20, 20, [](float s, float t) { return glm::vec3(s, t, 0.0f); });
  const Parameterization p = compute_parameterization(plane, params);
  test::expect_complete_disk_charts(plane, p);
  for (const ChartReport& chart : p.report.charts) EXPECT_LE(chart.faces, 75u);
  EXPECT_GE(p.chart_count, 800u / 50u);
}

TEST(ComputeParameterization, ZeroAreaTrianglesAreLeftOutButCovered) {
  Mesh mesh = make_grid(4, 4, [](float s, float t) { return glm::vec3(s, t, 0.0f); });
  const unsigned base = unsigned(mesh.positions.size());
  mesh.positions.push_back({2.0f, 0.0f, 0.0f});
  mesh.positions.push_back({3.0f, 0.0f, 0.0f});
  mesh.positions.push_back({4.0f, 0.0f, 0.0f});
  mesh.triangles.push_back({base, base + 1, base + 2});  // collinear
  mesh.triangles.push_back({0u, 0u, 1u});                // a repeated vertex
  const Parameterization p = compute_parameterization(mesh);
  test::expect_complete_disk_charts(mesh, p);
  EXPECT_EQ(p.report.faces_left_out, 2u);
  EXPECT_EQ(p.report.charts[p.face_chart[mesh.face_count() - 1]].method, ChartMethod::degenerate);
  EXPECT_EQ(p.report.flipped_faces, 0u);
}

TEST(ComputeParameterization, NonManifoldEdgeIsAChartBoundary) {
  // Three quads on one shared edge (a "book" of three pages): no chart may hold more than two of them
  // across that edge; each chart stays a disk.
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0, 1}, {0, 1, 0}, {0, 1, 1}, {-1, 0, 0}, {-1, 0, 1}};
  for (const unsigned a : {2u, 4u, 6u}) {
    mesh.triangles.push_back({0u, a, a + 1});
    mesh.triangles.push_back({0u, a + 1, 1u});
  }
  const Parameterization p = compute_parameterization(mesh);
  test::expect_complete_disk_charts(mesh, p);
  EXPECT_EQ(p.chart_count, 3u);
  EXPECT_EQ(p.report.flipped_faces, 0u);
}

TEST(ComputeParameterization, SameInputSameBytesWhateverTheThreads) {
  const Mesh sphere = test::make_sphere(1.0f, 32, 64);
  ParameterizeParams one, two;
  one.threads = 1;
  two.threads = 2;
  const Parameterization a = compute_parameterization(sphere, one), b = compute_parameterization(sphere, two),
                         c = compute_parameterization(sphere, two);
  for (const Parameterization* other : {&b, &c}) {
    ASSERT_EQ(a.chart_count, other->chart_count);
    EXPECT_EQ(a.face_chart, other->face_chart);
    ASSERT_EQ(a.corner_uv.size(), other->corner_uv.size());
    EXPECT_EQ(std::memcmp(a.corner_uv.data(), other->corner_uv.data(), a.corner_uv.size() * sizeof(a.corner_uv[0])), 0);
  }
}

TEST(ComputeParameterization, RefusesParamsOutOfRange) {
  const Mesh plane = make_grid(2, 2, [](float s, float t) { return glm::vec3(s, t, 0.0f); });
  ParameterizeParams params;
  params.max_normal_angle = 0.0;
  EXPECT_THROW(compute_parameterization(plane, params), InputError);
  params = {};
  params.max_normal_angle = NAN;
  EXPECT_THROW(compute_parameterization(plane, params), InputError);
  params = {};
  params.max_chart_faces = 0;
  EXPECT_THROW(compute_parameterization(plane, params), InputError);
  params = {};
  params.feature_angle = 181.0;
  EXPECT_THROW(parameterize(plane, params), InputError);
  params = {};
  params.max_area_distortion = 0.5;
  EXPECT_THROW(parameterize(plane, params), InputError);
  params = {};
  params.up.y = INFINITY;
  EXPECT_THROW(parameterize(plane, params), InputError);
}

}  // namespace
}  // namespace relievo
