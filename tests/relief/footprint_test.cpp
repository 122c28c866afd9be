#include "relief/footprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.h"

namespace relievo {
namespace {

// A footprint with a bent centre line of `points` points (an arc of `bend` radians, `arc` px long) or a
// straight one (points = 0), of half-width `half_width`.
Footprint bent_footprint(glm::vec2 start, float heading, float arc, float bend, float half_width,
                         int points) {
  Footprint f;
  f.half_width = half_width;
  f.half_length = 0.5f * arc + half_width;
  if (points < 2) {
    f.direction = {std::cos(heading), std::sin(heading)};
    f.center = start + 0.5f * arc * f.direction;
    return f;
  }
  f.path_points = uint8_t(points);
  glm::vec2 p = start;
  for (int k = 0; k < points; ++k) {
    f.path[size_t(k)] = p;
    const float a = heading + bend * float(k) / float(points - 1);
    p += arc / float(points - 1) * glm::vec2(std::cos(a), std::sin(a));
  }
  f.center = f.path[size_t(points / 2)];
  f.direction = glm::normalize(f.path[size_t(points - 1)] - f.path[0]);
  return f;
}

TEST(Footprint, UnderIsTheBruteForceArgminAndBoundsHold) {
  Rng rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Footprint> group;
    const int n = 1 + int(rng.below(12));
    for (int i = 0; i < n; ++i)
      group.push_back(bent_footprint({rng.uniform(0.0f, 60.0f), rng.uniform(0.0f, 60.0f)},
                                     rng.uniform(0.0f, 6.3f), rng.uniform(0.0f, 40.0f),
                                     rng.uniform(-1.0f, 1.0f), rng.uniform(1.0f, 8.0f),
                                     rng.below(2) ? int(kStrokePathPoints) : 0));
    for (FootprintShape shape : {FootprintShape::capsule, FootprintShape::ellipse})
      for (int k = 0; k < 200; ++k) {
        const glm::vec2 p(rng.uniform(-10.0f, 70.0f), rng.uniform(-10.0f, 70.0f));
        size_t best = 0;
        float best_d = std::numeric_limits<float>::infinity();
        for (size_t i = 0; i < group.size(); ++i) {
          const float d = footprint_distance(group[i], p, shape);
          EXPECT_LE(footprint_distance_bound(group[i], p, shape), d);
          if (d < best_d) best_d = d, best = i;
        }
        ASSERT_EQ(footprint_under(group, p, shape), best) << trial << " " << k;
      }
  }
}

TEST(Footprint, BoundsHoldTheWholeCapsule) {
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Footprint f = bent_footprint({30.0f, 30.0f}, rng.uniform(0.0f, 6.3f), rng.uniform(0.0f, 30.0f),
                                       rng.uniform(-1.5f, 1.5f), rng.uniform(1.0f, 6.0f), kStrokePathPoints);
    const BoundingBox box = footprint_bounds(f, FootprintShape::capsule);
    for (int k = 0; k < 2000; ++k) {
      const glm::vec2 p(rng.uniform(-20.0f, 80.0f), rng.uniform(-20.0f, 80.0f));
      if (footprint_distance(f, p, FootprintShape::capsule) > 0.0f) continue;
      EXPECT_TRUE(p.x >= box.lo.x && p.y >= box.lo.y && p.x <= box.hi.x && p.y <= box.hi.y);
    }
  }
}

TEST(Footprint, ARoundDabsFrameRunsAlongItsAxis) {
  // A centre line of no length (a stroke as long as it is wide): across is the distance from the axis
  // line, not from the point, so marks run straight through the dab instead of ringing about it.
  Footprint f;
  f.center = {10.0f, 10.0f};
  f.direction = {1.0f, 0.0f};
  f.half_length = f.half_width = 5.0f;
  f.path_points = 3;
  f.path[0] = f.path[1] = f.path[2] = f.center;
  Footprint straight = f;
  straight.path_points = 0;
  for (const Footprint& dab : {f, straight}) {
    const FootprintFrame frame = footprint_frame(dab, {13.0f, 12.0f});
    EXPECT_NEAR(frame.across, 2.0f, 1e-5f);
    EXPECT_NEAR(frame.along, 3.0f, 1e-5f);
    EXPECT_NEAR(frame.tangent.x, 1.0f, 1e-6f);
  }
}

}  // namespace
}  // namespace relievo
