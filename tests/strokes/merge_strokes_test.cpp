#include "strokes/merge_strokes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "strokes/shape_strokes.h"

namespace relievo {
namespace {

Stroke make_stroke(glm::vec2 position, glm::vec2 direction, float weight, int32_t object = 0) {
  Stroke s;
  s.position = position;
  s.direction = canonical_axis(direction);
  s.weight = weight;
  s.object = object;
  s.color = glm::vec3(position.x / 100.0f, 0.5f, 0.25f);
  return s;
}

// Jittered-grid strokes over a w×h area with spacing `step`; direction from `angle(x, y)` (radians).
template <class Angle>
std::vector<Stroke> field(float w, float h, float step, uint64_t seed, Angle angle, int objects = 1) {
  Rng rng(seed, 21);
  std::vector<Stroke> strokes;
  for (float y = 0.0f; y < h; y += step)
    for (float x = 0.0f; x < w; x += step) {
      const glm::vec2 p(x + rng.uniform(0.0f, step * 0.7f), y + rng.uniform(0.0f, step * 0.7f));
      const float a = angle(p.x, p.y, rng);
      strokes.push_back(make_stroke(p, {std::cos(a), std::sin(a)}, rng.uniform(0.0f, 1.0f),
                                    int32_t(p.x * float(objects) / w)));
    }
  return strokes;
}

struct Rect {
  glm::vec2 c, u;
  float a, b;
};
Rect window_of(const Stroke& s, const MergeParams& p) {
  return {s.position, glm::normalize(s.direction), 0.5f * p.window_length, 0.5f * p.window_length / p.ratio};
}
bool overlaps(const Rect& r, const Rect& q) {
  const glm::vec2 d = q.c - r.c;
  const auto radius = [](const Rect& x, glm::vec2 n) {
    return x.a * std::abs(glm::dot(x.u, n)) + x.b * std::abs(glm::dot(glm::vec2(-x.u.y, x.u.x), n));
  };
  for (glm::vec2 n : {r.u, glm::vec2(-r.u.y, r.u.x), q.u, glm::vec2(-q.u.y, q.u.x)})
    if (std::abs(glm::dot(d, n)) > radius(r, n) + radius(q, n) + 1e-4f) return false;
  return true;
}

// The properties every merge must have.
void expect_valid(const std::vector<Stroke>& strokes, const MergeResult& result, const MergeParams& p) {
  std::vector<int> seen(strokes.size(), 0);
  float previous_weight = std::numeric_limits<float>::infinity();
  for (const Group& g : result.groups) {
    ASSERT_FALSE(g.strokes.empty());
    if (p.max_group_size > 0) {
      EXPECT_LE(g.strokes.size(), p.max_group_size);
    }
    EXPECT_LE(g.weight, previous_weight);  // groups open in weight order
    previous_weight = g.weight;
    const Stroke& first = strokes[g.strokes[0]];
    EXPECT_EQ(g.weight, first.weight);
    EXPECT_EQ(g.object, first.object);
    glm::vec3 mean(0.0f);
    for (size_t k = 0; k < g.strokes.size(); ++k) {
      const Stroke& s = strokes[g.strokes[k]];
      ++seen[g.strokes[k]];
      mean += s.color;
      EXPECT_EQ(s.object, g.object);
      EXPECT_LE(s.weight, first.weight);
      EXPECT_TRUE(overlaps(window_of(s, p), window_of(first, p)));
      if (k == 0) continue;
      const Stroke& before = strokes[g.strokes[k - 1]];
      EXPECT_LE(axis_angle_degrees(before.direction, s.direction), p.angle_threshold + 1e-3f);
      const Rect w = window_of(before, p);
      const glm::vec2 d = s.position - w.c;
      EXPECT_LE(std::abs(glm::dot(d, w.u)), w.a + 1e-4f);
      EXPECT_LE(std::abs(glm::dot(d, glm::vec2(-w.u.y, w.u.x))), w.b + 1e-4f);
    }
    mean /= float(g.strokes.size());
    EXPECT_NEAR(glm::distance(mean, g.mean_color), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(g.direction), 1.0f, 1e-5f);
  }
  for (size_t i = 0; i < strokes.size(); ++i) EXPECT_EQ(seen[i], 1) << "stroke " << i;
  EXPECT_EQ(result.report.groups, result.groups.size());
}

TEST(MergeStrokes, GroupsArePartitionsThatRespectTheWindowRule) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const float swirl = 0.02f * float(seed);
    const auto strokes = field(300.0f, 200.0f, 5.0f, seed, [&](float x, float y, Rng& rng) {
      return swirl * (x + y) + rng.uniform(-0.3f, 0.3f);
    }, 3);
    MergeParams p;
    p.angle_threshold = 15.0f + 5.0f * float(seed);
    p.max_group_size = 4 * seed;
    expect_valid(strokes, merge_strokes(strokes, p), p);
  }
}

TEST(MergeStrokes, AStraightLineGroupsNoLongerThanTheWindowAllows) {
  // Equal weights: strokes are taken by index; each group walks along the line until the next centre's
  // window stops overlapping the first one, i.e. while it is within window_length of the first.
  const float spacing = 4.0f;
  std::vector<Stroke> strokes;
  for (int i = 0; i < 100; ++i) strokes.push_back(make_stroke({10.0f + spacing * float(i), 50.0f}, {1.0f, 0.0f}, 1.0f));
  MergeParams p;
  p.max_group_size = 0;
  const MergeResult r = merge_strokes(strokes, p);
  expect_valid(strokes, r, p);
  const size_t longest = size_t(std::floor(p.window_length / spacing)) + 1;
  for (size_t g = 0; g < r.groups.size(); ++g) {
    const Group& group = r.groups[g];
    const float first = strokes[group.strokes[0]].position.x;
    for (uint32_t i : group.strokes) EXPECT_LE(std::abs(strokes[i].position.x - first), p.window_length + 1e-4f);
    EXPECT_LE(group.strokes.size(), longest);
    if (g + 1 < r.groups.size()) {
      EXPECT_EQ(group.strokes.size(), longest);  // only the tail is short
    }
  }
  // A stroke turned beyond the threshold is passed over (Fig. 4a): the walk takes the nearest stroke that
  // is within the threshold instead, and the turned one ends up alone.
  strokes[3].direction = canonical_axis({std::cos(0.6f), std::sin(0.6f)});  // ~34°
  const MergeResult turned = merge_strokes(strokes, p);
  expect_valid(strokes, turned, p);
  EXPECT_EQ(turned.groups[0].strokes, (std::vector<uint32_t>{0, 1, 2, 4, 5, 6}));
  bool alone = false;
  for (const Group& g : turned.groups) alone = alone || g.strokes == std::vector<uint32_t>{3};
  EXPECT_TRUE(alone);
}

TEST(MergeStrokes, ParallelFieldsMergeLongAndRandomDirectionsStayMostlySingle) {
  // Spacing 8 px: about three strokes per 24 px window.
  const auto parallel = field(400.0f, 300.0f, 8.0f, 4, [](float, float, Rng& rng) { return rng.uniform(-0.05f, 0.05f); });
  const auto random = field(400.0f, 300.0f, 8.0f, 4, [](float, float, Rng& rng) { return rng.uniform(0.0f, 3.14159f); });
  MergeParams p;
  const MergeResult a = merge_strokes(parallel, p), b = merge_strokes(random, p);
  expect_valid(parallel, a, p);
  expect_valid(random, b, p);
  RecordProperty("parallel_mean_size", std::to_string(a.report.mean_size));
  RecordProperty("random_mean_size", std::to_string(b.report.mean_size));
  EXPECT_GT(a.report.mean_size, 3.0);
  EXPECT_LT(double(a.report.singletons), 0.25 * double(a.groups.size()));
  EXPECT_LT(b.report.mean_size, 0.5 * a.report.mean_size);
  EXPECT_GT(double(b.report.singletons), 0.5 * double(b.groups.size()));
}

TEST(MergeStrokes, NeverAcrossObjects) {
  // Two interleaved objects with identical, parallel strokes: groups must still split by object.
  std::vector<Stroke> strokes;
  for (int i = 0; i < 200; ++i)
    strokes.push_back(make_stroke({float(i % 20) * 3.0f, float(i / 20) * 3.0f}, {1.0f, 0.0f}, 1.0f, i % 2));
  MergeParams p;
  const MergeResult r = merge_strokes(strokes, p);
  expect_valid(strokes, r, p);
  EXPECT_GT(r.report.mean_size, 2.0);
}

TEST(MergeStrokes, DeterministicAndWeightOrdered) {
  const auto strokes = field(200.0f, 200.0f, 5.0f, 9, [](float x, float, Rng& rng) { return 0.01f * x + rng.uniform(-0.2f, 0.2f); });
  MergeParams p;
  const MergeResult a = merge_strokes(strokes, p), b = merge_strokes(strokes, p);
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (size_t i = 0; i < a.groups.size(); ++i) EXPECT_EQ(a.groups[i].strokes, b.groups[i].strokes);
  // The heaviest stroke opens the first group.
  size_t heaviest = 0;
  for (size_t i = 1; i < strokes.size(); ++i)
    if (strokes[i].weight > strokes[heaviest].weight) heaviest = i;
  EXPECT_EQ(a.groups[0].strokes[0], heaviest);
}

TEST(MergeStrokes, EmptyInputAndBadParams) {
  EXPECT_TRUE(merge_strokes({}).groups.empty());
  MergeParams p;
  p.window_length = 0.0f;
  EXPECT_THROW(merge_strokes({}, p), InputError);
  p = {};
  p.ratio = 0.5f;
  EXPECT_THROW(merge_strokes({}, p), InputError);
  p = {};
  p.angle_threshold = 100.0f;
  EXPECT_THROW(merge_strokes({}, p), InputError);
  std::vector<Stroke> bad(3, make_stroke({1.0f, 1.0f}, {1.0f, 0.0f}, 1.0f));
  bad[1].position.x = std::numeric_limits<float>::infinity();
  EXPECT_THROW(merge_strokes(bad), InputError);
}

}  // namespace
}  // namespace relievo
