// The model's own texture coordinates as the parameter domain: Spot's uv islands, and the refusals (with
// their reasons) that make parameterize compute one instead.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include "chart_checks.h"
#include "helpers.h"
#include "mesh/load.h"
#include "parameterize/parameterize.h"

namespace relievo {
namespace {

const std::filesystem::path kModels = std::filesystem::path(RELIEVO_SOURCE_DIR) / "models";

Mesh spot_textured() { return load_mesh(kModels / "spot-textured" / "spot.obj").mesh; }

// The uv islands counted here with a map of (position, uv) to the first face using it: faces meeting at
// one position with one uv are one island.
uint32_t island_count(const Mesh& mesh, const std::vector<std::array<glm::vec2, 3>>& uv) {
  std::vector<uint32_t> parent(mesh.face_count());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x];
    return x;
  };
  std::map<std::tuple<float, float, float, float, float>, uint32_t> first_face;
  for (uint32_t f = 0; f < mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = mesh.positions[mesh.triangles[f][k]];
      const auto key = std::make_tuple(p.x + 0.0f, p.y + 0.0f, p.z + 0.0f, uv[f][k].x + 0.0f, uv[f][k].y + 0.0f);
      const auto [it, inserted] = first_face.try_emplace(key, f);
      if (!inserted) parent[find(f)] = find(it->second);
    }
  uint32_t count = 0;
  for (uint32_t f = 0; f < mesh.face_count(); ++f) count += find(f) == f;
  return count;
}

TEST(TexcoordParameterization, SpotIslandsAreAccepted) {
  const Mesh spot = spot_textured();
  ASSERT_FALSE(spot.corner_texcoords.empty());
  std::string why_not;
  const auto p = texcoord_parameterization(spot, 0, &why_not);
  ASSERT_TRUE(p) << why_not;
  EXPECT_TRUE(p->report.from_texcoords);
  EXPECT_EQ(p->chart_count, island_count(spot, spot.corner_texcoords[0]));
  EXPECT_GT(p->chart_count, 1u);
  ASSERT_EQ(p->face_chart.size(), spot.face_count());
  // Each island scaled to its 3D area, oriented counter-clockwise, from (0, 0).
  const auto faces = test::chart_faces(*p);
  for (uint32_t c = 0; c < p->chart_count; ++c) {
    double area_3d = 0.0, area_uv = 0.0;
    glm::vec2 low(INFINITY);
    for (const uint32_t f : faces[c]) {
      area_3d += test::triangle_area(spot, f), area_uv += std::abs(test::uv_area(p->corner_uv[f]));
      for (const glm::vec2 q : p->corner_uv[f]) low = glm::min(low, q);
    }
    EXPECT_NEAR(area_uv, area_3d, 1e-4 * area_3d) << "island " << c;
    EXPECT_NEAR(low.x, 0.0f, 1e-6f);
    EXPECT_NEAR(low.y, 0.0f, 1e-6f);
  }
  EXPECT_LT(p->report.flipped_faces, spot.face_count() / 100);
  std::string warning = "unchanged?";
  const Parameterization chosen = parameterize(spot, {}, &warning);
  EXPECT_TRUE(chosen.report.from_texcoords);
  EXPECT_TRUE(warning.empty()) << warning;
}

TEST(TexcoordParameterization, ModelWithoutTexcoordsFallsBack) {
  const Mesh teapot = load_mesh(kModels / "teapot.obj").mesh;
  std::string why_not;
  EXPECT_FALSE(texcoord_parameterization(teapot, 0, &why_not));
  EXPECT_EQ(why_not, "model has no TEXCOORD_0");
  std::string warning;
  const Parameterization p = parameterize(teapot, {}, &warning);
  EXPECT_EQ(warning, "model has no TEXCOORD_0; computing a parameterisation");
  EXPECT_FALSE(p.report.from_texcoords);
  test::expect_complete_disk_charts(teapot, p);
}

TEST(TexcoordParameterization, AllCornersEqualAreRefused) {
  Mesh spot = spot_textured();
  for (auto& corners : spot.corner_texcoords[0]) corners.fill(glm::vec2(0.25f, 0.5f));
  std::string why_not;
  EXPECT_FALSE(texcoord_parameterization(spot, 0, &why_not));
  EXPECT_EQ(why_not, "TEXCOORD_0 is degenerate (every corner at one point)");
  std::string warning;
  const Parameterization p = parameterize(spot, {}, &warning);
  EXPECT_EQ(warning, "TEXCOORD_0 is degenerate (every corner at one point); computing a parameterisation");
  EXPECT_FALSE(p.report.from_texcoords);
  test::expect_complete_disk_charts(spot, p);
}

TEST(TexcoordParameterization, ManyZeroAreaTrianglesAreRefused) {
  Mesh spot = spot_textured();
  size_t collapsed = 0;
  for (size_t f = 0; f < spot.face_count(); f += 5, ++collapsed) {  // every fifth triangle: 20%
    auto& corners = spot.corner_texcoords[0][f];
    corners[2] = 0.5f * (corners[0] + corners[1]);  // a corner on the opposite side's midpoint
  }
  std::string why_not;
  EXPECT_FALSE(texcoord_parameterization(spot, 0, &why_not));
  const int percent = int(std::lround(100.0 * double(collapsed) / double(spot.face_count())));
  EXPECT_EQ(why_not, "TEXCOORD_0 is degenerate (" + std::to_string(percent) + "% zero-area triangles)");
  ParameterizeParams lenient;
  lenient.max_zero_uv_share = 0.5;
  EXPECT_TRUE(texcoord_parameterization(spot, 0, &why_not, lenient));
}

TEST(TexcoordParameterization, NonFiniteCoordinatesAreRefused) {
  Mesh spot = spot_textured();
  spot.corner_texcoords[0][7][1].x = INFINITY;
  spot.corner_texcoords[0][9][0].y = NAN;
  std::string why_not;
  EXPECT_FALSE(texcoord_parameterization(spot, 0, &why_not));
  EXPECT_EQ(why_not, "TEXCOORD_0 has 2 non-finite coordinates");
  EXPECT_FALSE(texcoord_parameterization(spot, 1, &why_not));
  EXPECT_EQ(why_not, "model has no TEXCOORD_1");
  std::string warning;
  EXPECT_FALSE(parameterize(spot, {}, &warning).report.from_texcoords);
  EXPECT_EQ(warning, "TEXCOORD_0 has 2 non-finite coordinates; computing a parameterisation");
}

TEST(TexcoordParameterization, UseTexcoordsOffAlwaysComputes) {
  const Mesh spot = spot_textured();
  ParameterizeParams params;
  params.use_texcoords = false;
  std::string warning = "x";
  const Parameterization p = parameterize(spot, params, &warning);
  EXPECT_FALSE(p.report.from_texcoords);
  EXPECT_TRUE(warning.empty());
}

}  // namespace
}  // namespace relievo
