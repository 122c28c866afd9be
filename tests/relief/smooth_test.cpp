#include "relief/smooth.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "relief/inflate.h"
#include "relief/mesh_checks.h"
#include "relief/outline_shapes.h"
#include "relief/triangulate.h"

namespace relievo {

namespace {

StrokeMesh inflated(const Polygon& p, float ratio = 0.5f) {
  const TriangulateResult t = triangulate(p);
  EXPECT_TRUE(t.ok()) << t.failure;
  InflateParams params;
  params.height_ratio = ratio;
  return inflate(spine(t.mesh), {}, glm::vec3(0.5f), params).mesh;
}

// The smoothing rule written plainly (vec3, every guard sweep over all triangles until one holds nothing):
// smooth() must give the same positions and held count, bit for bit.
SmoothReport smooth_plainly(StrokeMesh* mesh, const SmoothParams& params) {
  SmoothReport report;
  const size_t nv = mesh->positions.size();
  const OneRing ring = one_ring(nv, mesh->triangles);
  std::vector<uint8_t> fixed(nv);
  for (size_t v = 0; v < nv; ++v) fixed[v] = mesh->boundary[v] || ring.start[v] == ring.start[v + 1];
  const auto area2 = [](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  std::vector<glm::vec3> now = mesh->positions;
  std::vector<float> floor(mesh->triangles.size());
  for (size_t f = 0; f < floor.size(); ++f) {
    const glm::uvec3 t = mesh->triangles[f];
    floor[f] = params.min_area_fraction * area2(now[t.x], now[t.y], now[t.z]);
  }
  for (int it = 0; it < params.iterations; ++it) {
    const std::vector<glm::vec3> before = now;
    for (size_t v = 0; v < nv; ++v) {
      if (fixed[v]) continue;
      glm::vec3 sum(0.0f);
      for (uint32_t i = ring.start[v]; i < ring.start[v + 1]; ++i) sum += before[ring.items[i]];
      const glm::vec3 u = sum * (1.0f / float(ring.start[v + 1] - ring.start[v])) - before[v];
      now[v] = before[v] + params.lambda * u;
    }
    std::vector<uint8_t> held(nv);
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t f = 0; f < floor.size(); ++f) {
        const glm::uvec3 t = mesh->triangles[f];
        if (area2(now[t.x], now[t.y], now[t.z]) >= floor[f]) continue;
        for (int k = 0; k < 3; ++k) {
          const uint32_t v = t[k];
          if (fixed[v] || held[v]) continue;
          held[v] = 1, changed = true, ++report.held_back;
          now[v].x = before[v].x, now[v].y = before[v].y;
        }
      }
    }
  }
  mesh->positions = now;
  return report;
}

}  // namespace

TEST(Smooth, LowersRoughnessAndNeverMovesTheBoundary) {
  Rng rng(17, 0);
  for (int i = 0; i < 12; ++i) {
    const Polygon p = i % 2 ? test::noisy_star(rng, {0.5f, 0.5f}, 0.01f, 0.04f, 3 + i % 4, 80 + 15 * i, 0.08f)
                            : test::sliver({0.5f, 0.5f}, 0.05f, 0.006f, float(i), 90);
    StrokeMesh mesh = inflated(p, i % 3 == 0 ? 18.0f : 0.4f);
    const StrokeMesh before = mesh;
    const SmoothReport r = smooth(&mesh);
    EXPECT_EQ(r.iterations, SmoothParams{}.iterations);
    EXPECT_LT(r.roughness_after, r.roughness_before);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      if (mesh.boundary[v]) {
        EXPECT_EQ(mesh.positions[v], before.positions[v]);  // bit for bit
      }
      EXPECT_GE(mesh.positions[v].z, 0.0f);
    }
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
    MeshCheckParams loose;
    loose.spine_dip_tolerance = 1.0f;  // smoothing alone does not promise a notch-free crest
    const MeshCheck check = check_stroke_mesh(mesh, &p, loose);
    EXPECT_TRUE(check.ok()) << check.failure;
    EXPECT_EQ(check.upward, 1.0f);
  }
}

TEST(Smooth, MoreIterationsAreSmoother) {
  Rng rng(4, 0);
  const Polygon p = test::noisy_star(rng, {0, 0}, 0.02f, 0.05f, 5, 200, 0.1f);
  double last = 1e9;
  for (int iterations : {0, 1, 3, 10}) {
    StrokeMesh mesh = inflated(p);
    SmoothParams params;
    params.iterations = iterations;
    const SmoothReport r = smooth(&mesh, params);
    EXPECT_LE(r.roughness_after, last * 1.0001);
    last = r.roughness_after;
  }
}

TEST(Smooth, GuardKeepsANoisyMeshFromFolding) {
  // A fine regular grid with random noise: λ = 1.2 overshoots; no triangle may flip.
  StrokeMesh m;
  const int n = 24;
  Rng rng(2, 0);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool edge = i == 0 || j == 0 || i == n || j == n;
      const glm::vec2 jitter =
          edge ? glm::vec2(0.0f) : 0.3f * glm::vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
      m.positions.push_back(
          {float(i) + jitter.x, float(j) + jitter.y, edge ? 0.0f : rng.uniform(0.0f, 3.0f)});
      m.boundary.push_back(edge);
      m.spine.push_back(0);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const unsigned a = unsigned(j * (n + 1) + i), b = a + 1, c = a + unsigned(n) + 2,
                     d = a + unsigned(n) + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  SmoothParams params;
  params.iterations = 50;
  const SmoothReport r = smooth(&m, params);
  EXPECT_LT(r.roughness_after, 0.5 * r.roughness_before);
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
    EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0f);
  }
}

TEST(Smooth, GivesExactlyThePlainRulesResult) {
  // The guard's worklist and the vec4 buffers are only a faster way to the same positions.
  Rng rng(23, 0);
  size_t held = 0;
  for (int i = 0; i < 8; ++i) {
    const Polygon p = i % 2 ? test::noisy_star(rng, {0.5f, 0.5f}, 0.01f, 0.04f, 3 + i % 4, 90 + 20 * i, 0.1f)
                            : test::sliver({0.5f, 0.5f}, 0.05f, 0.005f, float(i), 100);
    StrokeMesh mesh = inflated(p, i % 3 == 0 ? 18.0f : 0.4f);
    StrokeMesh plain = mesh;
    SmoothParams params;
    params.iterations = 10 + 5 * i;
    const SmoothReport r = smooth(&mesh, params);
    EXPECT_EQ(r.held_back, smooth_plainly(&plain, params).held_back);
    for (size_t v = 0; v < mesh.positions.size(); ++v) ASSERT_EQ(mesh.positions[v], plain.positions[v]) << v;
    held += r.held_back;
  }
  EXPECT_GT(held, 0u);  // the guard was exercised
}

TEST(Smooth, OneRingListsEachNeighbourOnceAroundInteriorVertices) {
  StrokeMesh fan;  // a hexagon fan around vertex 0
  fan.positions.push_back({0, 0, 1});
  for (int k = 0; k < 6; ++k) {
    const float a = test::kPi * float(k) / 3.0f;
    fan.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  for (unsigned k = 0; k < 6; ++k) fan.triangles.push_back({0u, 1 + k, 1 + (k + 1) % 6});
  const OneRing ring = one_ring(fan.positions.size(), fan.triangles);
  EXPECT_EQ(ring.start[1] - ring.start[0], 6u);
  std::vector<uint32_t> around(ring.items.begin() + ring.start[0], ring.items.begin() + ring.start[1]);
  std::sort(around.begin(), around.end());
  EXPECT_EQ(around, (std::vector<uint32_t>{1, 2, 3, 4, 5, 6}));
  std::vector<uint8_t> fixed{0, 1, 1, 1, 1, 1, 1};
  EXPECT_NEAR(roughness(fan.positions, ring, fixed), 1.0, 1e-5);  // centroid (0,0,0) − (0,0,1)
}

}  // namespace relievo
