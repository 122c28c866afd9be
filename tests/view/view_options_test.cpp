#include "view/view_options.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "view/frame_times.h"

namespace relievo::view {
namespace {

TEST(ViewOptions, ParsesModes) {
  EXPECT_EQ(parse_mode("model"), ViewMode::model);
  EXPECT_EQ(parse_mode("relief"), ViewMode::relief);
  EXPECT_EQ(parse_mode("mesh"), ViewMode::mesh);
  EXPECT_EQ(parse_mode("strokes"), ViewMode::strokes);
  EXPECT_EQ(parse_mode("lineart"), ViewMode::lineart);
  for (ViewMode m : {ViewMode::model, ViewMode::relief, ViewMode::mesh, ViewMode::strokes, ViewMode::lineart})
    EXPECT_EQ(parse_mode(mode_name(m)), m);
  EXPECT_THROW(parse_mode("Relief"), UsageError);
  EXPECT_THROW(parse_mode(""), UsageError);
}

TEST(ViewOptions, ChoiceNamesParseBack) {
  for (const std::string& name : mode_names()) EXPECT_EQ(mode_name(parse_mode(name)), name);
  EXPECT_EQ(mode_names().size(), 5u);
  std::vector<ModelShading> shadings;
  for (const auto& [name, shading] : shading_choices()) shadings.push_back(shading);
  EXPECT_EQ(shadings, (std::vector<ModelShading>{ModelShading::toon, ModelShading::lambert,
                                                 ModelShading::vertex_colors}));
}

TEST(ViewOptions, ParsesSizes) {
  EXPECT_EQ(parse_size("800x600"), glm::ivec2(800, 600));
  for (const char* bad : {"800", "800x", "x600", "8x600", "800x99999", "800x600x2", "-800x600", "80.5x600"})
    EXPECT_THROW(parse_size(bad), UsageError) << bad;
}

TEST(ViewOptions, ParsesBrushes) {
  const BrushSettings defaults{0.15f, 0.5f, BrushMode::add};
  const BrushSettings erase = parse_brush("erase", defaults);
  EXPECT_EQ(erase.mode, BrushMode::erase);
  EXPECT_EQ(erase.radius, 0.15f);
  const BrushSettings smooth = parse_brush("smooth,0.3,1", defaults);
  EXPECT_EQ(smooth.mode, BrushMode::smooth);
  EXPECT_EQ(smooth.radius, 0.3f);
  EXPECT_EQ(smooth.strength, 1.0f);
  for (const char* bad : {"", "paint", "add,", "add,0", "add,-1", "add,0.2,2", "add,0.2,0.5,1", "add,x"})
    EXPECT_THROW(parse_brush(bad, defaults), UsageError) << bad;
  EXPECT_EQ(parse_point("12.5,7"), glm::vec2(12.5f, 7.0f));
  EXPECT_THROW(parse_point("12"), UsageError);
}

TEST(ViewOptions, ParsesMouseGestures) {
  const MouseGesture click = parse_mouse("click:10,20.5");
  EXPECT_FALSE(click.drag);
  EXPECT_FALSE(click.shift);
  EXPECT_EQ(click.points, std::vector<glm::vec2>{glm::vec2(10.0f, 20.5f)});
  EXPECT_TRUE(parse_mouse("shift-click:1,2").shift);
  EXPECT_TRUE(parse_mouse("ctrl-click:1,2").control);
  const MouseGesture drag = parse_mouse("drag:0,0;5,5;10,0");
  EXPECT_TRUE(drag.drag);
  EXPECT_EQ(drag.points.size(), 3u);
  for (const char* bad :
       {"", "click", "click:", "click:1", "click:1,2;3,4", "drag:1,2", "tap:1,2", "drag:1,2;x"})
    EXPECT_THROW(parse_mouse(bad), UsageError) << bad;
}

TEST(ViewOptions, AutomationDefaults) {
  ViewOptions options;
  EXPECT_FALSE(options.automated());
  options.screenshot = "a.png";
  EXPECT_TRUE(options.automated());
  EXPECT_EQ(options.frame_count(), 1);
  options.frames = 30;
  EXPECT_EQ(options.frame_count(), 30);
}

TEST(FrameTimes, Median) {
  FrameTimes t;
  EXPECT_EQ(t.median_ms(), 0.0);
  for (double v : {5.0, 1.0, 9.0}) t.add(v);
  EXPECT_EQ(t.median_ms(), 5.0);
  t.add(7.0);
  EXPECT_EQ(t.median_ms(), 6.0);
  EXPECT_EQ(t.ms.front(), 5.0) << "frames stay in order";
}

}  // namespace
}  // namespace relievo::view
