#include "strokes/stroke_colors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "strokes/depth_layers.h"

namespace relievo {
namespace {

std::vector<Stroke> grey_strokes(size_t n, glm::vec3 color) {
  std::vector<Stroke> strokes(n);
  for (size_t i = 0; i < n; ++i) {
    strokes[i].color = color;
    strokes[i].key = uint32_t(i * 2654435761u + 17u);
  }
  return strokes;
}

TEST(StrokeColors, OklabRoundTrips) {
  for (const glm::vec3 c : {glm::vec3(0.2f, 0.5f, 0.8f), glm::vec3(1.0f), glm::vec3(0.9f, 0.1f, 0.05f)}) {
    const glm::vec3 back = oklab_to_linear(linear_to_oklab(c));
    EXPECT_NEAR(glm::distance(back, c), 0.0f, 1e-4f);
  }
  EXPECT_NEAR(linear_to_oklab(glm::vec3(1.0f)).x, 1.0f, 1e-3f);
}

TEST(StrokeColors, JitterSpreadsLightnessWithinItsBoundsAndIsSeeded) {
  const glm::vec3 base(0.3f, 0.2f, 0.1f);
  std::vector<Stroke> strokes = grey_strokes(400, base);
  std::vector<Group> groups(400);
  for (uint32_t i = 0; i < 400; ++i) groups[i].strokes = {i};
  StrokeColorParams p;
  p.lightness_jitter = 0.05f;
  std::vector<Stroke> again = strokes;
  std::vector<Group> again_groups = groups;
  jitter_stroke_colors(&strokes, &groups, p);
  jitter_stroke_colors(&again, &again_groups, p);
  const float l0 = linear_to_oklab(base).x;
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < strokes.size(); ++i) {
    EXPECT_EQ(strokes[i].color, again[i].color);
    const float dl = linear_to_oklab(strokes[i].color).x - l0;
    EXPECT_LE(std::abs(dl), 0.05f + 1e-3f);
    sum += dl, sum2 += double(dl) * dl;
    EXPECT_EQ(groups[i].mean_color, strokes[i].color);
  }
  const double mean = sum / 400.0, sd = std::sqrt(sum2 / 400.0 - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.006);
  EXPECT_NEAR(sd, 0.05 / std::sqrt(3.0), 0.006);  // uniform on ± 0.05
}

TEST(StrokeColors, ZeroJitterKeepsColours) {
  std::vector<Stroke> strokes = grey_strokes(10, {0.4f, 0.5f, 0.6f});
  std::vector<Group> groups(1);
  for (uint32_t i = 0; i < 10; ++i) groups[0].strokes.push_back(i);
  StrokeColorParams p;
  p.lightness_jitter = p.chroma_jitter = p.hue_jitter = 0.0f;
  jitter_stroke_colors(&strokes, &groups, p);
  for (const Stroke& s : strokes) EXPECT_NEAR(glm::distance(s.color, glm::vec3(0.4f, 0.5f, 0.6f)), 0.0f, 1e-4f);
}

// Correlation of the lightness jitter of consecutive members of long groups.
double neighbour_correlation(float drift) {
  const glm::vec3 base(0.3f, 0.3f, 0.3f);
  std::vector<Stroke> strokes = grey_strokes(2000, base);
  std::vector<Group> groups(100);
  for (uint32_t i = 0; i < 2000; ++i) groups[i / 20].strokes.push_back(i);
  StrokeColorParams p;
  p.group_drift = drift;
  jitter_stroke_colors(&strokes, &groups, p);
  const float l0 = linear_to_oklab(base).x;
  double xy = 0.0, xx = 0.0;
  for (const Group& g : groups)
    for (size_t k = 1; k < g.strokes.size(); ++k) {
      const double a = linear_to_oklab(strokes[g.strokes[k - 1]].color).x - l0;
      const double b = linear_to_oklab(strokes[g.strokes[k]].color).x - l0;
      xy += a * b, xx += a * a;
    }
  return xy / xx;
}

TEST(StrokeColors, ColourDriftsAlongAGroup) {
  EXPECT_NEAR(neighbour_correlation(0.0f), 0.0, 0.1);
  EXPECT_GT(neighbour_correlation(0.8f), 0.6);
}

TEST(StrokeColors, RejectsBadParams) {
  std::vector<Stroke> strokes = grey_strokes(2, glm::vec3(0.5f));
  std::vector<Group> groups(1);
  groups[0].strokes = {0, 5};
  EXPECT_THROW(jitter_stroke_colors(&strokes, &groups), InputError);
  groups[0].strokes = {0, 1};
  StrokeColorParams p;
  p.group_drift = 1.5f;
  EXPECT_THROW(jitter_stroke_colors(&strokes, &groups, p), InputError);
}

TEST(DepthLayers, NearerGroupsGetHigherLayers) {
  std::vector<Stroke> strokes(4);
  strokes[0].depth = 10.0f, strokes[1].depth = 10.2f;  // far
  strokes[2].depth = 5.0f, strokes[3].depth = 5.1f;    // near
  std::vector<Group> groups(2);
  groups[0].strokes = {0, 1};
  groups[1].strokes = {2, 3};
  assign_depth_layers(strokes, &groups, 6);
  EXPECT_NEAR(groups[0].depth, 10.1f, 1e-5f);
  EXPECT_EQ(groups[0].layer, 0);
  EXPECT_EQ(groups[1].layer, 5);
  assign_depth_layers(strokes, &groups, 1);
  EXPECT_EQ(groups[1].layer, 0);
}

}  // namespace
}  // namespace relievo
