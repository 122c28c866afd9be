// Segment editing: seeds placed and removed, a region cut in two along a stroke, and the edited partition
// read back from segments.json as it is; the LIC image streaks along its field.
#include "lineart/segment_edit.h"

#include <gtest/gtest.h>

#include "core/error.h"

#include <cmath>

#include "lineart/lic.h"

namespace relievo {
namespace {

// A 100 × 100 canvas, all covered, with the square [10, 90]² as region 0 and, when asked, the small
// square [60, 70]² painted over it as region 1.
struct Squares {
  Image<int32_t> object_id{100, 100, 0};
  Segmentation segmentation;
};

Squares squares(bool inner = false) {
  Squares s;
  Region outer;
  outer.boundary = {{10, 10}, {90, 10}, {90, 90}, {10, 90}};
  outer.backbone_seed = {30, 50};
  outer.key_rib_seeds = {{20, 20}, {80, 80}};
  s.segmentation.regions.push_back(outer);
  if (inner) {
    Region small;
    small.boundary = {{60, 60}, {70, 60}, {70, 70}, {60, 70}};
    small.backbone_seed = {65, 65};
    s.segmentation.regions.push_back(small);
  }
  s.segmentation.labels = polygon_labels(s.segmentation.regions, s.object_id);
  return s;
}

size_t count(const Image<int32_t>& labels, int32_t id) {
  return size_t(std::count(labels.pixels.begin(), labels.pixels.end(), id));
}

TEST(SegmentEdit, SeedsGoToTheRegionUnderThePoint) {
  Squares s = squares();
  EXPECT_EQ(place_backbone_seed({70.5f, 40.5f}, &s.segmentation), 0);
  EXPECT_EQ(s.segmentation.regions[0].backbone_seed, glm::vec2(70.5f, 40.5f));
  EXPECT_EQ(place_backbone_seed({5.0f, 5.0f}, &s.segmentation), -1) << "outside every region";
  EXPECT_EQ(s.segmentation.regions[0].backbone_seed, glm::vec2(70.5f, 40.5f));
  EXPECT_EQ(add_key_rib_seed({50.0f, 50.0f}, &s.segmentation), 0);
  EXPECT_EQ(s.segmentation.regions[0].key_rib_seeds.size(), 3u);
  EXPECT_EQ(remove_key_rib_seed({21.0f, 21.0f}, 3.0f, &s.segmentation), 0);
  EXPECT_EQ(s.segmentation.regions[0].key_rib_seeds.size(), 2u);
  EXPECT_EQ(remove_key_rib_seed({40.0f, 20.0f}, 3.0f, &s.segmentation), -1) << "none that near";
}

TEST(SegmentEdit, AStrokeAcrossARegionCutsItInTwo) {
  Squares s = squares();
  // Drawn from just inside the top edge to just inside the bottom one: the reach carries it through.
  const std::vector<glm::vec2> stroke = {{50, 14}, {52, 50}, {50, 86}};
  ASSERT_EQ(cut_region(stroke, s.object_id, &s.segmentation), 0);
  ASSERT_EQ(s.segmentation.regions.size(), 2u);
  const Region& left = s.segmentation.regions[0];
  const Region& right = s.segmentation.regions[1];
  EXPECT_EQ(left.backbone_seed, glm::vec2(30, 50)) << "the piece holding the seed keeps it";
  EXPECT_EQ(region_at(s.segmentation, right.backbone_seed), 1);
  EXPECT_GT(right.backbone_seed.x, 55.0f);
  EXPECT_EQ(left.key_rib_seeds, std::vector<glm::vec2>{glm::vec2(20, 20)});
  EXPECT_EQ(right.key_rib_seeds, std::vector<glm::vec2>{glm::vec2(80, 80)});
  EXPECT_EQ(left.area + right.area, 80u * 80u);
  EXPECT_NEAR(double(left.area), 41.0 * 80.0, 80.0);
  EXPECT_EQ(count(s.segmentation.labels, 0), left.area);

  // The edited partition reads back from its segments.json as the same labels.
  EnhancedFrameBuffer frame;
  frame.width = frame.height = 100;
  frame.object_id = s.object_id;
  const Segmentation back =
      edited_segmentation(parse_segments(segments_json(s.segmentation, 100, 100), "edited"), frame);
  EXPECT_EQ(back.labels.pixels, s.segmentation.labels.pixels);
}

TEST(SegmentEdit, ACutKeepsWhatLayOverTheRegion) {
  Squares s = squares(true);
  const size_t inner = count(s.segmentation.labels, 1);
  ASSERT_EQ(inner, 100u);
  ASSERT_EQ(cut_region({{5, 40}, {95, 40}}, s.object_id, &s.segmentation), 0);
  ASSERT_EQ(s.segmentation.regions.size(), 3u);
  EXPECT_EQ(count(s.segmentation.labels, 2), inner) << "the inner square, now third, still shows";
  EXPECT_EQ(s.segmentation.regions[2].backbone_seed, glm::vec2(65, 65));
}

TEST(SegmentEdit, StrokesThatDoNotCrossChangeNothing) {
  Squares s = squares();
  const Segmentation before = s.segmentation;
  EXPECT_EQ(cut_region({{40, 40}, {60, 45}}, s.object_id, &s.segmentation), -1) << "ends far from the edge";
  EXPECT_EQ(cut_region({{1, 1}, {5, 3}}, s.object_id, &s.segmentation), -1) << "on no region";
  EXPECT_EQ(cut_region({{12, 5}, {12, 95}}, s.object_id, &s.segmentation, {.min_pixels = 200}), -1)
      << "a sliver below min_pixels";
  EXPECT_EQ(s.segmentation.regions.size(), 1u);
  EXPECT_EQ(s.segmentation.labels.pixels, before.labels.pixels);
}

TEST(Lic, StreaksAlongTheField) {
  const int n = 96;
  Image<glm::vec2> field(n, n, glm::vec2(1.0f, 0.0f));
  Image<int32_t> mask(n, n, -1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (glm::length(glm::vec2(x - n / 2, y - n / 2)) < 40.0f) mask(x, y) = 0;
  const Image<float> lic = line_integral_convolution(field, mask, 7, {.length = 8.0f});
  double along = 0.0, across = 0.0;
  for (int y = 30; y < 66; ++y)
    for (int x = 30; x < 66; ++x) {
      along += std::abs(lic(x + 1, y) - lic(x, y));
      across += std::abs(lic(x, y + 1) - lic(x, y));
    }
  EXPECT_LT(along, 0.3 * across) << "neighbours along the flow share most of their noise";
  EXPECT_EQ(lic(0, 0), 1.0f) << "white off the mask";
  EXPECT_EQ(line_integral_convolution(field, mask, 7, {.length = 8.0f}).pixels, lic.pixels);
  EXPECT_NE(line_integral_convolution(field, mask, 8, {.length = 8.0f}).pixels, lic.pixels);

  // Convolved on a grid reduced by 2×2 blocks and interpolated back: still streaks along the flow.
  const Image<float> reduced = line_integral_convolution(field, mask, 7, {.length = 8.0f, .max_width = 48});
  along = across = 0.0;
  for (int y = 30; y < 66; ++y)
    for (int x = 30; x < 66; ++x) {
      along += std::abs(reduced(x + 1, y) - reduced(x, y));
      across += std::abs(reduced(x, y + 1) - reduced(x, y));
    }
  EXPECT_LT(along, 0.5 * across) << "isotropic noise gives about 1";
  EXPECT_EQ(reduced(0, 0), 1.0f);
  EXPECT_THROW(line_integral_convolution(field, mask, 7, {.max_width = 8}), InputError);
}

}  // namespace
}  // namespace relievo
