// Pencil and paper: fractional graphite density has the expected mean, overlaid strokes add their
// densities, pencils run from 9H to 8B, and the paper is seeded.
#include "sketch/pencil.h"
#include "sketch/regions.h"

#include <gtest/gtest.h>

#include <numeric>

#include "core/error.h"

namespace relievo {
namespace {

double total(const Image<float>& image) {
  return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0);
}

// A flat paper (every point catches the same graphite) and a long horizontal stroke at constant pressure.
struct FlatPaper {
  Image<float> paper = Image<float>(400, 40, 1.0f);
  std::vector<std::vector<glm::vec2>> line = {{{20.0f, 20.0f}, {380.0f, 20.0f}}};
  PencilParams pencil{1.5f, 0.5f, 0.0f, 0.0f};
};

TEST(Pencil, FractionalDensityPlacesItsMeanNumberOfPoints) {
  const FlatPaper s;
  size_t whole = 0, fractional = 0;
  deposit_strokes(s.line, {StrokeInk{10, 5.0f, 1.0f}}, s.paper, s.pencil, 3, nullptr, &whole);
  deposit_strokes(s.line, {StrokeInk{10, 5.72f, 1.0f}}, s.paper, s.pencil, 3, nullptr, &fractional);
  const double stamps = double(whole) / 5.0;  // five points surely at every stamp
  EXPECT_EQ(whole % 5, 0u);
  // A sixth point with p = 0.72: mean 5.72 per stamp, within four binomial standard deviations.
  const double sd = std::sqrt(stamps * 0.72 * 0.28);
  EXPECT_NEAR(double(fractional), 5.72 * stamps, 4.0 * sd);
  EXPECT_GT(double(fractional), 5.5 * stamps);
}

TEST(Pencil, OverlaidStrokesAddTheirDensities) {
  const FlatPaper s;
  const StrokeInk a{12, 3.0f, 0.8f}, b{6, 4.5f, 0.6f};
  const Image<float> ga = deposit_strokes(s.line, {a}, s.paper, s.pencil, 5);
  const Image<float> gb = deposit_strokes({s.line[0], s.line[0]}, {a, b}, s.paper, s.pencil, 5);
  // Stroke 1 of the pair uses its own random stream: compare through the sums, pixel by pixel.
  const Image<float> only_b = deposit_strokes({{}, s.line[0]}, {a, b}, s.paper, s.pencil, 5);
  ASSERT_GT(total(ga), 1.0);
  ASSERT_GT(total(only_b), 1.0);
  for (size_t i = 0; i < gb.pixels.size(); ++i)
    EXPECT_NEAR(gb.pixels[i], ga.pixels[i] + only_b.pixels[i], 1e-4f) << i;
}

TEST(Pencil, SofterLeadsHoldMoreGraphiteAndNamesRoundTrip) {
  for (int g = 0; g < kPencilGrades; ++g) EXPECT_EQ(pencil_grade(pencil_name(g)).value_or(-1), g);  // regions.h
  EXPECT_EQ(pencil_name(0), "9H");
  EXPECT_EQ(pencil_name(10), "HB");
  EXPECT_EQ(pencil_name(18), "8B");
  EXPECT_FALSE(pencil_grade("10B"));
  EXPECT_FALSE(pencil_grade("HH"));
  for (int g = 1; g < kPencilGrades; ++g) {
    EXPECT_GT(pencil_of(g).graphite, pencil_of(g - 1).graphite);
    EXPECT_LT(pencil_of(g).clay, pencil_of(g - 1).clay);
    EXPECT_GT(pencil_of(g).deposit, pencil_of(g - 1).deposit);
  }
  const FlatPaper s;
  const double hard = total(deposit_strokes(s.line, {StrokeInk{2, 4.0f, 1.0f}}, s.paper, s.pencil, 1));
  const double soft = total(deposit_strokes(s.line, {StrokeInk{16, 4.0f, 1.0f}}, s.paper, s.pencil, 1));
  EXPECT_GT(soft, 1.5 * hard);
}

TEST(Paper, IsSeededRoughAndCatchesGraphiteOnItsRidges) {
  const PaperParams params;
  const Image<float> a = paper_height(128, 128, params, 1), b = paper_height(128, 128, params, 1);
  const Image<float> c = paper_height(128, 128, params, 2);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
  // A light stroke on the rough paper: inside its band, ridges (heights above 0.6) take on average at
  // least 1.6 times the graphite of valleys (below 0.4).
  Image<float> paper = paper_height(400, 40, params, 4);
  const FlatPaper s;
  const Image<float> g = deposit_strokes(s.line, {StrokeInk{10, 6.0f, 0.4f}}, paper, s.pencil, 9);
  double ridges = 0.0, valleys = 0.0;
  size_t ridge_pixels = 0, valley_pixels = 0;
  for (int y = 19; y <= 20; ++y)
    for (int x = 40; x < 360; ++x) {
      const float h = paper(x, y);
      if (h > 0.6f) ridges += g(x, y), ++ridge_pixels;
      if (h < 0.4f) valleys += g(x, y), ++valley_pixels;
    }
  ASSERT_GT(ridge_pixels, 20u);
  ASSERT_GT(valley_pixels, 20u);
  std::printf("ridges %.4f valleys %.4f per pixel\n", ridges / double(ridge_pixels),
              valleys / double(valley_pixels));
  EXPECT_GT(ridges / double(ridge_pixels), 1.6 * valleys / double(valley_pixels));
}

TEST(Wiping, SmoothsTheGraphiteAroundTheContactAndKeepsItsSum) {
  Image<float> g(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) g(x, y) = (x + y) % 2 ? 1.0f : 0.0f;  // a checkerboard of graphite
  const double before = total(g);
  wipe(&g, {{20.0f, 20.0f}}, 6.0f, 1.0f);
  EXPECT_NEAR(g(20, 20), 0.5f, 0.05f);  // the contact point is blended
  EXPECT_EQ(g(2, 2), 0.0f);             // far away nothing moves
  EXPECT_NEAR(total(g), before, 0.05 * before);
}

TEST(IntensityRule, MixesTheSourceWithTheLightByTheStrokeAngle) {
  const LightParams light{0.5f, 1.0f, 0.6f};
  EXPECT_NEAR(stroke_intensity(0.3f, 0.0f, light), 0.4f * 0.5f + 0.6f * 0.3f, 1e-6f);  // along y: full light
  EXPECT_NEAR(stroke_intensity(0.3f, glm::radians(90.0f), light), 0.4f * 0.5f * 0.5f + 0.6f * 0.3f, 1e-6f);
  EXPECT_NEAR(stroke_intensity(0.3f, 1.0f, LightParams{0.5f, 1.0f, 1.0f}), 0.3f, 1e-6f);  // β = 1: the source
}

}  // namespace
}  // namespace relievo
