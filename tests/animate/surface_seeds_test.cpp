// Surface seeds (area-weighted hierarchical Poisson sets on the mesh), the per-frame choice of the shown
// ones and their fades, and the stroke stage's entry point for given seeds.
#include "animate/surface_seeds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "animate/frame_seeds.h"
#include "canvas/render_canvas.h"
#include "core/error.h"
#include "helpers.h"
#include "strokes/make_strokes.h"

namespace relievo {
namespace {

using test::make_sphere;
using test::output_dir;

SurfaceSeedParams sphere_params() {
  SurfaceSeedParams p;
  p.radius_min = 0.03f;
  p.radius_max = 0.09f;
  return p;
}

TEST(SurfaceSeeds, KeepTheirSpacingAlongThePriorityOrder) {
  const Mesh sphere = make_sphere(1.0f, 32, 64, true);
  const SurfaceSeeds seeds = sample_surface_seeds(sphere, sphere_params(), 7);
  ASSERT_GT(seeds.seeds.size(), 500u);
  for (size_t i = 0; i < seeds.seeds.size(); ++i) {
    const SurfaceSeed& p = seeds.seeds[i];
    EXPECT_NEAR(glm::length(p.position), 1.0f, 0.01f);  // on the surface (chords of a fine sphere)
    EXPECT_GT(glm::dot(p.normal, p.position), 0.0f);    // the face normal points out
    if (i > 0) {
      const SurfaceSeed& before = seeds.seeds[i - 1];
      ASSERT_LE(p.spacing / p.radius, before.spacing / before.radius * 1.0001f);  // coarse levels first
    }
    const float level_scale = p.spacing / p.radius;
    for (size_t j = 0; j < i; ++j) {
      const SurfaceSeed& q = seeds.seeds[j];
      const float limit = level_scale * std::min(p.radius, q.radius);
      ASSERT_GE(glm::length(p.position - q.position), limit * 0.9999f) << i << " vs " << j;
    }
  }
}

TEST(SurfaceSeeds, DensityFollowsTheRedChannelAndIsSeeded) {
  const Mesh sphere = make_sphere(1.0f, 32, 64, true);  // red (detail 1) where x >= 0
  const SurfaceSeeds seeds = sample_surface_seeds(sphere, sphere_params(), 7);
  size_t dense = 0, sparse = 0;
  for (const SurfaceSeed& s : seeds.seeds) {
    if (s.position.x > 0.1f) ++dense;
    if (s.position.x < -0.1f) ++sparse;
  }
  // Radii 3× apart: about 9× the seeds per area on the red half.
  EXPECT_GT(double(dense), 5.0 * double(sparse));
  const SurfaceSeeds again = sample_surface_seeds(sphere, sphere_params(), 7);
  ASSERT_EQ(again.seeds.size(), seeds.seeds.size());
  for (size_t i = 0; i < seeds.seeds.size(); ++i) EXPECT_EQ(again.seeds[i].position, seeds.seeds[i].position);
  const SurfaceSeeds other = sample_surface_seeds(sphere, sphere_params(), 8);
  EXPECT_NE(other.seeds.front().position, seeds.seeds.front().position);
}

TEST(SurfaceSeeds, RoundTripThroughTheirFile) {
  const SurfaceSeeds seeds = sample_surface_seeds(make_sphere(), sphere_params(), 3);
  const std::filesystem::path file = output_dir("animate") / "seeds.json";
  write_surface_seeds(file, seeds);
  const SurfaceSeeds read = read_surface_seeds(file);
  ASSERT_EQ(read.seeds.size(), seeds.seeds.size());
  for (size_t i = 0; i < seeds.seeds.size(); ++i) {
    EXPECT_EQ(read.seeds[i].position, seeds.seeds[i].position);
    EXPECT_EQ(read.seeds[i].spacing, seeds.seeds[i].spacing);
    EXPECT_EQ(read.seeds[i].face, seeds.seeds[i].face);
  }
  EXPECT_THROW(sample_surface_seeds(Mesh{}, sphere_params()), InputError);
}

TEST(FrameSeeds, ShowOnlyTheFrontAndThinWithDistance) {
  const Mesh sphere = make_sphere(1.0f, 32, 64);
  const SurfaceSeeds seeds = sample_surface_seeds(sphere, sphere_params(), 5);
  Orbit orbit;
  orbit.framing.width = orbit.framing.height = 256;
  const Camera camera = orbit_camera(bounding_sphere(sphere), orbit, 0);
  CanvasParams canvas_params;
  canvas_params.camera = camera;
  const CanvasResult canvas = render_canvas(sphere, canvas_params);
  SamplerParams sampler;
  const FrameSeeds near = select_frame_seeds(seeds, camera, canvas.canvas, sampler);
  ASSERT_FALSE(near.ids.empty());
  for (uint32_t id : near.visible) EXPECT_GT(glm::dot(seeds.seeds[id].position, camera.eye), 0.0f);
  EXPECT_LT(near.visible.size(), seeds.seeds.size() * 6 / 10);  // about half the sphere faces the camera
  EXPECT_TRUE(std::is_sorted(near.ids.begin(), near.ids.end()));
  // Larger sampler radii (the same surface seen smaller): a subset of the seeds, never new ones.
  sampler.r_min *= 2.0f;
  sampler.r_max *= 2.0f;
  const FrameSeeds far = select_frame_seeds(seeds, camera, canvas.canvas, sampler);
  EXPECT_LT(far.ids.size(), near.ids.size() * 9 / 10);
  EXPECT_TRUE(std::includes(near.ids.begin(), near.ids.end(), far.ids.begin(), far.ids.end()));
}

TEST(FrameSeeds, FadeInAndOutOverTheFadeFrames) {
  // Seed 1 is shown in frames 2..8 of 12; seed 0 in every frame.
  std::vector<std::vector<uint32_t>> shown(12, std::vector<uint32_t>{0});
  for (int k = 2; k <= 8; ++k) shown[size_t(k)] = {0, 1};
  const std::vector<float> expected = {0.25f, 0.5f, 0.75f, 1.0f, 0.75f, 0.5f, 0.25f};
  for (int k = 2; k <= 8; ++k) {
    const std::vector<float> fades = seed_fades(shown, k, 4);
    ASSERT_EQ(fades.size(), 2u);
    EXPECT_FLOAT_EQ(fades[0], 1.0f);  // runs reaching the orbit's ends count as shown beyond them
    EXPECT_FLOAT_EQ(fades[1], expected[size_t(k - 2)]) << k;
  }
  EXPECT_FLOAT_EQ(seed_fades(shown, 4, 1)[1], 1.0f);
}

TEST(StrokesFromSeeds, KeysFollowTheIdsAndScalesShrinkTheFootprint) {
  const Mesh sphere = make_sphere(1.0f, 32, 64);
  CanvasParams canvas_params;
  canvas_params.width = 128;
  const Canvas canvas = render_canvas(sphere, canvas_params).canvas;
  KeyedSeeds a;
  a.seeds = {{{64.0f, 64.0f}, 4.0f, 0.5f}, {{40.0f, 60.0f}, 4.0f, 0.5f}};
  a.ids = {17, 42};
  a.scales = {1.0f, 1.0f};
  KeyedSeeds b = a;  // the same seeds in another frame, the second fading
  b.seeds = {a.seeds[1], a.seeds[0]};
  b.ids = {42, 17};
  b.scales = {0.5f, 1.0f};
  const StrokeSet sa = strokes_from_seeds(canvas, a), sb = strokes_from_seeds(canvas, b);
  EXPECT_EQ(sa.ids, a.ids);
  EXPECT_EQ(sa.strokes[0].key, sb.strokes[1].key);
  EXPECT_EQ(sa.strokes[1].key, sb.strokes[0].key);
  EXPECT_NE(sa.strokes[0].key, sa.strokes[1].key);
  EXPECT_FLOAT_EQ(sb.strokes[0].size, 0.5f * sa.strokes[1].size);
  b.scales[0] = 0.0f;
  EXPECT_THROW(strokes_from_seeds(canvas, b), InputError);
}

}  // namespace
}  // namespace relievo
