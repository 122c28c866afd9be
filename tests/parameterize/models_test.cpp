// Complete parameterisations of real models: the Stanford bunny (70k triangles), fandisk (sharp creases),
// Suzanne (quads, open pieces), the Utah teapot (patches with repeated border vertices) and Spot.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "chart_checks.h"
#include "helpers.h"
#include "mesh/load.h"
#include "parameterize/parameterize.h"

namespace relievo {
namespace {

const std::filesystem::path kModels = std::filesystem::path(RELIEVO_SOURCE_DIR) / "models";

void expect_good_atlas(const std::filesystem::path& path) {
  SCOPED_TRACE(path.string());
  const Mesh mesh = load_mesh(path).mesh;
  ParameterizeParams params;
  params.use_texcoords = false;
  const Parameterization p = parameterize(mesh, params);
  test::expect_complete_disk_charts(mesh, p);
  EXPECT_FALSE(p.report.from_texcoords);
  EXPECT_LE(p.report.flipped_faces, mesh.face_count() / 1000);
  EXPECT_LT(p.report.mean_angle_distortion, 5.0);
  EXPECT_EQ(p.report.lscm_charts + p.report.planar_charts + p.report.faces_left_out, p.chart_count);
  std::printf("%s: %zu faces, %u charts (%u LSCM, %u planar, %u split), flips %u, angle distortion mean %.3f° "
              "max %.1f°, area distortion mean %.3f\n",
              path.filename().c_str(), mesh.face_count(), p.chart_count, p.report.lscm_charts,
              p.report.planar_charts, p.report.charts_split, p.report.flipped_faces, p.report.mean_angle_distortion,
              p.report.max_angle_distortion, p.report.mean_area_distortion);
}

std::filesystem::path shared(const char* name) {
  const std::filesystem::path dir = test::shared_models_dir();
  return dir.empty() ? dir : dir / name;
}

#define SKIP_WITHOUT(path)                                                             \
  if ((path).empty() || !std::filesystem::exists(path)) GTEST_SKIP() << "no shared models folder"

TEST(ModelParameterization, Bunny) {
  const auto path = shared("stanford-bunny.obj");
  SKIP_WITHOUT(path);
  expect_good_atlas(path);
}

TEST(ModelParameterization, Fandisk) {
  const auto path = shared("fandisk.obj");
  SKIP_WITHOUT(path);
  expect_good_atlas(path);
}

TEST(ModelParameterization, Suzanne) {
  const auto path = shared("suzanne.obj");
  SKIP_WITHOUT(path);
  expect_good_atlas(path);
}

TEST(ModelParameterization, BoxFacesAreItsCharts) {
  // The glTF sample box: its 90° creases are feature edges, so its six sides are six flat charts.
  const auto path = shared("BoxVertexColors.gltf");
  SKIP_WITHOUT(path);
  const Mesh box = load_mesh(path).mesh;
  const Parameterization p = parameterize(box);
  test::expect_complete_disk_charts(box, p);
  EXPECT_EQ(p.chart_count, 6u);
  EXPECT_LT(p.report.max_angle_distortion, 1e-3);
}

TEST(ModelParameterization, Teapot) { expect_good_atlas(kModels / "teapot.obj"); }

TEST(ModelParameterization, Spot) { expect_good_atlas(kModels / "spot.obj"); }

TEST(ModelParameterization, PaintedSpotPlyHasNoTexcoordsAndIsComputed) {
  const Mesh spot = load_mesh(kModels / "spot.ply").mesh;
  std::string warning;
  const Parameterization p = parameterize(spot, {}, &warning);
  EXPECT_EQ(warning, "model has no TEXCOORD_0; computing a parameterisation");
  test::expect_complete_disk_charts(spot, p);
  EXPECT_EQ(p.report.flipped_faces, 0u);
}

TEST(ModelParameterization, TexturedSpotsUseTheirIslands) {
  for (const char* name : {"spot.obj", "spot_painted.obj"}) {
    const Mesh spot = load_mesh(kModels / "spot-textured" / name).mesh;
    std::string warning;
    EXPECT_TRUE(parameterize(spot, {}, &warning).report.from_texcoords) << name << ": " << warning;
  }
}

TEST(ModelParameterization, SameBytesTwice) {
  const Mesh teapot = load_mesh(kModels / "teapot.obj").mesh;
  const Parameterization a = compute_parameterization(teapot), b = compute_parameterization(teapot);
  EXPECT_EQ(a.face_chart, b.face_chart);
  ASSERT_EQ(a.corner_uv.size(), b.corner_uv.size());
  EXPECT_EQ(std::memcmp(a.corner_uv.data(), b.corner_uv.data(), a.corner_uv.size() * sizeof(a.corner_uv[0])), 0);
}

}  // namespace
}  // namespace relievo
