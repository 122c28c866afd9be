#include "form/form_base.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "form/form_agreement.h"
#include "form/form_shapes.h"
#include "helpers.h"

namespace relievo {
namespace {

float max_of(const Image<float>& image) {
  return *std::max_element(image.pixels.begin(), image.pixels.end());
}

// A hemisphere seen straight on, filling most of a w×w canvas.
struct Hemisphere {
  test::DepthScene scene;
  float centre, radius;
  explicit Hemisphere(int w) : scene(w, w), centre(0.5f * float(w)), radius(0.4f * float(w)) {
    test::add_hemisphere(&scene, centre, centre, radius, 4.0f, 1.0f / float(w));
  }
  float nearness(int i, int j) const {
    return test::sphere_height(test::pixel_distance(i, j, centre, centre), radius);
  }
  // Mean nearness (pixels above the equator) of the covered pixels that touch the background: the level
  // at which the relief's rim meets the background.
  float rim_level() const {
    double sum = 0.0;
    int count = 0;
    const Image<int32_t>& id = scene.object_id;
    for (int j = 1; j + 1 < id.height; ++j)
      for (int i = 1; i + 1 < id.width; ++i)
        if (id(i, j) >= 0 && (id(i - 1, j) < 0 || id(i + 1, j) < 0 || id(i, j - 1) < 0 || id(i, j + 1) < 0)) {
          sum += nearness(i, j);
          ++count;
        }
    return float(sum / count);
  }
};

// Whether the heights along the row and the column through (c, c) never fall from the rim to the centre.
bool monotone_towards_centre(const Image<float>& h, int c, float slack) {
  for (int step : {-1, 1})
    for (int k = c + step; k >= 0 && k < h.width; k += step) {
      if (h(k, c) > h(k - step, c) + slack) return false;
      if (h(c, k) > h(c, k - step) + slack) return false;
    }
  return true;
}

TEST(FormBase, HemisphereIsMonotoneAndProportionalToItsNearnessAboveTheRim) {
  const Hemisphere hemisphere(512);
  FormParams params;
  params.compression = 0.0f;
  const FormResult result = form_base(hemisphere.scene.depth, hemisphere.scene.object_id, params);
  EXPECT_TRUE(result.report.converged);
  EXPECT_FLOAT_EQ(result.report.max_height, params.depth);
  EXPECT_FLOAT_EQ(max_of(result.height), params.depth);
  EXPECT_TRUE(monotone_towards_centre(result.height, 256, 1e-6f * params.depth));

  // The relief's rim sits at 0 where the outermost pixels meet the background, so the form must be the
  // nearness above that level, scaled: h / h_max = (n − n_rim) / (n_max − n_rim). The rim pixels
  // themselves scatter around n_rim (they sample the steep edge at different distances), which shows
  // within a couple of pixels of the outline only.
  const float rim = hemisphere.rim_level();
  const float top = hemisphere.nearness(256, 256) - rim;
  float error = 0.0f;
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 512; ++i) {
      if (test::pixel_distance(i, j, hemisphere.centre, hemisphere.centre) > hemisphere.radius - 3.0f)
        continue;
      const float expected = (hemisphere.nearness(i, j) - rim) / top;
      error = std::max(error, std::abs(result.height(i, j) / params.depth - expected));
    }
  EXPECT_LT(error, 0.02f);
  RecordProperty("max_relative_error", std::to_string(error));
}

TEST(FormBase, CompressedHemisphereStaysMonotoneAndFlattensItsRim) {
  const Hemisphere hemisphere(256);
  FormParams plain, compressed;
  plain.compression = 0.0f;
  compressed.compression = 1.0f;
  const FormResult a = form_base(hemisphere.scene.depth, hemisphere.scene.object_id, plain);
  const FormResult b = form_base(hemisphere.scene.depth, hemisphere.scene.object_id, compressed);
  EXPECT_TRUE(monotone_towards_centre(b.height, 128, 1e-6f * compressed.depth));
  // Steep slopes lose more than gentle ones: the steepest rim slope over the slope halfway to the centre
  // falls.
  const auto slope_ratio = [](const Image<float>& h) {
    const int rim = 128 - int(0.4f * 256.0f) + 1;
    return (h(rim + 1, 128) - h(rim, 128)) / (h(78, 128) - h(77, 128));
  };
  EXPECT_LT(slope_ratio(b.height), 0.8f * slope_ratio(a.height));
}

// A wall at depth 4 with a hemisphere bump and a box standing in front of it (object `box_id`, at depth
// `box_depth`), seen straight on.
test::DepthScene box_in_front_of_wall(int32_t box_id, float box_depth) {
  test::DepthScene scene(256, 256);
  test::add_rectangle(&scene, 16, 16, 240, 240, 4.0f, 0);
  test::add_hemisphere(&scene, 80.0f, 128.0f, 50.0f, 4.0f, 1.0f / 256.0f, 0);
  test::add_rectangle(&scene, 150, 80, 220, 176, box_depth, box_id);
  return scene;
}

TEST(FormBase, BoxInFrontOfAWallMeetsItWithoutACliffAndStaysFlat) {
  // Cut by an object change and a depth step (8 %), by the depth step alone, by the object change alone
  // (a 2.6 % jump, below the step threshold).
  for (const auto& [box_id, box_depth] : {std::pair{1, 3.7f}, {0, 3.7f}, {1, 3.9f}}) {
    SCOPED_TRACE(::testing::Message() << "box id " << box_id << ", depth " << box_depth);
    const test::DepthScene scene = box_in_front_of_wall(box_id, box_depth);
    FormParams params;
    params.compression = 0.0f;
    const FormResult result = form_base(scene.depth, scene.object_id, params);
    const Image<float>& h = result.height;
    EXPECT_GT(result.report.step_edges, 0u);
    EXPECT_NEAR(h(80, 128), params.depth, 0.01f * params.depth);  // the bump is the highest point

    // Kept as a step, the box would stand 4 − box_depth units above the wall: in form units that times the
    // scale that maps the bump's 50/256 units of nearness to its height.
    const float cliff = (4.0f - box_depth) * h(80, 128) / (50.0f / 256.0f);
    float across_edge = 0.0f, top_min = std::numeric_limits<float>::infinity(), top_max = 0.0f;
    for (int j = 80; j < 176; ++j) {
      across_edge = std::max({across_edge, std::abs(h(150, j) - h(149, j)), std::abs(h(219, j) - h(220, j))});
      for (int i = 150; i < 220; ++i) {
        top_min = std::min(top_min, h(i, j));
        top_max = std::max(top_max, h(i, j));
      }
    }
    for (int i = 150; i < 220; ++i)
      across_edge = std::max({across_edge, std::abs(h(i, 80) - h(i, 79)), std::abs(h(i, 175) - h(i, 176))});
    EXPECT_LT(across_edge, 0.01f * cliff);
    EXPECT_LT(top_max - top_min, 0.01f * params.depth);
    RecordProperty("across_edge_over_cliff", std::to_string(across_edge / cliff));
    RecordProperty("box_top_range_over_depth", std::to_string((top_max - top_min) / params.depth));
  }
}

TEST(FormBase, IsZeroOutsideTheCoveredRegionAndNonNegativeInside) {
  test::DepthScene scene = test::sphere_and_box(256, 256);
  // A ring-shaped object with a hole of background in the middle: half a torus, tube radius 10 px.
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i) {
      const float rho = test::pixel_distance(i, j, 40.0f, 40.0f);
      if (rho < 30.0f && rho > 10.0f)
        scene.set(i, j, 3.5f - test::sphere_height(rho - 20.0f, 10.0f) / 256.0f, 2);
    }
  const FormResult result = form_base(scene.depth, scene.object_id);
  EXPECT_TRUE(result.report.converged);
  EXPECT_FLOAT_EQ(max_of(result.height), FormParams{}.depth);
  size_t ring = 0, positive = 0;  // the wall and the box are flat and sit at 0; the ring rises
  for (size_t p = 0; p < result.height.pixels.size(); ++p) {
    if (scene.object_id.pixels[p] < 0) {
      EXPECT_EQ(result.height.pixels[p], 0.0f);
    } else {
      EXPECT_GE(result.height.pixels[p], 0.0f);
      if (scene.object_id.pixels[p] != 2) continue;
      ++ring;
      positive += result.height.pixels[p] > 0.0f;
    }
  }
  EXPECT_GT(positive, ring * 9 / 10);
}

TEST(FormBase, DefaultToleranceIsCloseToAFullyConvergedSolve) {
  const test::DepthScene scene = test::sphere_and_box(256, 256);
  FormParams tight;
  tight.tolerance = 1e-7f;
  tight.max_iterations = 200;
  const FormResult exact = form_base(scene.depth, scene.object_id, tight);
  const FormResult fast = form_base(scene.depth, scene.object_id);
  EXPECT_TRUE(exact.report.converged);
  EXPECT_LT(fast.report.iterations, exact.report.iterations);
  float error = 0.0f;
  for (size_t p = 0; p < fast.height.pixels.size(); ++p)
    error = std::max(error, std::abs(fast.height.pixels[p] - exact.height.pixels[p]));
  EXPECT_LT(error, 5e-4f * tight.depth);
}

TEST(FormBase, ModeNoneAndZeroDepthGiveAFlatBase) {
  const test::DepthScene scene = test::sphere_and_box(64, 64);
  FormParams none;
  none.mode = FormMode::none;
  FormParams flat;
  flat.depth = 0.0f;
  for (const FormParams& params : {none, flat}) {
    const FormResult result = form_base(scene.depth, scene.object_id, params);
    EXPECT_EQ(result.height.width, 64);
    EXPECT_EQ(max_of(result.height), 0.0f);
    EXPECT_EQ(result.report.iterations, 0);
  }
}

TEST(FormBase, RejectsBadInput) {
  const test::DepthScene scene = test::sphere_and_box(32, 32);
  EXPECT_THROW(form_base(scene.depth, Image<int32_t>(32, 31, 0)), InputError);
  EXPECT_THROW(form_base(Image<float>(), Image<int32_t>()), InputError);
  for (const float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 0.0f, -1.0f}) {
    test::DepthScene broken = scene;
    broken.depth(16, 16) = bad;
    ASSERT_GE(broken.object_id(16, 16), 0);
    EXPECT_THROW(form_base(broken.depth, broken.object_id), InputError) << bad;
  }
  // NaN on the background is no concern: it is not part of the model.
  test::DepthScene background_nan = scene;
  background_nan.depth(0, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NO_THROW(form_base(background_nan.depth, background_nan.object_id));

  FormParams params;
  params.depth = -0.1f;
  EXPECT_THROW(form_base(scene.depth, scene.object_id, params), InputError);
  params = {};
  params.compression = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(form_base(scene.depth, scene.object_id, params), InputError);
  params = {};
  params.step_threshold = 0.0f;
  EXPECT_THROW(form_base(scene.depth, scene.object_id, params), InputError);
  params = {};
  params.max_iterations = 0;
  EXPECT_THROW(form_base(scene.depth, scene.object_id, params), InputError);
}

TEST(FormDefaults, GiveEachStyleItsDepth) {
  EXPECT_EQ(form_defaults("clay").depth, 0.12f);
  EXPECT_EQ(form_defaults("bronze").depth, 0.11f);
  EXPECT_EQ(form_defaults("stone").depth, 0.10f);
  for (const char* relief : {"clay", "bronze", "stone"})
    EXPECT_EQ(form_defaults(relief).mode, FormMode::depth);
  EXPECT_EQ(form_defaults("oil").mode, FormMode::none);
  EXPECT_THROW(form_defaults("wood"), UsageError);
}

TEST(FormBase, RenderedSphereAgreesWithItsCanvas) {
  CanvasParams params;
  params.width = 256;
  const CanvasResult rendered = render_canvas(test::make_sphere(1.0f, 48, 96), params);
  const FormResult form = form_base(rendered.canvas);
  EXPECT_TRUE(form.report.converged);
  const Agreement agreement = form_agreement(form.height, rendered.canvas.depth, rendered.canvas.object_id);
  EXPECT_GT(agreement.gradient_cosine, 0.9);
  EXPECT_GT(agreement.spearman, 0.9);
  for (size_t p = 0; p < form.height.pixels.size(); ++p) {
    if (!rendered.canvas.covered(int(p % 256), int(p / 256))) {
      EXPECT_EQ(form.height.pixels[p], 0.0f);
    }
  }
}

}  // namespace
}  // namespace relievo

namespace relievo {
namespace {

TEST(FormBase, ReducedSolveGridKeepsTheFormOfTheFullOne) {
  const Hemisphere hemisphere(512);
  FormParams full, reduced;
  full.compression = reduced.compression = 0.0f;
  reduced.max_solve_width = 256;  // 2×2 blocks
  const FormResult a = form_base(hemisphere.scene.depth, hemisphere.scene.object_id, full);
  const FormResult b = form_base(hemisphere.scene.depth, hemisphere.scene.object_id, reduced);
  EXPECT_EQ(a.report.solve_factor, 1);
  EXPECT_EQ(b.report.solve_factor, 2);
  EXPECT_FLOAT_EQ(max_of(b.height), reduced.depth);
  EXPECT_TRUE(monotone_towards_centre(b.height, 256, 1e-6f * reduced.depth));
  float error = 0.0f;
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 512; ++i) {
      if (hemisphere.scene.object_id(i, j) < 0) {
        EXPECT_EQ(b.height(i, j), 0.0f);
        continue;
      }
      if (test::pixel_distance(i, j, hemisphere.centre, hemisphere.centre) > hemisphere.radius - 8.0f) continue;
      error = std::max(error, std::abs(a.height(i, j) - b.height(i, j)));
    }
  EXPECT_LT(error, 0.02f * full.depth);
  RecordProperty("max_difference_over_depth", std::to_string(error / full.depth));

  // A box in front of a wall still meets it without a cliff, and its top stays flat.
  const test::DepthScene scene = box_in_front_of_wall(1, 3.7f);
  reduced.max_solve_width = 64;
  const FormResult box = form_base(scene.depth, scene.object_id, reduced);
  const Image<float>& h = box.height;
  const float cliff = (4.0f - 3.7f) * h(80, 128) / (50.0f / 256.0f);
  float across_edge = 0.0f, top_min = std::numeric_limits<float>::infinity(), top_max = 0.0f;
  for (int j = 84; j < 172; ++j) {
    across_edge = std::max({across_edge, std::abs(h(150, j) - h(149, j)), std::abs(h(219, j) - h(220, j))});
    for (int i = 154; i < 216; ++i) {
      top_min = std::min(top_min, h(i, j));
      top_max = std::max(top_max, h(i, j));
    }
  }
  EXPECT_LT(across_edge, 0.02f * cliff);
  EXPECT_LT(top_max - top_min, 0.01f * reduced.depth);
}

}  // namespace
}  // namespace relievo
