#include "compose/compose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compose/stroke_domes.h"
#include "core/error.h"
#include "core/rng.h"

namespace relievo {
namespace {

// The highest placed-mesh surface over a relief point, or 0 (bare canvas).
float brute_force_height(const Relief& relief, glm::vec2 xy) {
  float best = 0.0f;
  for (const StrokeMesh& m : relief.meshes) best = std::max(best, surface_height(m, xy));
  return best;
}

TEST(PaintersOrder, HeaviestFirstAndTotal) {
  std::vector<StrokeMesh> meshes = test::make_random_domes(50, 3);
  meshes[7].weight = meshes[8].weight;  // a tie, broken by group
  const std::vector<uint32_t> order = painters_order(meshes);
  ASSERT_EQ(order.size(), meshes.size());
  std::vector<int> seen(meshes.size(), 0);
  for (size_t k = 0; k < order.size(); ++k) {
    ++seen[order[k]];
    if (k > 0) {
      const StrokeMesh &a = meshes[order[k - 1]], &b = meshes[order[k]];
      EXPECT_TRUE(a.weight > b.weight || (a.weight == b.weight && a.group < b.group));
    }
  }
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(Compose, StrokesOfANearerObjectLieOverAFartherOne) {
  // Two overlapping domes: the farther one (layer 0) is the lighter, so weight alone would paint it last,
  // over the nearer one; the depth layer paints the nearer one (layer 1) over it.
  const glm::vec3 near_color(0.1f, 0.8f, 0.1f), far_color(0.8f, 0.1f, 0.1f);
  std::vector<StrokeMesh> meshes = {test::make_dome({0.45f, 0.375f}, 0.2f, 0.01f, near_color, 8, 24, 5.0f, 0),
                                    test::make_dome({0.55f, 0.375f}, 0.2f, 0.01f, far_color, 8, 24, 1.0f, 1)};
  meshes[0].layer = 1;
  meshes[1].layer = 0;
  const Relief relief = compose(meshes, {200, 150});  // paint piles on paint: the later lies on top
  const glm::vec3 middle = relief.color(100, 75);  // inside both
  EXPECT_LT(glm::distance(middle, near_color), 0.05f);
  EXPECT_EQ(relief.order[0], 1u);
  meshes[0].layer = meshes[1].layer = 0;  // same layer: the weight order (outside in) decides
  EXPECT_LT(glm::distance(compose(meshes, {200, 150}).color(100, 75), far_color), 0.05f);
}

TEST(Compose, FieldEqualsMeshSurfaceAtPixelCentres) {
  const std::vector<StrokeMesh> meshes = test::make_random_domes(40, 11, 0.75f);
  const Relief relief = compose(meshes, {200, 150});
  ASSERT_EQ(relief.height.width, 200);
  ASSERT_EQ(relief.height.height, 150);
  EXPECT_FLOAT_EQ(relief.cell, 1.0f / 200.0f);
  Rng rng(5);
  int compared = 0;
  for (int n = 0; n < 2000; ++n) {
    const int i = int(rng.below(200)), j = int(rng.below(150));
    const glm::vec2 xy = relief.pixel_to_relief({float(i) + 0.5f, float(j) + 0.5f});
    const float expected = brute_force_height(relief, xy);
    // Vertices snap to 1/256 pixel in the rasterizer; slopes here stay below 2, so 0.01 px of slack.
    EXPECT_NEAR(relief.height(i, j), expected, 2.0f * relief.cell / 100.0f) << i << "," << j;
    ++compared;
  }
  EXPECT_EQ(compared, 2000);
}

TEST(Compose, SingleDomeCoversItsDiscAndReachesItsHeight) {
  const float radius = 0.2f, height = 0.03f;
  const std::vector<StrokeMesh> meshes = {
      test::make_dome({0.5f, 0.5f}, radius, height, glm::vec3(0.2f), 24, 96)};
  const Relief relief = compose(meshes, {400, 400});
  const double disc_pixels = std::numbers::pi * double(radius * radius) / double(relief.cell * relief.cell);
  // A 96-gon inscribed in the circle has 0.07% less area; the rest is pixel discretisation.
  EXPECT_NEAR(double(relief.report.painted_pixels), disc_pixels, 0.01 * disc_pixels);
  EXPECT_NEAR(relief.report.height_max, height, 0.01f * height);
  EXPECT_GT(relief.report.height_mean, 0.5f * height);
  EXPECT_LT(relief.report.height_mean, height);
  EXPECT_EQ(relief.report.meshes, 1u);
  EXPECT_EQ(relief.report.triangles, meshes[0].triangles.size());
  // Unpainted pixels are bare canvas.
  EXPECT_EQ(relief.height(2, 2), 0.0f);
  EXPECT_EQ(relief.painted(2, 2), 0);
  EXPECT_EQ(relief.painted(200, 200), 1);
}

TEST(Compose, LaterStrokeSitsOnThePaintBeneath) {
  // A heavy wide dome (painted first) and a light small dome on top of its crest.
  const glm::vec2 c(0.5f, 0.5f);
  const float h1 = 0.02f, h2 = 0.005f;
  const std::vector<StrokeMesh> meshes = {test::make_dome(c, 0.05f, h2, glm::vec3(0, 0, 1), 8, 32, 1.0f, 1),
                                          test::make_dome(c, 0.3f, h1, glm::vec3(1, 0, 0), 16, 64, 5.0f, 0)};
  const Relief piled = compose(meshes, {300, 300});
  ASSERT_EQ(piled.order[0], 1u);  // the heavy one first
  const int centre = 150;
  EXPECT_NEAR(piled.height(centre, centre), h1 + h2, 0.02f * (h1 + h2));
  // The top-most paint is the small blue dome.
  EXPECT_NEAR(piled.color(centre, centre).b, 1.0f, 1e-5f);
  // Its base ring follows the big dome: lifted by the big dome's height there.
  const StrokeMesh& small = piled.meshes[1];
  for (size_t v = 0; v < small.positions.size(); ++v) {
    if (small.boundary[v]) {
      EXPECT_GT(small.positions[v].z, 0.9f * h1);
    }
  }

  ComposeParams flat;
  flat.pile = false;
  const Relief stood = compose(meshes, {300, 300}, flat);
  EXPECT_NEAR(stood.height(centre, centre), h1, 0.02f * h1);
  EXPECT_GT(piled.report.height_mean, stood.report.height_mean);
}

TEST(Compose, PileShareLiftsAStrokeByThatShareOfThePaintBeneath) {
  const glm::vec2 c(0.5f, 0.5f);
  const float h1 = 0.02f, h2 = 0.005f;
  const std::vector<StrokeMesh> meshes = {test::make_dome(c, 0.05f, h2, glm::vec3(0, 0, 1), 8, 32, 1.0f, 1),
                                          test::make_dome(c, 0.3f, h1, glm::vec3(1, 0, 0), 16, 64, 5.0f, 0)};
  ComposeParams half;
  half.pile_share = 0.5f;
  const Relief piled = compose(meshes, {300, 300}, half);
  // The small dome's crest stands half the big one higher than its own height; the big one still shows
  // round it.
  EXPECT_NEAR(piled.height(150, 150), 0.5f * h1 + h2, 0.02f * (0.5f * h1 + h2));
  EXPECT_NEAR(piled.color(150, 150).b, 1.0f, 1e-5f);
  // Stacks converge: many equal domes on one spot stand about twice one dome with share ½.
  std::vector<StrokeMesh> stack;
  for (uint32_t k = 0; k < 12; ++k)
    stack.push_back(test::make_dome(c, 0.2f, h1, glm::vec3(1, 0, 0), 16, 64, 1.0f, k));
  const Relief high = compose(stack, {300, 300}, half);
  EXPECT_GT(high.report.height_max, 1.9f * h1);
  EXPECT_LT(high.report.height_max, 2.0f * h1 + 1e-4f);
  ComposeParams bad;
  bad.pile_share = 1.5f;
  EXPECT_THROW(compose(meshes, {300, 300}, bad), InputError);
}

TEST(Compose, LiftRadiusRestsAStrokeOnTheMeanOfTheGroovesBeneath) {
  // A small dome on a big one's crest. There the field is nearly flat, so a disc of 6 px lifts it as the
  // point does; and the mean of a dome (concave) over a disc lies below its centre value.
  const glm::vec2 c(0.5f, 0.5f);
  const float h1 = 0.01f;
  const std::vector<StrokeMesh> meshes = {
      test::make_dome(c, 0.05f, 0.004f, glm::vec3(0, 0, 1), 8, 32, 1.0f, 1),
      test::make_dome(c, 0.3f, h1, glm::vec3(1, 0, 0), 16, 64, 5.0f, 0)};
  ComposeParams disc;
  disc.lift_radius = 0.02f;  // 6 px at 300
  const Relief point = compose(meshes, {300, 300}), wide = compose(meshes, {300, 300}, disc);
  EXPECT_NEAR(wide.height(150, 150), point.height(150, 150), 0.01f * point.height(150, 150));
  EXPECT_LT(wide.meshes[1].positions[0].z, point.meshes[1].positions[0].z + 1e-7f);
  disc.lift_radius = -1.0f;
  EXPECT_THROW(compose(meshes, {300, 300}, disc), InputError);
}

TEST(Compose, PiledNormalsFollowTheSlopeBeneath) {
  // A small flat-topped stroke on the right flank of a big dome: its normals lean right, as the flank does.
  const std::vector<StrokeMesh> meshes = {
      test::make_dome({0.7f, 0.5f}, 0.04f, 1e-4f, glm::vec3(0.5f), 4, 16, 1.0f, 1),
      test::make_dome({0.5f, 0.5f}, 0.35f, 0.1f, glm::vec3(0.5f), 24, 96, 9.0f, 0)};
  const Relief relief = compose(meshes, {256, 256});
  const StrokeMesh& small = relief.meshes[1];
  ASSERT_EQ(relief.order[1], 0u);
  glm::vec3 mean(0.0f);
  for (const glm::vec3& n : small.normals) {
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    mean += n;
  }
  mean /= float(small.normals.size());
  // The flank at x = 0.7 slopes down to the right: z = h·√(1 − r²/R²), slope −h·r/(R²·√(…)) ≈ −0.19.
  EXPECT_NEAR(mean.x / mean.z, 0.19f, 0.05f);
  EXPECT_NEAR(mean.y / mean.z, 0.0f, 0.02f);
}

TEST(Compose, MovingTheMeshesGivesTheSameRelief) {
  std::vector<StrokeMesh> meshes = test::make_random_domes(30, 4);
  const Relief copied = compose(meshes, {100, 100});
  const Relief moved = compose(std::move(meshes), {100, 100});
  EXPECT_EQ(copied.height.pixels, moved.height.pixels);
  ASSERT_EQ(copied.meshes.size(), moved.meshes.size());
  EXPECT_EQ(copied.meshes[5].positions, moved.meshes[5].positions);
  EXPECT_EQ(copied.meshes[5].normals, moved.meshes[5].normals);
}

TEST(Compose, ImpastoPilesUpWithMoreLayers) {
  float previous = 0.0f;
  for (int layers = 1; layers <= 4; ++layers) {
    std::vector<StrokeMesh> meshes;
    for (int k = 0; k < layers; ++k)
      meshes.push_back(test::make_dome({0.5f, 0.5f}, 0.2f - 0.03f * float(k), 0.01f, glm::vec3(0.5f), 12, 48,
                                       float(10 - k), uint32_t(k)));
    const Relief relief = compose(meshes, {128, 128});
    EXPECT_GT(relief.report.height_max, previous + 0.009f);
    previous = relief.report.height_max;
  }
}

TEST(Compose, ResolutionScalesTheField) {
  const std::vector<StrokeMesh> meshes = test::make_random_domes(10, 2, 0.5f);
  ComposeParams params;
  params.resolution = 64;
  const Relief relief = compose(meshes, {512, 256}, params);
  EXPECT_EQ(relief.height.width, 64);
  EXPECT_EQ(relief.height.height, 32);
  EXPECT_FLOAT_EQ(relief.aspect, 0.5f);
}

TEST(Compose, Deterministic) {
  const std::vector<StrokeMesh> meshes = test::make_random_domes(60, 9);
  const Relief a = compose(meshes, {128, 128}), b = compose(meshes, {128, 128});
  EXPECT_EQ(a.height.pixels, b.height.pixels);
  EXPECT_EQ(a.order, b.order);
}

// A smooth form base: a tilted plane 0.02 + 0.03 x over the whole canvas, sampled at pixel centres.
Image<float> ramp_base(int w, int h) {
  Image<float> base(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) base(i, j) = 0.02f + 0.03f * (float(i) + 0.5f) / float(w);
  return base;
}

TEST(Compose, StrokesStandOnTheFormBase) {
  const std::vector<StrokeMesh> domes = {test::make_dome({0.3f, 0.3f}, 0.1f, 0.02f),
                                         test::make_dome({0.7f, 0.6f}, 0.08f, 0.015f)};
  const Relief bare = compose(domes, {128, 96});
  const Image<float> base = ramp_base(128, 96);
  for (bool pile : {true, false}) {
    ComposeParams params;
    params.pile = pile;
    const Relief on_base = compose(domes, {128, 96}, params, &base);
    ASSERT_EQ(on_base.base.width, 128);
    // Unpainted pixels show the base; painted ones the paint above it, as on the bare canvas.
    for (size_t k = 0; k < base.pixels.size(); ++k) {
      if (!on_base.painted.pixels[k]) {
        EXPECT_FLOAT_EQ(on_base.height.pixels[k], base.pixels[k]);
      } else {
        EXPECT_NEAR(on_base.height.pixels[k] - base.pixels[k], bare.height.pixels[k], 2e-4f);
      }
    }
    EXPECT_NEAR(on_base.report.strokes_max, bare.report.height_max, 2e-4f);
    EXPECT_NEAR(on_base.report.strokes_mean, bare.report.height_mean, 1e-4f);
    EXPECT_FLOAT_EQ(on_base.report.form_max, *std::max_element(base.pixels.begin(), base.pixels.end()));
    EXPECT_GE(on_base.report.height_max, on_base.report.form_max);
    // A lifted vertex tilts with the ramp: the dome's apex normal leans towards −x.
    EXPECT_LT(on_base.meshes[0].normals[0].x, -0.01f);
  }
}

TEST(Compose, BaseAtAnotherResolutionIsResampled) {
  const Image<float> base = ramp_base(64, 48);
  ComposeParams params;
  params.resolution = 128;
  const Relief relief = compose(std::vector<StrokeMesh>{}, {64, 48}, params, &base);
  ASSERT_EQ(relief.base.width, 128);
  ASSERT_EQ(relief.base.height, 96);
  for (int i = 1; i < 127; ++i)
    EXPECT_NEAR(relief.base(i, 50), 0.02f + 0.03f * (float(i) + 0.5f) / 128.0f, 1e-6f);
  const Image<float> bad(8, 8, -1.0f);
  EXPECT_THROW(compose(std::vector<StrokeMesh>{}, {8, 8}, {}, &bad), InputError);
  const Image<float> empty;
  EXPECT_THROW(compose(std::vector<StrokeMesh>{}, {8, 8}, {}, &empty), InputError);
}

TEST(Compose, RejectsBadInput) {
  std::vector<StrokeMesh> meshes = {test::make_dome({0.5f, 0.5f}, 0.1f, 0.01f)};
  EXPECT_THROW(compose(meshes, {0, 10}), InputError);
  meshes[0].triangles.push_back({0, 1, 100000});
  EXPECT_THROW(compose(meshes, {10, 10}), InputError);
  meshes[0].triangles.pop_back();
  meshes[0].colors.pop_back();
  EXPECT_THROW(compose(meshes, {10, 10}), InputError);
}

TEST(Compose, EmptyListGivesBareCanvas) {
  const Relief relief = compose(std::vector<StrokeMesh>{}, {32, 16});
  EXPECT_EQ(relief.report.painted_pixels, 0u);
  EXPECT_EQ(relief.report.height_max, 0.0f);
  EXPECT_EQ(relief.height.height, 16);
}

}  // namespace
}  // namespace relievo
