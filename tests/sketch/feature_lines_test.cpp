// L/L feature lines: a step responds as an edge and not a line, a thin ridge as a line and not an edge,
// and each of the eight directions of Fig. 4 comes out of a feature at that orientation.
#include "sketch/feature_lines.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace relievo {
namespace {

constexpr int kSize = 96;

// A picture whose value depends on the signed distance d (pixels) from a line through the centre with
// unit normal n; the pixel's box is averaged on a 4 × 4 grid (anti-aliased).
template <class Profile>
Image<float> picture(glm::vec2 n, Profile profile) {
  Image<float> image(kSize, kSize);
  const glm::vec2 centre(kSize / 2.0f + 0.3f, kSize / 2.0f - 0.2f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      float sum = 0.0f;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          sum += profile(glm::dot(glm::vec2(x + (i + 0.5f) / 4.0f, y + (j + 0.5f) / 4.0f) - centre, n));
      image(x, y) = sum / 16.0f;
    }
  return image;
}

Image<float> step(glm::vec2 n) {
  return picture(n, [](float d) { return d > 0.0f ? 0.8f : 0.2f; });
}
Image<float> ridge(glm::vec2 n, bool dark) {
  return picture(n, [dark](float d) { return std::abs(d) < 1.0f ? (dark ? 0.15f : 0.85f) : 0.5f; });
}

struct Tally {
  size_t edges = 0, lines = 0;
  std::array<size_t, 9> directions{};
  int majority() const {
    int best = 1;
    for (int d = 1; d <= 8; ++d)
      if (directions[size_t(d)] > directions[size_t(best)]) best = d;
    return best;
  }
};

// Counts the feature pixels away from the picture's border (the line runs through the centre).
Tally tally(const FeatureLines& f) {
  Tally t;
  for (int y = 12; y < kSize - 12; ++y)
    for (int x = 12; x < kSize - 12; ++x) {
      const auto kind = FeatureKind(f.kind(x, y));
      if (kind == FeatureKind::none) continue;
      t.edges += kind == FeatureKind::edge;
      t.lines += kind != FeatureKind::edge;
      ++t.directions[f.direction(x, y)];
    }
  return t;
}

glm::vec2 unit(float degrees) {
  const float a = glm::radians(degrees);
  return {std::cos(a), std::sin(a)};
}

TEST(FeatureLines, AStepIsAnEdgeAndNotALine) {
  const Tally t = tally(feature_lines(step(unit(0.0f))));
  EXPECT_GT(t.edges, 60u);  // one thin curve down the picture
  EXPECT_LT(t.edges, 150u);
  EXPECT_EQ(t.lines, 0u);
}

TEST(FeatureLines, AThinRidgeIsALineAndNotAnEdge) {
  for (bool dark : {true, false}) {
    const FeatureLines f = feature_lines(ridge(unit(0.0f), dark));
    const Tally t = tally(f);
    EXPECT_GT(t.lines, 60u) << dark;
    EXPECT_LT(t.edges, t.lines / 10) << dark;
    const auto wanted = dark ? FeatureKind::dark_line : FeatureKind::light_line;
    size_t right_kind = 0;
    for (uint8_t k : f.kind.pixels) right_kind += FeatureKind(k) == wanted;
    EXPECT_GE(right_kind, t.lines) << dark;
  }
}

TEST(FeatureLines, EachOfTheEightOrientationsQuantisesToItsDirection) {
  for (int k = 0; k < 8; ++k) {
    // A step brighter along n: its segments run with the dark side on their left, t = (n.y, −n.x).
    const glm::vec2 n = unit(45.0f * float(k));
    const int expected = quantize_direction({n.y, -n.x});
    const Tally t = tally(feature_lines(step(n)));
    EXPECT_EQ(t.majority(), expected) << "edge normal " << 45 * k << "°";
    EXPECT_GT(t.directions[size_t(expected)], (t.edges * 3) / 4) << "edge normal " << 45 * k << "°";
  }
  std::array<bool, 9> seen{};
  for (int k = 0; k < 4; ++k)
    for (bool dark : {true, false}) {
      const Tally t = tally(feature_lines(ridge(unit(45.0f * float(k)), dark)));
      seen[size_t(t.majority())] = true;
      EXPECT_GT(t.directions[size_t(t.majority())], (t.lines * 3) / 4) << 45 * k << "° dark " << dark;
    }
  for (int d = 1; d <= 8; ++d) EXPECT_TRUE(seen[size_t(d)]) << "lines never gave direction " << d;
}

TEST(FeatureLines, CodesAndStepsFollowFigureFour) {
  const std::array<uint8_t, 8> codes = {0b1000, 0b1001, 0b0001, 0b0101, 0b0100, 0b0110, 0b0010, 0b1010};
  for (int d = 1; d <= 8; ++d) {
    EXPECT_EQ(direction_code(d), codes[size_t(d - 1)]) << d;
    const uint8_t q = codes[size_t(d - 1)];
    const glm::ivec2 s = direction_step(d);
    EXPECT_EQ(s, glm::ivec2(((q >> 3) & 1) - ((q >> 2) & 1), ((q >> 1) & 1) - (q & 1))) << d;
    EXPECT_EQ(quantize_direction(glm::vec2(s)), d);
  }
}

}  // namespace
}  // namespace relievo
