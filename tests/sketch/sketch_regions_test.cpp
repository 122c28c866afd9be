// Per-region settings: a label image and a list of SketchRegion give each part of the picture its own
// pencil, cell size and stroke count; pixels labelled -1 use the defaults.
#include <gtest/gtest.h>

#include "core/error.h"
#include "sketch/sketch.h"

namespace relievo {
namespace {

// A grey picture with a dark disc, labelled: left half region 0, right half the default region.
SketchInput two_regions() {
  SketchInput input;
  input.luminance = Image<float>(240, 160, 0.5f);
  input.labels = Image<int32_t>(240, 160, -1);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 240; ++x) {
      if ((x - 120) * (x - 120) + (y - 80) * (y - 80) < 50 * 50) input.luminance(x, y) = 0.2f;
      if (x < 120) input.labels(x, y) = 0;
    }
  SketchRegion left;
  left.name = "left";
  left.pencil = "6B";
  left.cell_size = 15.0f;
  input.regions = {left};
  return input;
}

TEST(SketchRegions, EachRegionDrawsWithItsOwnPencilAndCells) {
  SketchParams params;
  params.defaults.pencil = "2H";
  const SketchInput input = two_regions();
  const SketchResult sketch = render_sketch(input, params, 3);
  size_t left = 0, right = 0;
  for (size_t k = 0; k < sketch.strokes.size(); ++k) {
    const SketchStroke& s = sketch.strokes[k];
    if (s.region == 0) {
      EXPECT_EQ(sketch.inks[k].grade, *pencil_grade("6B"));
      ++left;
    } else {
      EXPECT_EQ(s.region, -1);
      EXPECT_EQ(sketch.inks[k].grade, *pencil_grade("2H"));
      ++right;
    }
  }
  EXPECT_GT(left, 0u);
  EXPECT_GT(right, 0u);
  // Finer cells on the left: (120/15)·(160/15 rounded up) = 8·11 bottom cells, the right 5·7.
  EXPECT_EQ(sketch.counts.paths.bottom_cells, 8u * 11u + 5u * 7u);
}

TEST(SketchRegions, ARegionWithoutDensityGetsNoInterpolatedStrokes) {
  SketchInput input = two_regions();
  input.regions[0].density = 0.0f;
  const SketchResult sketch = render_sketch(input, SketchParams{}, 3);
  size_t interpolated_left = 0;
  for (const SketchStroke& s : sketch.strokes) interpolated_left += s.region == 0 && !s.representative;
  EXPECT_EQ(interpolated_left, 0u);
  input.labels(3, 3) = 7;  // no such region
  EXPECT_THROW(render_sketch(input, SketchParams{}, 3), InputError);
}

}  // namespace
}  // namespace relievo
