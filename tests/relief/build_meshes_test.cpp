#include "relief/build_meshes.h"

#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "relief/mesh_checks.h"
#include "relief/outline_shapes.h"

namespace relievo {

namespace {

struct Scene {
  std::vector<Stroke> strokes;
  std::vector<Group> groups;
};

// `count` realistic groups scattered over a 1024 × 768 canvas.
Scene random_scene(uint64_t seed, int count) {
  Scene scene;
  Rng rng(seed, 0);
  for (int g = 0; g < count; ++g) {
    const glm::vec2 start(rng.uniform(50.0f, 970.0f), rng.uniform(50.0f, 710.0f));
    const std::vector<Stroke> strokes = test::random_group_strokes(rng, start);
    Group group = test::group_of(uint32_t(scene.strokes.size()), uint32_t(strokes.size()), strokes[0].color,
                                 rng.uniform());
    scene.strokes.insert(scene.strokes.end(), strokes.begin(), strokes.end());
    scene.groups.push_back(group);
  }
  return scene;
}

// OpenMesh, an independent half-edge library, must accept every face (it refuses non-manifold ones) and
// find the same boundary loops.
void expect_openmesh_agrees(const StrokeMesh& mesh, size_t loops) {
  OpenMesh::TriMesh_ArrayKernelT<> om;
  std::vector<OpenMesh::VertexHandle> v;
  for (const glm::vec3& p : mesh.positions) v.push_back(om.add_vertex({p.x, p.y, p.z}));
  for (const glm::uvec3& t : mesh.triangles) {
    const OpenMesh::FaceHandle f = om.add_face(v[t.x], v[t.y], v[t.z]);
    ASSERT_TRUE(f.is_valid()) << "OpenMesh rejected a face";
  }
  size_t boundary_loops = 0;
  std::vector<bool> seen(om.n_halfedges(), false);
  for (auto h : om.halfedges()) {
    if (!om.is_boundary(h) || seen[size_t(h.idx())]) continue;
    ++boundary_loops;
    for (auto g = h; !seen[size_t(g.idx())]; g = om.next_halfedge_handle(g)) seen[size_t(g.idx())] = true;
  }
  EXPECT_EQ(boundary_loops, loops);
  for (size_t i = 0; i < mesh.positions.size(); ++i) EXPECT_EQ(om.is_boundary(v[i]), bool(mesh.boundary[i]));
}

}  // namespace

TEST(BuildMeshes, RealisticGroupsGiveMeshesKeepingEveryPromise) {
  const Scene scene = random_scene(7, 60);
  const MeshingResult r = build_stroke_meshes(scene.strokes, scene.groups, 1024, 768);
  EXPECT_EQ(r.report.groups, 60u);
  EXPECT_EQ(r.report.meshed, 60u) << "skipped: " << r.report.skipped_total();
  EXPECT_EQ(r.report.meshes, r.meshes.size());
  size_t vertices = 0;
  for (const StrokeMesh& m : r.meshes) {
    const MeshCheck c = check_stroke_mesh(m, nullptr);
    EXPECT_TRUE(c.ok()) << "group " << m.group << ": " << c.failure;
    EXPECT_EQ(c.upward, 1.0f);
    expect_openmesh_agrees(m, 1);
    EXPECT_FLOAT_EQ(m.weight, scene.groups[m.group].weight);
    vertices += m.positions.size();
    // Inside the canvas's relief-space extent (the groups are well inside it).
    for (const glm::vec3& p : m.positions) {
      EXPECT_GT(p.x, 0.0f);
      EXPECT_LT(p.x, 1.0f);
      EXPECT_GT(p.y, 0.0f);
      EXPECT_LT(p.y, 0.75f);
    }
  }
  EXPECT_EQ(vertices, r.report.vertices);
  EXPECT_GT(r.report.height_max, r.report.height_mean);
  EXPECT_GT(r.report.height_mean, 0.0f);
  EXPECT_GT(r.report.ms.wall, 0.0);
}

TEST(BuildMeshes, AGroupWithAHoleGivesAnAnnulus) {
  std::vector<glm::vec2> path;
  for (int i = 0; i <= 24; ++i) {
    const float a = 2.0f * test::kPi * float(i) / 24.0f;
    path.push_back(glm::vec2(200, 150) + 40.0f * glm::vec2(std::cos(a), std::sin(a)));
  }
  const std::vector<Stroke> strokes =
      test::strokes_along(path, 30.0f, 0.7f, {glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)});
  const MeshingResult r =
      build_stroke_meshes(strokes, {test::group_of(0, uint32_t(strokes.size()))}, 400, 300);
  ASSERT_EQ(r.meshes.size(), 1u);
  const MeshCheck c = check_stroke_mesh(r.meshes[0], nullptr);
  EXPECT_TRUE(c.ok()) << c.failure;
  EXPECT_EQ(c.boundary_loops, 2u);
  EXPECT_EQ(c.euler, 0);
  expect_openmesh_agrees(r.meshes[0], 2);
}

TEST(BuildMeshes, SameResultForAnyThreadCount) {
  const Scene scene = random_scene(3, 40);
  ReliefParams params;
  params.threads = 1;
  const MeshingResult one = build_stroke_meshes(scene.strokes, scene.groups, 800, 600, params);
  for (unsigned threads : {2u, 3u, 8u}) {
    params.threads = threads;
    const MeshingResult many = build_stroke_meshes(scene.strokes, scene.groups, 800, 600, params);
    ASSERT_EQ(many.meshes.size(), one.meshes.size());
    for (size_t i = 0; i < one.meshes.size(); ++i) {
      const StrokeMesh &a = one.meshes[i], &b = many.meshes[i];
      ASSERT_EQ(a.positions.size(), b.positions.size());
      ASSERT_EQ(a.triangles.size(), b.triangles.size());
      EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)),
                0);
      EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(glm::vec3)), 0);
      EXPECT_EQ(std::memcmp(a.colors.data(), b.colors.data(), a.colors.size() * sizeof(glm::vec3)), 0);
      EXPECT_EQ(a.triangles, b.triangles);
      EXPECT_EQ(a.group, b.group);
    }
    EXPECT_EQ(many.report.height_max, one.report.height_max);
    EXPECT_EQ(many.report.vertices, one.report.vertices);
  }
}

TEST(BuildMeshes, DegenerateGroupsAreCountedSkipsNotCrashes) {
  std::vector<Stroke> strokes;
  std::vector<Group> groups;
  const auto add = [&](std::vector<Stroke> s) {
    groups.push_back(test::group_of(uint32_t(strokes.size()), uint32_t(s.size())));
    strokes.insert(strokes.end(), s.begin(), s.end());
  };
  // One ordinary stroke (meshed), collinear strokes of zero width (meshed, widened), a tiny stroke, a
  // stroke with NaN, an empty group, an out-of-range index, strokes stacked on one point.
  add(test::strokes_along({{100, 100}}, 24.0f, 0.7f, {glm::vec3(1, 0, 0)}));
  add(test::strokes_along({{200, 100}, {205, 100}, {210, 100}, {215, 100}}, 10.0f, 1.0f,
                          {glm::vec3(0, 1, 0)}));
  add(test::strokes_along({{300, 100}}, 1.2f, 0.5f, {glm::vec3(0, 0, 1)}));
  std::vector<Stroke> nan = test::strokes_along({{400, 100}}, 20.0f, 0.7f, {glm::vec3(1)});
  nan[0].direction.x = std::nanf("");
  add(nan);
  groups.push_back(Group{});
  Group bad;
  bad.strokes = {9999};
  groups.push_back(bad);
  add(test::strokes_along({{500, 100}, {500, 100}, {500, 100}}, 16.0f, 0.6f, {glm::vec3(0.3f)}));
  const MeshingResult r = build_stroke_meshes(strokes, groups, 640, 480);
  EXPECT_EQ(r.report.groups, groups.size());
  EXPECT_EQ(r.report.meshed, 3u);
  EXPECT_EQ(r.report.skipped.at(kSkipTooSmall), 1u);
  EXPECT_EQ(r.report.skipped.at(kSkipEmptyGroup), 2u);
  EXPECT_EQ(r.report.skipped.at(kSkipBadStrokeIndex), 1u);
  EXPECT_EQ(r.report.meshed + r.report.skipped_total(), groups.size());
  for (const StrokeMesh& m : r.meshes) EXPECT_TRUE(check_stroke_mesh(m, nullptr).ok());
  EXPECT_THROW(build_stroke_meshes(strokes, groups, 640, 0), InputError);
  EXPECT_TRUE(build_stroke_meshes({}, {}, 64, 64).meshes.empty());
}

TEST(BuildMeshes, OilHeightsOnRealisticGroupsAreImpastoScale) {
  // Single strokes of a 1024 px canvas stand well below Table 3's piled-up maximum of 0.0032.
  const Scene scene = random_scene(11, 80);
  const MeshingResult oil = build_stroke_meshes(scene.strokes, scene.groups, 1024, 768);
  EXPECT_GT(oil.report.height_max, 0.0005f);
  EXPECT_LT(oil.report.height_max, 0.0032f);
  const MeshingResult relief = build_stroke_meshes(scene.strokes, scene.groups, 1024, 768, {}, Style::clay);
  EXPECT_NEAR(relief.report.height_max / oil.report.height_max, 50.0f, 10.0f);
  EXPECT_NEAR(relief.report.height_mean / oil.report.height_mean, 50.0f, 10.0f);
}

}  // namespace relievo
