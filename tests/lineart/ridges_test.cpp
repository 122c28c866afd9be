// engrave_ridges: ink pieces raised into ridges — boundary on the plate, crests that follow the width,
// a closed loop of ink that keeps its hole, degenerate pieces skipped, any thread count the same.
#include "lineart/ridges.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "compose/compose.h"
#include "core/error.h"
#include "mesh/manifold.h"
#include "relief/outline.h"

namespace relievo {
namespace {

constexpr int kWidth = 200, kHeight = 100;

StrokePath line(glm::vec2 from, glm::vec2 to, float width, int points = 41) {
  StrokePath s;
  for (int i = 0; i < points; ++i) {
    s.points.push_back(glm::mix(from, to, float(i) / float(points - 1)));
    s.widths.push_back(width);
  }
  return s;
}

// A closed loop of ink: the first point repeated at the end.
StrokePath ring(glm::vec2 centre, float radius, float width) {
  StrokePath s;
  for (int i = 0; i <= 64; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(i % 64) / 64.0f;
    s.points.push_back(centre + radius * glm::vec2(std::cos(a), std::sin(a)));
    s.widths.push_back(width);
  }
  return s;
}

RidgeParams params_for_test() {
  RidgeParams p;
  p.spacing = 0.02f;  // 4 px on a 200 px canvas
  p.ridge_height = 0.01f;
  return p;
}

float highest(const StrokeMesh& mesh) {
  float z = 0.0f;
  for (const glm::vec3& p : mesh.positions) z = std::max(z, p.z);
  return z;
}

TEST(LineartRidges, ALineBecomesOneRidgeStandingOnThePlate) {
  const Ridges ridges = engrave_ridges({line({20, 50}, {120, 50}, 4.0f)}, kWidth, kHeight, params_for_test());
  ASSERT_EQ(ridges.meshes.size(), 1u);
  EXPECT_EQ(ridges.report.ridges, 1u);
  EXPECT_EQ(ridges.report.triangles, ridges.meshes[0].triangles.size());
  const StrokeMesh& mesh = ridges.meshes[0];
  EXPECT_TRUE(edge_topology(mesh.positions.size(), mesh.triangles).manifold);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    if (mesh.boundary[v]) {
      EXPECT_EQ(mesh.positions[v].z, 0.0f);
    }
    EXPECT_GE(mesh.positions[v].z, 0.0f);
  }
  // A ridge one spacing wide crests near ridge_height (a little lower after smoothing).
  const float crest = highest(mesh);
  EXPECT_GT(crest, 0.6f * 0.01f);
  EXPECT_LT(crest, 1.15f * 0.01f);
  EXPECT_NEAR(ridges.report.height_max, crest, 1e-7f);
  // It covers the line and nothing beyond its ends (pixel 70, 50 is its middle).
  EXPECT_GT(surface_height(mesh, pixel_to_relief({70, 50}, kWidth, kHeight)), 0.5f * crest);
  EXPECT_LT(surface_height(mesh, pixel_to_relief({70, 56}, kWidth, kHeight)), 0.0f);
  EXPECT_LT(surface_height(mesh, pixel_to_relief({126, 50}, kWidth, kHeight)), 0.0f);
}

TEST(LineartRidges, CrestsRiseInProportionToTheWidth) {
  const Ridges ridges = engrave_ridges({line({20, 25}, {180, 25}, 3.0f), line({20, 75}, {180, 75}, 6.0f)},
                                       kWidth, kHeight, params_for_test());
  ASSERT_EQ(ridges.meshes.size(), 2u);
  const float ratio = highest(ridges.meshes[1]) / highest(ridges.meshes[0]);
  EXPECT_GT(ratio, 1.6f);
  EXPECT_LT(ratio, 2.4f);
  RidgeParams taller = params_for_test();
  taller.ridge_height *= 2.0f;
  const Ridges tall = engrave_ridges({line({20, 25}, {180, 25}, 3.0f)}, kWidth, kHeight, taller);
  EXPECT_NEAR(highest(tall.meshes[0]) / highest(ridges.meshes[0]), 2.0f, 0.05f);
}

TEST(LineartRidges, AClosedLoopOfInkKeepsItsHole) {
  const glm::vec2 centre(100, 50);
  const Ridges ridges = engrave_ridges({ring(centre, 30.0f, 4.0f)}, kWidth, kHeight, params_for_test());
  ASSERT_EQ(ridges.meshes.size(), 1u);
  EXPECT_EQ(ridges.report.holes, 1u);
  const StrokeMesh& mesh = ridges.meshes[0];
  EXPECT_TRUE(edge_topology(mesh.positions.size(), mesh.triangles).manifold);
  const glm::vec2 c = pixel_to_relief(centre, kWidth, kHeight);
  for (const glm::vec3& p : mesh.positions)
    EXPECT_GT(glm::length(glm::vec2(p) - c) * float(kWidth), 30.0f - 2.0f - 0.5f);
  for (int k = 0; k < 8; ++k) {
    const float a = float(k) * 0.785f + 0.2f;
    const glm::vec2 on_ring = centre + 30.0f * glm::vec2(std::cos(a), std::sin(a));
    EXPECT_GT(surface_height(mesh, pixel_to_relief(on_ring, kWidth, kHeight)), 0.0f) << k;
  }
}

TEST(LineartRidges, DegeneratePiecesAreSkippedAndCounted) {
  StrokePath speck = line({50, 50}, {50.1f, 50}, 0.2f, 2);
  StrokePath broken = line({10, 10}, {40, 10}, 3.0f, 5);
  for (glm::vec2& p : broken.points) p.x = std::nanf("");
  const Ridges ridges =
      engrave_ridges({speck, broken, line({20, 80}, {90, 80}, 3.0f)}, kWidth, kHeight, params_for_test());
  EXPECT_EQ(ridges.report.pieces, 3u);
  EXPECT_EQ(ridges.report.ridges, 1u);
  EXPECT_EQ(ridges.report.skipped.at(kSkipTooSmall), 1u);
  EXPECT_EQ(ridges.report.skipped.at(kSkipEmptyGroup), 1u);
  ASSERT_EQ(ridges.meshes.size(), 1u);
  EXPECT_EQ(ridges.meshes[0].group, 2u);  // the piece it came from
}

TEST(LineartRidges, TheThreadCountChangesNothing) {
  std::vector<StrokePath> pieces;
  for (int k = 0; k < 12; ++k)
    pieces.push_back(
        line({10.0f + 3.0f * float(k), 10}, {60.0f + 10.0f * float(k), 90}, 1.0f + 0.3f * float(k)));
  pieces.push_back(ring({150, 50}, 20.0f, 3.0f));
  RidgeParams one = params_for_test(), four = params_for_test();
  one.threads = 1;
  four.threads = 4;
  const Ridges a = engrave_ridges(pieces, kWidth, kHeight, one),
               b = engrave_ridges(pieces, kWidth, kHeight, four);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    EXPECT_EQ(a.meshes[m].positions, b.meshes[m].positions);
    EXPECT_EQ(a.meshes[m].triangles, b.meshes[m].triangles);
  }
}

TEST(LineartRidges, ParametersOutOfRangeAreRefused) {
  const std::vector<StrokePath> pieces = {line({20, 50}, {120, 50}, 4.0f)};
  RidgeParams p = params_for_test();
  p.ridge_height = 0.0f;
  EXPECT_THROW(engrave_ridges(pieces, kWidth, kHeight, p), InputError);
  p = params_for_test();
  p.ridge_height = std::nanf("");
  EXPECT_THROW(engrave_ridges(pieces, kWidth, kHeight, p), InputError);
  p = params_for_test();
  p.spacing = 0.0f;
  EXPECT_THROW(engrave_ridges(pieces, kWidth, kHeight, p), InputError);
  EXPECT_THROW(engrave_ridges(pieces, 0, kHeight, params_for_test()), InputError);
}

}  // namespace
}  // namespace relievo
