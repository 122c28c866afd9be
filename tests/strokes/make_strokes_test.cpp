#include "strokes/make_strokes.h"

#include <gtest/gtest.h>

#include <vector>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "helpers.h"
#include "synthetic_canvas.h"

namespace relievo {
namespace {

// Two spheres side by side (objects 0 and 1), left one painted red (dense), right one not.
Canvas two_sphere_canvas() {
  Mesh a = test::make_sphere(1.0f, 32, 64), b = test::make_sphere(1.0f, 32, 64);
  for (auto& c : a.colors) c = glm::vec4(1.0f, 0.3f, 0.2f, 1.0f);
  for (auto& c : b.colors) c = glm::vec4(0.0f, 0.3f, 0.8f, 1.0f);
  Mesh scene;
  for (const Mesh* m : {&a, &b}) {
    const unsigned base = unsigned(scene.positions.size());
    const float shift = m == &a ? -1.2f : 1.2f;
    for (size_t i = 0; i < m->positions.size(); ++i) {
      scene.positions.push_back(m->positions[i] + glm::vec3(shift, 0.0f, 0.0f));
      scene.normals.push_back(m->normals[i]);
      scene.colors.push_back(m->colors[i]);
    }
    for (const glm::uvec3& t : m->triangles) {
      scene.triangles.push_back(t + glm::uvec3(base));
      scene.face_objects.push_back(m == &a ? 0u : 1u);
    }
  }
  CanvasParams params;
  params.width = 384;
  params.height = 192;
  params.framing.yaw_degrees = 0.0f;
  params.framing.pitch_degrees = 0.0f;
  return render_canvas(scene, params).canvas;
}

TEST(MakeStrokes, PipelineOnARasterizedSceneOfTwoObjects) {
  const Canvas canvas = two_sphere_canvas();
  const StrokeSet set = make_strokes(canvas);
  ASSERT_GT(set.seeds.size(), 100u);
  ASSERT_EQ(set.strokes.size(), set.seeds.size());
  for (size_t i = 0; i < set.seeds.size(); ++i) {
    EXPECT_EQ(set.strokes[i].position, set.seeds[i].position);
    EXPECT_TRUE(canvas.covered(int(set.seeds[i].position.x), int(set.seeds[i].position.y)));
  }
  // A partition of the strokes, one object per group.
  std::vector<int> seen(set.strokes.size(), 0);
  size_t per_object[2] = {0, 0};
  for (const Group& g : set.groups) {
    for (uint32_t i : g.strokes) {
      ++seen[i];
      EXPECT_EQ(set.strokes[i].object, g.object);
    }
    ASSERT_TRUE(g.object == 0 || g.object == 1);
    per_object[g.object] += g.strokes.size();
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  // The red sphere gets (r_max / r_min)² ≈ 16 times the strokes of the other, give or take the rims.
  ASSERT_GT(per_object[1], 0u);
  const double ratio = double(per_object[0]) / double(per_object[1]);
  EXPECT_GT(ratio, 10.0);
  EXPECT_LT(ratio, 22.0);
  const StrokeReport& r = set.report;
  EXPECT_EQ(r.seeds, set.seeds.size());
  EXPECT_EQ(r.strokes, set.strokes.size());
  EXPECT_EQ(r.groups, set.groups.size());
  EXPECT_GE(r.restarts, 2u);  // two disconnected objects
  EXPECT_GE(r.ms_sample + r.ms_shape + r.ms_merge, 0.0);
}

TEST(MakeStrokes, SameSeedSameOutputOtherSeedOtherOutput) {
  const Canvas canvas = test::make_disc_canvas(200, 200, {{{100.0f, 100.0f}, 90.0f, 0}},
                                               [](float x, float y) { return (x + y) / 400.0f; });
  const StrokeParams params;
  const StrokeSet a = make_strokes(canvas, params, 7), b = make_strokes(canvas, params, 7);
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (size_t i = 0; i < a.strokes.size(); ++i) {
    EXPECT_EQ(a.strokes[i].position, b.strokes[i].position);
    EXPECT_EQ(a.strokes[i].direction, b.strokes[i].direction);
    EXPECT_EQ(a.strokes[i].color, b.strokes[i].color);
  }
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (size_t i = 0; i < a.groups.size(); ++i) EXPECT_EQ(a.groups[i].strokes, b.groups[i].strokes);
  const StrokeSet other = make_strokes(canvas, params, 8);
  EXPECT_NE(other.strokes.front().position, a.strokes.front().position);
}

TEST(MakeStrokes, RejectsAnIncompleteCanvas) {
  Canvas canvas = test::make_disc_canvas(64, 64, {{{32.0f, 32.0f}, 20.0f, 0}});
  canvas.detail = Image<float>();
  EXPECT_THROW(make_strokes(canvas), InputError);
}

}  // namespace
}  // namespace relievo
