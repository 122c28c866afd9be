// Filler ribs: a fan of straight ribs diverging from a backbone gets lines in its widening gaps so that
// every point of the fan lies within one spacing of a line; parallel ribs one spacing apart get none.
#include "lineart/filler_ribs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace relievo {
namespace {

constexpr float kSpacing = 5.0f, kEdge = 2.5f;

// Rib i leaves the backbone (the x axis) at x = i·spacing, straight down the image at an angle to the
// vertical that grows with i, `edges` edges long.
std::vector<Rib> fan(int count, float spread_radians, int edges) {
  std::vector<Rib> ribs{size_t(count)};
  for (int i = 0; i < count; ++i) {
    const float angle = spread_radians * (float(i) - 0.5f * float(count - 1));
    const glm::vec2 direction(std::sin(angle), std::cos(angle));
    Rib& rib = ribs[size_t(i)];
    rib.origin = {100.0f + kSpacing * float(i), 10.0f};
    for (int k = 1; k <= edges; ++k) rib.forward.push_back(rib.origin + kEdge * float(k) * direction);
  }
  return ribs;
}

float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

float distance_to_lines(glm::vec2 p, const std::vector<Rib>& a, const std::vector<Rib>& b) {
  float best = std::numeric_limits<float>::max();
  for (const std::vector<Rib>* ribs : {&a, &b})
    for (const Rib& rib : *ribs) {
      const std::vector<glm::vec2> line = rib.polyline();
      for (size_t k = 0; k + 1 < line.size(); ++k) best = std::min(best, distance_to_segment(p, line[k], line[k + 1]));
    }
  return best;
}

// The largest distance to a line over points between the fan's first and last ribs (their convex hull,
// sampled every pixel), away from the fan's far end.
float largest_gap(const std::vector<Rib>& ribs, const std::vector<Rib>& fillers, int edges) {
  const Rib &first = ribs.front(), &last = ribs.back();
  float worst = 0.0f;
  for (int k = 0; k < edges - 2; ++k)
    for (float s = 0.0f; s <= 1.0f; s += 0.01f) {
      const glm::vec2 a = *first.vertex(k), b = *last.vertex(k);
      worst = std::max(worst, distance_to_lines(a + s * (b - a), ribs, fillers));
    }
  return worst;
}

TEST(FillerRibs, FillTheGapsOfADivergingFan) {
  const Image<int32_t> labels(512, 512, 0);
  const TraceDomain domain{&labels, 0, nullptr, 0.0f};
  const int edges = 120;
  const std::vector<Rib> ribs = fan(9, 0.08f, edges);
  FillerParams params;
  params.spacing = kSpacing;
  const std::vector<Rib> none = filler_ribs(ribs, domain, {kSpacing, 0, 4});
  EXPECT_TRUE(none.empty());
  const float bare = largest_gap(ribs, none, edges);
  const std::vector<Rib> fillers = filler_ribs(ribs, domain, params);
  const float filled = largest_gap(ribs, fillers, edges);
  std::printf("fan: %zu fillers; largest distance to a line %.2f px bare, %.2f px filled\n", fillers.size(),
              bare, filled);
  EXPECT_GT(bare, 2.5f * kSpacing);  // neighbouring ribs spread to almost six spacings apart
  EXPECT_LE(filled, 1.05f * kSpacing);  // a line every one to two spacings
  // Every filler starts where its gap is wider than two spacings: at least a spacing from both ribs.
  for (const Rib& filler : fillers)
    EXPECT_GE(distance_to_lines(filler.origin, ribs, {}), 0.99f * kSpacing);
}

TEST(FillerRibs, NoneBetweenParallelRibs) {
  const Image<int32_t> labels(512, 512, 0);
  const TraceDomain domain{&labels, 0, nullptr, 0.0f};
  EXPECT_TRUE(filler_ribs(fan(9, 0.0f, 120), domain, {kSpacing, 3, 4}).empty());
}

TEST(FillerRibs, StayInsideTheirRegion) {
  Image<int32_t> labels(512, 512, 0);
  for (int y = 150; y < 512; ++y)
    for (int x = 0; x < 512; ++x) labels(x, y) = 1;  // the region ends at y = 150
  const TraceDomain domain{&labels, 0, nullptr, 0.0f};
  const std::vector<Rib> fillers = filler_ribs(fan(9, 0.08f, 240), domain, {kSpacing, 3, 4});
  ASSERT_FALSE(fillers.empty());
  for (const Rib& filler : fillers)
    for (glm::vec2 p : filler.polyline()) EXPECT_TRUE(domain.inside(p));
}

}  // namespace
}  // namespace relievo
