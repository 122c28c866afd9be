// LineartEditor: clicks and drags on the drawing become seed moves and cuts, undo restores, and what it
// saves reads back as the command reads --segments.
#include "view/lineart_editor.h"

#include <gtest/gtest.h>

namespace relievo::view {
namespace {

// A 120 × 80 canvas, covered where x < 100, one region: the rectangle [10, 90] × [10, 70].
LineartEditor rectangle_editor() {
  Image<int32_t> object_id(120, 80, -1);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 100; ++x) object_id(x, y) = 0;
  Segmentation s;
  Region r;
  r.boundary = {{10, 10}, {90, 10}, {90, 70}, {10, 70}};
  r.backbone_seed = {5, 5};  // outside: adopt moves it inside
  s.regions.push_back(r);
  LineartEditor editor;
  editor.adopt(s, object_id);
  return editor;
}

TEST(LineartEditor, AdoptPutsSeedsInsideTheirRegions) {
  const LineartEditor editor = rectangle_editor();
  ASSERT_TRUE(editor.ready());
  EXPECT_EQ(editor.size(), glm::ivec2(120, 80));
  const glm::vec2 seed = editor.segmentation().regions[0].backbone_seed;
  // The deepest pixels: the middle of the rectangle, 30 pixels from its long sides.
  EXPECT_GE(seed.x, 39.0f);
  EXPECT_LE(seed.x, 61.0f);
  EXPECT_NEAR(seed.y, 40.0f, 1.0f);
  EXPECT_FALSE(editor.edited());
}

TEST(LineartEditor, AClickMovesTheSeedAndAShiftClickAddsAKeyRib) {
  LineartEditor editor = rectangle_editor();
  const uint64_t start = editor.revision();
  editor.press({30.0f, 20.0f}, false, false);
  editor.move({31.0f, 21.0f});  // a wobble within the click radius
  EXPECT_TRUE(editor.release({31.0f, 21.0f}, 3.0f));
  EXPECT_EQ(editor.segmentation().regions[0].backbone_seed, glm::vec2(30.0f, 20.0f)) << "where it went down";
  editor.press({60.0f, 50.0f}, true, false);
  EXPECT_TRUE(editor.release({60.0f, 50.0f}, 3.0f));
  EXPECT_EQ(editor.segmentation().regions[0].key_rib_seeds.size(), 1u);
  editor.press({105.0f, 40.0f}, false, false);  // not covered: no region
  EXPECT_FALSE(editor.release({105.0f, 40.0f}, 3.0f));
  EXPECT_EQ(editor.revision(), start + 2);
  EXPECT_TRUE(editor.undo());
  EXPECT_TRUE(editor.segmentation().regions[0].key_rib_seeds.empty());
  EXPECT_TRUE(editor.undo());
  EXPECT_FALSE(editor.undo());
  EXPECT_FALSE(editor.edited());
}

TEST(LineartEditor, ADragAcrossCutsTheRegionAndTheResultReadsBack) {
  LineartEditor editor = rectangle_editor();
  editor.press({50.0f, 2.0f}, false, false);
  for (float y = 10.0f; y <= 78.0f; y += 4.0f) {
    editor.move({50.0f + 0.1f * y, y});
    if (y < 40.0f) {
      ASSERT_FALSE(editor.stroke().empty()) << "the stroke in progress is there to draw";
    }
  }
  EXPECT_TRUE(editor.release({57.8f, 78.0f}, 3.0f)) << editor.message();
  ASSERT_EQ(editor.segmentation().regions.size(), 2u);
  EXPECT_TRUE(editor.stroke().empty());
  size_t total = 0;
  for (const Region& r : editor.segmentation().regions) {
    EXPECT_GT(r.area, 1500u);
    total += r.area;
  }
  EXPECT_EQ(total, 80u * 60u);
  EnhancedFrameBuffer frame;
  frame.width = 120;
  frame.height = 80;
  frame.object_id = Image<int32_t>(120, 80, 0);
  for (int y = 0; y < 80; ++y)
    for (int x = 100; x < 120; ++x) frame.object_id(x, y) = -1;
  const Segmentation back = edited_segmentation(parse_segments(editor.segments_json(), "edited"), frame);
  EXPECT_EQ(back.labels.pixels, editor.segmentation().labels.pixels);
}

}  // namespace
}  // namespace relievo::view
