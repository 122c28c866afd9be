#include "form/form_agreement.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "form/form_base.h"
#include "form/form_shapes.h"

namespace relievo {
namespace {

test::DepthScene hemisphere_scene(int w) {
  test::DepthScene scene(w, w);
  test::add_hemisphere(&scene, 0.5f * float(w), 0.5f * float(w), 0.4f * float(w), 4.0f, 1.0f / float(w));
  return scene;
}

TEST(FormAgreement, ScoresTheFormOfAHemisphereNearOneAndItsInverseNearMinusOne) {
  const test::DepthScene scene = hemisphere_scene(192);
  const Image<float> height = form_base(scene.depth, scene.object_id).height;
  const Agreement agreement = form_agreement(height, scene.depth, scene.object_id);
  EXPECT_GT(agreement.gradient_cosine, 0.99);
  EXPECT_GT(agreement.spearman, 0.99);
  EXPECT_GT(agreement.gradient_pixels, 0u);
  EXPECT_GT(agreement.covered_pixels, agreement.gradient_pixels);  // the rim pixels are left out

  Image<float> inverted = height;
  for (float& h : inverted.pixels) h = -h;
  const Agreement inverse = form_agreement(inverted, scene.depth, scene.object_id);
  EXPECT_LT(inverse.gradient_cosine, -0.99);
  EXPECT_LT(inverse.spearman, -0.99);
}

TEST(FormAgreement, AnUnrelatedSlopeScoresNearZero) {
  // A ramp across a hemisphere agrees with half of it and disagrees with the other half.
  const test::DepthScene scene = hemisphere_scene(128);
  Image<float> ramp(128, 128, 0.0f);
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 128; ++i) ramp(i, j) = float(i);
  const Agreement agreement = form_agreement(ramp, scene.depth, scene.object_id);
  EXPECT_LT(std::abs(agreement.gradient_cosine), 0.05);
  EXPECT_LT(std::abs(agreement.spearman), 0.05);
}

TEST(FormAgreement, LeavesOutPixelsAtOcclusionSteps) {
  // Two flat-topped tilted planes meeting in a step: pixels next to the step take no part in the cosine.
  test::DepthScene scene(20, 10);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 20; ++i) scene.set(i, j, (i < 10 ? 5.0f : 8.0f) - 0.01f * float(j), 0);
  Image<float> height(20, 10, 0.0f);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 20; ++i) height(i, j) = float(j);
  AgreementParams params;
  params.blur_sigma = 0.0f;
  const Agreement agreement = form_agreement(height, scene.depth, scene.object_id, params);
  // Interior pixels: columns 1..18 without 9 and 10, rows 1..8.
  EXPECT_EQ(agreement.gradient_pixels, size_t(16 * 8));
  EXPECT_NEAR(agreement.gradient_cosine, 1.0, 1e-9);
}

TEST(FormAgreement, RejectsBadInput) {
  const test::DepthScene scene = hemisphere_scene(16);
  EXPECT_THROW(form_agreement(Image<float>(15, 16), scene.depth, scene.object_id), InputError);
  test::DepthScene broken = scene;
  broken.depth(8, 8) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(form_agreement(Image<float>(16, 16), broken.depth, broken.object_id), InputError);
  AgreementParams params;
  params.blur_sigma = -1.0f;
  EXPECT_THROW(form_agreement(Image<float>(16, 16), scene.depth, scene.object_id, params), InputError);
  params = {};
  params.step_threshold = 0.0f;
  EXPECT_THROW(form_agreement(Image<float>(16, 16), scene.depth, scene.object_id, params), InputError);
}

}  // namespace
}  // namespace relievo
