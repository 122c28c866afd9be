#include "relief/bristles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "compose/compose.h"
#include "compose/relief_anisotropy.h"
#include "core/error.h"
#include "relief/build_meshes.h"
#include "relief/style.h"

namespace relievo {
namespace {

constexpr int kWidth = 1024, kHeight = 512;

// One straight horizontal stroke, 200 px long and 40 px wide (or `size` / 5 wide), in the middle of the canvas.
Relief straight_stroke(const BrushMarks& marks, float height_ratio = 0.0f, float size = 200.0f,
                       uint32_t key = 12345u) {
  Stroke s;
  s.position = {512.0f, 256.0f};
  s.direction = {1.0f, 0.0f};
  s.size = size;
  s.length = 0.8f;
  s.width = 0.2f;
  s.color = {0.6f, 0.4f, 0.3f};
  s.key = key;
  Group g;
  g.strokes = {0};
  g.mean_color = s.color;
  ReliefParams params;
  params.marks = marks;
  params.inflate.height_ratio = height_ratio;
  const MeshingResult meshed = build_stroke_meshes({s}, {g}, kWidth, kHeight, params);
  EXPECT_EQ(meshed.meshes.size(), 1u);
  return compose(meshed.meshes, {kWidth, kHeight});
}

// The height across the stroke (rows 256 − half … 256 + half) averaged over columns [x0, x1).
std::vector<double> cross_section(const Relief& relief, int x0, int x1, int half = 18) {
  std::vector<double> profile;
  for (int y = 256 - half; y <= 256 + half; ++y) {
    double sum = 0.0;
    for (int x = x0; x < x1; ++x) sum += relief.height(x, y);
    profile.push_back(sum / double(x1 - x0));
  }
  return profile;
}

TEST(Bristles, CrossSectionPeaksAtTheBristleSpacing) {
  BrushMarks marks = brush_marks(Style::oil);
  marks.bristle_spacing = 0.006f;  // 6.1 px at 1024
  // 120 px wide, 480 px long, from x = 272 to 752; its body (before the tail dries) is the middle.
  const Relief smooth = straight_stroke(BrushMarks{}, 0.0f, 600.0f);
  const std::vector<double> dome = cross_section(smooth, 400, 600, 50);
  // The power spectrum over periods of 2 … 18 px, averaged over four strokes (bristle layouts).
  std::vector<double> power(321, 0.0);
  for (const uint32_t key : {1u, 2u, 3u, 4u}) {
    const std::vector<double> profile = cross_section(straight_stroke(marks, 0.0f, 600.0f, key), 400, 600, 50);
    // The marks multiply the dome: divide it out, centre, and taper the ends (Hann window).
    std::vector<double> fine(profile.size());
    double mean = 0.0;
    for (size_t i = 0; i < profile.size(); ++i) mean += fine[i] = profile[i] / std::max(dome[i], 1e-12);
    mean /= double(profile.size());
    for (size_t i = 0; i < fine.size(); ++i)
      fine[i] = (fine[i] - mean) * (0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(i) / double(fine.size() - 1)));
    for (size_t p = 0; p < power.size(); ++p) {
      const double period = 2.0 + 0.05 * double(p);
      double re = 0.0, im = 0.0;
      for (size_t i = 0; i < fine.size(); ++i) {
        const double phase = 2.0 * std::numbers::pi * double(i) / period;
        re += fine[i] * std::cos(phase), im += fine[i] * std::sin(phase);
      }
      power[p] += re * re + im * im;
    }
  }
  const size_t peak = size_t(std::max_element(power.begin(), power.end()) - power.begin());
  const double best_period = 2.0 + 0.05 * double(peak);
  EXPECT_NEAR(best_period / kWidth, marks.bristle_spacing, 0.15 * marks.bristle_spacing) << best_period;
}

TEST(Bristles, RidgesRunAlongTheStroke) {
  const Relief marked = straight_stroke(brush_marks(Style::oil));
  const Relief smooth = straight_stroke(BrushMarks{});
  const ReliefAnisotropy a = relief_anisotropy(marked.height, marked.direction, marked.painted);
  const ReliefAnisotropy b = relief_anisotropy(smooth.height, smooth.direction, smooth.painted);
  ASSERT_GT(a.pixels, 1000u);
  EXPECT_GT(a.ratio(), 3.0);
  EXPECT_GT(a.across, 4.0 * b.across);
  // The direction layer holds the stroke's heading.
  const glm::vec2 d = marked.direction(512, 256);
  EXPECT_NEAR(std::abs(d.x), 1.0f, 1e-3f);
}

TEST(Bristles, MorePaintAtTheStartThanAtTheTail) {
  BrushMarks marks = brush_marks(Style::oil);
  const Relief relief = straight_stroke(marks);
  const double left = cross_section(relief, 450, 470)[18], right = cross_section(relief, 554, 574)[18];
  // The key picks which end starts; either way the two ends differ clearly.
  EXPECT_GT(std::max(left, right), 1.3 * std::min(left, right));
}

TEST(Bristles, MarksMoveThePaintRatherThanAddingIt) {
  const Relief marked = straight_stroke(brush_marks(Style::oil));
  const Relief smooth = straight_stroke(BrushMarks{});
  EXPECT_NEAR(marked.report.height_mean, smooth.report.height_mean, 0.15 * smooth.report.height_mean);
}

TEST(Bristles, KnifeLeavesAFlatTopWithRidgesAtTheEdges) {
  const Relief relief = straight_stroke(brush_marks(Style::knife));
  const std::vector<double> profile = cross_section(relief, 480, 545);
  const double centre = profile[18];
  double edge = 0.0;
  for (size_t i = 0; i < 8; ++i) edge = std::max(edge, profile[i]);
  for (size_t i = profile.size() - 8; i < profile.size(); ++i) edge = std::max(edge, profile[i]);
  EXPECT_GT(edge, 1.2 * centre);
  // Flat: the middle third varies little.
  double lo = 1e9, hi = 0.0;
  for (size_t i = 13; i < 24; ++i) lo = std::min(lo, profile[i]), hi = std::max(hi, profile[i]);
  EXPECT_LT(hi - lo, 0.2 * centre);
}

TEST(Bristles, ProfileIsSeededAndBounded) {
  const BrushMarks marks = brush_marks(Style::oil);
  for (float x = -0.02f; x <= 0.02f; x += 0.0007f) {
    const float a = bristle_profile(marks, 7u, x, 0.3f);
    EXPECT_GE(a, 0.0f);
    EXPECT_LE(a, 1.0f);
    EXPECT_EQ(a, bristle_profile(marks, 7u, x, 0.3f));
  }
  BrushMarks bad = marks;
  bad.ridge_depth = 2.0f;
  EXPECT_THROW(validate_brush_marks(bad), InputError);
}

}  // namespace
}  // namespace relievo
