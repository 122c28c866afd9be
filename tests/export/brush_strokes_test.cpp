// The painting style's strokes on the bundled model (Spot, yaw 150), measured as a painter would look at
// them: how elongated the stroke groups are, how strongly the fine relief runs along the strokes, and
// whether the picture stays the same from one resolution to another.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "compose/bake.h"
#include "compose/compose.h"
#include "compose/relief_anisotropy.h"
#include "export/generate_params.h"
#include "mesh/load.h"
#include "relief/build_meshes.h"
#include "strokes/group_shape.h"
#include "strokes/make_strokes.h"

namespace relievo {
namespace {

struct Painting {
  StrokeSet strokes;
  GroupShapeStats shapes;
  ReliefAnisotropy anisotropy;
  BakeReport maps;
};

Painting paint_spot(Style style, int size) {
  static const LoadedMesh spot = load_mesh(std::string(RELIEVO_SOURCE_DIR) + "/models/spot.ply");
  GenerateParams params = style_preset(style);
  params.canvas.width = size;
  params.canvas.framing.yaw_degrees = 150.0f;
  resolve_lengths(&params);
  Painting p;
  const CanvasResult canvas = render_canvas(spot.mesh, params.canvas);
  p.strokes = make_strokes(canvas.canvas, params.strokes, params.seed);
  p.shapes = group_shape_stats(p.strokes.strokes, p.strokes.groups, size);
  const MeshingResult meshed =
      build_stroke_meshes(p.strokes.strokes, p.strokes.groups, size, size, params.relief, style);
  const Relief composed = compose(meshed.meshes, {size, size}, params.compose);
  const ReliefMaps maps = bake(composed, params.bake);
  Image<float> height(maps.height.width, maps.height.height);
  for (int j = 0; j < height.height; ++j)
    for (int i = 0; i < height.width; ++i) height(i, j) = maps.height_at(i, j);
  p.anisotropy = relief_anisotropy(height, composed.direction, maps.painted);
  p.maps = maps.report;
  return p;
}

TEST(BrushStrokes, OilGroupsAreElongatedAndCarryBristleRidges) {
  const Painting p = paint_spot(Style::oil, 1024);
  std::printf("oil 1024: %zu groups, median length %.4f, width %.4f canvas widths, aspect %.2f; fine relief "
              "across / along %.2f over %zu px\n",
              p.shapes.groups, p.shapes.median_length, p.shapes.median_width, p.shapes.median_aspect,
              p.anisotropy.ratio(), p.anisotropy.pixels);
  EXPECT_GE(p.shapes.median_length, 0.03f);
  EXPECT_GE(p.shapes.median_aspect, 2.5f);
  EXPECT_GE(p.anisotropy.ratio(), 1.6);
}

// Every length of a job is a fraction of the canvas width, so a canvas four times wider paints the same
// picture: as many groups and the same heights (Table 3's mean and max) within 15 %.
TEST(BrushStrokes, TheSameJobAt512And2048PixelsIsTheSamePicture) {
  const Painting small = paint_spot(Style::oil, 512), large = paint_spot(Style::oil, 2048);
  std::printf("512: %zu groups, height mean %.5f max %.5f; 2048: %zu groups, mean %.5f max %.5f\n",
              small.strokes.groups.size(), small.maps.height_mean, small.maps.height_max,
              large.strokes.groups.size(), large.maps.height_mean, large.maps.height_max);
  const auto near = [](double a, double b) { return std::abs(a - b) <= 0.15 * std::max(a, b); };
  EXPECT_TRUE(near(double(small.strokes.groups.size()), double(large.strokes.groups.size())));
  EXPECT_TRUE(near(small.maps.height_mean, large.maps.height_mean));
  EXPECT_TRUE(near(small.maps.height_max, large.maps.height_max));
}

}  // namespace
}  // namespace relievo
