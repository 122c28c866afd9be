// The screen-tile drawing order: a deterministic permutation of the faces to draw.
#include "canvas/tile_order.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "canvas/camera.h"
#include "canvas/raster.h"
#include "core/rng.h"
#include "helpers.h"

namespace relievo {
namespace {

TEST(ScreenTileOrder, IsAPermutationOfTheFrontFacesAndVisitsTilesInOrder) {
  Mesh sphere = test::make_sphere(1.0f, 24, 48);
  // Shuffle the faces (seeded) so the input order carries no locality.
  Rng rng(17, 0);
  for (size_t i = sphere.triangles.size() - 1; i > 0; --i)
    std::swap(sphere.triangles[i], sphere.triangles[rng.below(uint32_t(i + 1))]);
  FramingParams framing;
  framing.width = framing.height = 256;
  const Camera camera = frame_bounding_sphere(bounding_sphere(sphere), framing);
  std::vector<glm::vec4> clip;
  for (const glm::vec3& p : sphere.positions) clip.push_back(camera.view_projection() * glm::vec4(p, 1.0f));

  ScreenTileOrder order;
  const std::vector<uint32_t> all = order.sort(sphere.triangles, clip, 256, 256, true);
  EXPECT_EQ(order.culled(), 0u);
  std::vector<uint32_t> sorted = all;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);

  const std::vector<uint32_t> front = order.sort(sphere.triangles, clip, 256, 256, false);
  size_t front_count = 0;
  for (const glm::uvec3& t : sphere.triangles) front_count += raster_detail::front_facing({clip[t.x], clip[t.y], clip[t.z]});
  EXPECT_EQ(front.size(), front_count);
  EXPECT_EQ(order.culled(), sphere.triangles.size() - front_count);
  for (const uint32_t f : front) {
    const glm::uvec3 t = sphere.triangles[f];
    EXPECT_TRUE(raster_detail::front_facing({clip[t.x], clip[t.y], clip[t.z]}));
  }
  // Deterministic, and consecutive faces are near each other on screen (first corners within a few tiles
  // on average, where the shuffled input order jumps across the sphere).
  EXPECT_EQ(order.sort(sphere.triangles, clip, 256, 256, false), front);
  const auto mean_jump = [&](const std::vector<uint32_t>& faces) {
    double total = 0.0;
    for (size_t i = 1; i < faces.size(); ++i)
      total += glm::length(glm::vec2(camera.project(sphere.positions[sphere.triangles[faces[i]].x])) -
                           glm::vec2(camera.project(sphere.positions[sphere.triangles[faces[i - 1]].x])));
    return total / double(faces.size() - 1);
  };
  std::vector<uint32_t> input_order;
  for (const uint32_t f : front) input_order.push_back(f);
  std::sort(input_order.begin(), input_order.end());
  EXPECT_LT(mean_jump(front) * 4.0, mean_jump(input_order));
}

}  // namespace
}  // namespace relievo
