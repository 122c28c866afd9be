// smooth_colors: lowers the colour field's total variation, keeps values in range, only the chosen channels.
#include "mesh/smooth_colors.h"

#include <gtest/gtest.h>

#include "helpers.h"
#include "mesh_shapes.h"

namespace relievo {
namespace {

TEST(SmoothColors, ReducesTotalVariationAndStaysInRange) {
  Mesh sphere = test::make_sphere(1.0f, 24, 48, true);  // red 1 on +x, 0 on -x: a sharp border
  double previous = test::red_total_variation(sphere);
  for (int pass = 0; pass < 5; ++pass) {
    sphere.colors = smooth_colors(sphere, {});
    const double now = test::red_total_variation(sphere);
    EXPECT_LT(now, previous) << pass;
    previous = now;
    for (const glm::vec4& c : sphere.colors) {
      ASSERT_GE(c.r, 0.0f);
      ASSERT_LE(c.r, 1.0f);
    }
  }
}

TEST(SmoothColors, OnlyTheChosenChannels) {
  const Mesh sphere = test::make_sphere(1.0f, 12, 24, true);  // blue is 1 - red
  const std::vector<glm::vec4> red_only = smooth_colors(sphere, {3, 0.5f, {true, false, false, false}});
  size_t red_changed = 0;
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    EXPECT_EQ(red_only[v].b, sphere.colors[v].b);
    EXPECT_EQ(red_only[v].g, sphere.colors[v].g);
    red_changed += red_only[v].r != sphere.colors[v].r;
  }
  EXPECT_GT(red_changed, 0u);
  EXPECT_EQ(smooth_colors(sphere, {0, 0.5f, {true, true, true, true}}), sphere.colors);
}

TEST(SmoothColors, CopiesAlongASeamStayEqual) {
  // Two triangles that share an edge only by position (a seam): smoothing still mixes across it.
  Mesh seam;
  seam.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  seam.triangles = {{0, 1, 2}, {3, 5, 4}};
  seam.colors = {glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f),
                 glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f)};
  const std::vector<glm::vec4> smoothed = smooth_colors(seam, {1, 0.5f, {true, false, false, false}});
  EXPECT_EQ(smoothed[1].r, smoothed[3].r);
  EXPECT_EQ(smoothed[2].r, smoothed[4].r);
  EXPECT_GT(smoothed[5].r, 0.0f);  // paint crossed the seam
  EXPECT_LT(smoothed[0].r, 1.0f);
}

}  // namespace
}  // namespace relievo
