// An orbit of Spot, 12 frames 2° apart at 384²: strokes keep their ids while their seeds stay visible,
// move with the projected surface, and consecutive frames change little more than the same paint glued to
// the surface would, far less than frames of independent `generate` runs at the same cameras.
#include "animate/animate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "mesh/load.h"
#include "pipeline/pipeline.h"

namespace relievo {
namespace {

constexpr int kFrames = 12;

AnimateParams orbit_params() {
  AnimateParams params;
  params.job = style_preset(Style::oil);
  params.job.canvas.width = 384;
  resolve_lengths(&params.job);
  params.orbit.yaw_start = 20.0f;
  params.orbit.yaw_end = 20.0f + 2.0f * float(kFrames - 1);
  params.orbit.frames = kFrames;
  params.orbit.framing = params.job.canvas.framing;
  return params;
}

double mean_absolute_difference(const Image<Rgb8>& a, const Image<Rgb8>& b) {
  double sum = 0.0;
  for (size_t k = 0; k < a.pixels.size(); ++k)
    for (int c = 0; c < 3; ++c) sum += std::abs(int(a.pixels[k][c]) - int(b.pixels[k][c]));
  return sum / double(3 * a.pixels.size());
}

double mean_consecutive_difference(const std::vector<Image<Rgb8>>& frames) {
  double sum = 0.0;
  for (size_t k = 1; k < frames.size(); ++k) sum += mean_absolute_difference(frames[k - 1], frames[k]);
  return sum / double(frames.size() - 1);
}

// Frame a carried along by the surface's motion into camera b: each pixel of b the model covers is
// carried back to the surface through b's canvas depth, projected into a and sampled there (bilinear, so
// the warp's sub-pixel position counts). Pixels that land outside a or on surface a hides are marked
// invalid and keep b's value. What a viewer would see if frame a's paint were glued to the surface.
struct Warped {
  Image<Rgb8> image;
  Image<uint8_t> valid;  ///< 1 where the pixel came from a
};

Warped warp_to(const Image<Rgb8>& a, const Camera& camera_a, const Canvas& canvas_a, const Image<Rgb8>& b,
               const Camera& camera_b, const Canvas& canvas_b) {
  Warped out{b, Image<uint8_t>(b.width, b.height, 0)};
  const glm::mat4 to_world = glm::inverse(camera_b.view());
  const float tan_half = std::tan(0.5f * glm::radians(camera_b.fov_y_degrees));
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x) {
      if (!canvas_b.covered(x, y)) continue;
      const float depth = canvas_b.depth(x, y);
      const float nx = (float(x) + 0.5f) / float(b.width) * 2.0f - 1.0f;
      const float ny = 1.0f - (float(y) + 0.5f) / float(b.height) * 2.0f;
      const glm::vec4 view(nx * tan_half * camera_b.aspect() * depth, ny * tan_half * depth, -depth, 1.0f);
      const glm::vec3 p = camera_a.project(glm::vec3(to_world * view));
      const int u = int(p.x), v = int(p.y);
      if (!(p.x >= 0.0f && p.y >= 0.0f && u < a.width && v < a.height) || !canvas_a.covered(u, v)) continue;
      if (std::abs(canvas_a.depth(u, v) - p.z) > 0.02f * p.z) continue;
      const float fx = std::clamp(p.x - 0.5f, 0.0f, float(a.width - 1)),
                  fy = std::clamp(p.y - 0.5f, 0.0f, float(a.height - 1));
      const int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, a.width - 1),
                y1 = std::min(y0 + 1, a.height - 1);
      const float tx = fx - float(x0), ty = fy - float(y0);
      for (int c = 0; c < 3; ++c) {
        const float top = (1 - tx) * float(a(x0, y0)[c]) + tx * float(a(x1, y0)[c]);
        const float bottom = (1 - tx) * float(a(x0, y1)[c]) + tx * float(a(x1, y1)[c]);
        out.image(x, y)[c] = uint8_t(std::clamp(std::lround((1 - ty) * top + ty * bottom), 0l, 255l));
      }
      out.valid(x, y) = 1;
    }
  return out;
}

// The mean absolute difference between frame b and frame a warped by the surface's motion, over the
// pixels the warp reaches: the change a viewer sees on the surface itself, beyond its motion.
double motion_compensated_difference(const Image<Rgb8>& a, const Camera& camera_a, const Canvas& canvas_a,
                                     const Image<Rgb8>& b, const Camera& camera_b, const Canvas& canvas_b) {
  const Warped warped = warp_to(a, camera_a, canvas_a, b, camera_b, canvas_b);
  double sum = 0.0;
  size_t count = 0;
  for (size_t k = 0; k < b.pixels.size(); ++k) {
    if (!warped.valid.pixels[k]) continue;
    for (int c = 0; c < 3; ++c) sum += std::abs(int(warped.image.pixels[k][c]) - int(b.pixels[k][c]));
    count += 3;
  }
  return count ? sum / double(count) : 0.0;
}

class SpotOrbit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new Mesh(load_mesh(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models/spot.ply").mesh);
    const AnimateParams params = orbit_params();
    seeds_ = new SurfaceSeeds(orbit_surface_seeds(*model_, params));
    frames_ = new std::vector<AnimationFrame>(kFrames);
    std::vector<int> all(kFrames);
    for (int k = 0; k < kFrames; ++k) all[size_t(k)] = k;
    render_orbit_frames(*model_, *seeds_, params, all,
                        [](AnimationFrame& frame) { (*frames_)[size_t(frame.index)] = std::move(frame); });
  }
  static void TearDownTestSuite() {
    delete frames_;
    delete seeds_;
    delete model_;
  }
  static Mesh* model_;
  static SurfaceSeeds* seeds_;
  static std::vector<AnimationFrame>* frames_;
};
Mesh* SpotOrbit::model_ = nullptr;
SurfaceSeeds* SpotOrbit::seeds_ = nullptr;
std::vector<AnimationFrame>* SpotOrbit::frames_ = nullptr;

TEST_F(SpotOrbit, StrokesKeepTheirIdsWhileVisible) {
  size_t both = 0, kept = 0;
  for (int k = 0; k + 1 < kFrames; ++k) {
    const AnimationFrame &a = (*frames_)[size_t(k)], &b = (*frames_)[size_t(k + 1)];
    for (uint32_t id : a.shown.ids) {
      if (!std::binary_search(b.shown.visible.begin(), b.shown.visible.end(), id)) continue;
      ++both;
      kept += std::binary_search(b.shown.ids.begin(), b.shown.ids.end(), id);
    }
  }
  ASSERT_GT(both, 5000u);
  const double share = double(kept) / double(both);
  std::printf("strokes visible in consecutive frames that keep their id: %.4f of %zu\n", share, both);
  EXPECT_GE(share, 0.9);
}

TEST_F(SpotOrbit, StrokesFollowTheProjectedSurface) {
  std::vector<double> errors;
  for (int k = 0; k + 1 < kFrames; ++k) {
    const AnimationFrame &a = (*frames_)[size_t(k)], &b = (*frames_)[size_t(k + 1)];
    ASSERT_EQ(a.stroke_positions.size(), a.shown.ids.size());
    std::map<uint32_t, glm::vec2> in_b;
    for (size_t i = 0; i < b.shown.ids.size(); ++i) in_b[b.shown.ids[i]] = b.stroke_positions[i];
    for (size_t i = 0; i < a.shown.ids.size(); ++i) {
      const auto found = in_b.find(a.shown.ids[i]);
      if (found == in_b.end()) continue;
      const glm::vec3 surface = seeds_->seeds[a.shown.ids[i]].position;
      const glm::vec3 pa = a.camera.project(surface), pb = b.camera.project(surface);
      const glm::vec2 expected = glm::vec2(pb) - glm::vec2(pa);
      const glm::vec2 moved = found->second - a.stroke_positions[i];
      errors.push_back(glm::length(moved - expected));
    }
  }
  ASSERT_GT(errors.size(), 5000u);
  std::nth_element(errors.begin(), errors.begin() + long(errors.size() / 2), errors.end());
  const double median = errors[errors.size() / 2];
  std::printf("median screen motion error: %.4f px over %zu strokes\n", median, errors.size());
  EXPECT_LE(median, 0.5);
}

// The consecutive difference of the previews against two references at the same cameras: independent
// `generate` runs (strokes re-sampled every frame: the flicker to remove) and the floor no animation
// whose paint stays on the surface can go below, frame k's own preview glued to the surface and carried
// into frame k+1's camera (only b's newly uncovered pixels differ from a warp). At 2° steps at 384² the
// oil paint's bristle ridges (about 2 px apart) move 2–6 px a frame, so even the glued paint differs from
// frame to frame by about 0.8 of the independent runs; the strokes must take most of the rest away.
TEST_F(SpotOrbit, FlickersLittleMoreThanPaintGluedToTheSurface) {
  std::vector<Image<Rgb8>> animated, independent;
  std::vector<Canvas> canvases;
  const AnimateParams params = orbit_params();
  for (const AnimationFrame& frame : *frames_) {
    animated.push_back(frame.preview);
    GenerateParams job = params.job;
    job.canvas.camera = frame.camera;
    const PipelineResult run = run_pipeline(*model_, job, {.keep_canvas = true});
    independent.push_back(relit_preview(run.maps, job));
    canvases.push_back(run.canvas.canvas);
    ASSERT_EQ(independent.back().width, frame.preview.width);
  }
  double glued = 0.0;
  for (int k = 0; k + 1 < kFrames; ++k) {
    const AnimationFrame &a = (*frames_)[size_t(k)], &b = (*frames_)[size_t(k + 1)];
    glued += mean_absolute_difference(
        a.preview, warp_to(a.preview, a.camera, canvases[size_t(k)], b.preview, b.camera, canvases[size_t(k + 1)])
                       .image);
  }
  glued /= double(kFrames - 1);
  const double ours = mean_consecutive_difference(animated);
  const double theirs = mean_consecutive_difference(independent);
  std::printf("mean |consecutive difference|: animate %.3f, independent generate %.3f (ratio %.3f), "
              "glued to the surface %.3f (ratio %.3f)\n",
              ours, theirs, ours / theirs, glued, glued / theirs);
  EXPECT_GT(glued, 0.0);  // the camera moves
  EXPECT_LT(glued, theirs);
  // Of the change beyond the surface's motion (independent − glued), the strokes keep at least half away.
  EXPECT_LE(ours - glued, 0.5 * (theirs - glued));
}

TEST_F(SpotOrbit, TheSurfaceChangesLittleBeyondItsMotion) {
  const AnimateParams params = orbit_params();
  std::vector<Image<Rgb8>> independent;
  std::vector<Canvas> canvases;
  for (const AnimationFrame& frame : *frames_) {
    GenerateParams job = params.job;
    job.canvas.camera = frame.camera;
    const PipelineResult run = run_pipeline(*model_, job, {.keep_canvas = true});
    independent.push_back(relit_preview(run.maps, job));
    canvases.push_back(run.canvas.canvas);
  }
  double ours = 0.0, theirs = 0.0;
  for (int k = 0; k + 1 < kFrames; ++k) {
    const AnimationFrame &a = (*frames_)[size_t(k)], &b = (*frames_)[size_t(k + 1)];
    ours += motion_compensated_difference(a.preview, a.camera, canvases[size_t(k)], b.preview, b.camera,
                                          canvases[size_t(k + 1)]);
    theirs += motion_compensated_difference(independent[size_t(k)], a.camera, canvases[size_t(k)],
                                            independent[size_t(k + 1)], b.camera, canvases[size_t(k + 1)]);
  }
  std::printf("motion-compensated difference: animate %.3f, independent generate %.3f (ratio %.3f)\n",
              ours / (kFrames - 1), theirs / (kFrames - 1), ours / theirs);
  // 0.70 measured: strokes are re-shaped from each frame's canvas and re-rasterised, which still moves
  // their pixel-scale ridges by fractions of a pixel.
  EXPECT_LE(ours, 0.8 * theirs);
}

TEST_F(SpotOrbit, AFrameAloneIsTheFrameOfTheOrbit) {
  AnimateParams params = orbit_params();
  params.workers = 1;
  AnimationFrame alone;
  render_orbit_frames(*model_, *seeds_, params, {5},
                      [&](AnimationFrame& frame) { alone = std::move(frame); });
  EXPECT_EQ(alone.shown.ids, (*frames_)[5].shown.ids);
  EXPECT_EQ(alone.preview.pixels, (*frames_)[5].preview.pixels);
  EXPECT_THROW(render_orbit_frames(*model_, *seeds_, params, {kFrames}, [](AnimationFrame&) {}), InputError);
}

}  // namespace
}  // namespace relievo
