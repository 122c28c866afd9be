// Segmentation: the automatic partition, segments.json written and read back, refused edits; the SVG
// writer and the polygon rasterizer.
#include "lineart/segmentation.h"

#include <gtest/gtest.h>

#include <fstream>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/report.h"
#include "helpers.h"
#include "lineart/direction_field.h"
#include "vector/polygon_raster.h"
#include "vector/svg_writer.h"

namespace relievo {
namespace {

struct Scene {
  CanvasResult canvas;
  EnhancedFrameBuffer frame;
  Segmentation segmentation;
};

// The cube with a vertex per face corner and flat normals: its edges are creases.
Mesh flat_cube() {
  const Mesh shared = test::make_cube(1.0f);
  Mesh cube;
  for (const glm::uvec3& t : shared.triangles) {
    const glm::vec3 a = shared.positions[t.x], b = shared.positions[t.y], c = shared.positions[t.z];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const unsigned base = unsigned(cube.positions.size());
    for (glm::vec3 p : {a, b, c}) cube.positions.push_back(p), cube.normals.push_back(n);
    cube.triangles.push_back({base, base + 1, base + 2});
  }
  cube.colors.assign(cube.positions.size(), glm::vec4(1.0f));
  return cube;
}

Scene cube_scene() {
  Scene s;
  const Mesh cube = flat_cube();
  CanvasParams params;
  params.width = 160;
  s.canvas = render_canvas(cube, params);
  s.frame = enhanced_frame_buffer(cube, s.canvas.canvas, s.canvas.camera, principal_curvatures(cube));
  Image<float> coherence;
  const Image<glm::vec2> field = filter_directions(s.frame.max_direction, Image<float>(160, 160, 1.0f),
                                                   s.frame.object_id, 2.0f, &coherence);
  SegmentParams segment;
  segment.min_area = 50;
  s.segmentation = segment_image(s.frame, field, coherence, segment);
  return s;
}

TEST(LineartSegments, CreasesSplitACubeIntoItsVisibleFaces) {
  const Scene s = cube_scene();
  // The default view (yaw 30°, pitch 15°) shows three faces of the cube.
  EXPECT_EQ(s.segmentation.regions.size(), 3u);
  for (const Region& r : s.segmentation.regions) {
    EXPECT_GT(r.area, 500u);
    EXPECT_GE(r.boundary.size(), 4u);
    const int x = int(r.backbone_seed.x), y = int(r.backbone_seed.y);
    EXPECT_EQ(s.segmentation.labels(x, y), int32_t(&r - s.segmentation.regions.data()));
  }
}

TEST(LineartSegments, WrittenSegmentsReadBackAsTheSameRegions) {
  const Scene s = cube_scene();
  const std::filesystem::path dir = test::output_dir("lineart_segments");
  write_json(dir / "segments.json", segments_json(s.segmentation, 160, 160));
  const Segmentation back = read_segments(dir / "segments.json", s.frame);
  ASSERT_EQ(back.regions.size(), s.segmentation.regions.size());
  size_t same = 0, covered = 0;
  for (size_t i = 0; i < back.labels.pixels.size(); ++i) {
    if (s.segmentation.labels.pixels[i] < 0) continue;
    ++covered;
    same += back.labels.pixels[i] == s.segmentation.labels.pixels[i];
  }
  EXPECT_GT(double(same), 0.97 * double(covered));
}

TEST(LineartSegments, RefusesMalformedFilesAndSeedsOutsideTheirRegion) {
  const Scene s = cube_scene();
  const std::filesystem::path dir = test::output_dir("lineart_segments_bad");
  std::ofstream(dir / "garbled.json") << "{\"regions\": [";
  EXPECT_THROW(read_segments(dir / "garbled.json", s.frame), InputError);
  nlohmann::json doc = segments_json(s.segmentation, 160, 160);
  doc["regions"][0]["backbone_seed"] = nlohmann::json::array({1.0, 1.0});  // background corner
  write_json(dir / "outside.json", doc);
  EXPECT_THROW(read_segments(dir / "outside.json", s.frame), InputError);
  doc = segments_json(s.segmentation, 160, 160);
  doc["width"] = 320;
  write_json(dir / "size.json", doc);
  EXPECT_THROW(read_segments(dir / "size.json", s.frame), InputError);
}

TEST(LineartVector, RasterizedPolygonsCoverTheirArea) {
  Image<float> image(40, 40, 1.0f);
  fill_polygon({{10.0f, 10.0f}, {30.0f, 10.0f}, {30.0f, 20.5f}, {10.0f, 20.5f}}, 0.0f, &image);
  double ink = 0.0;
  for (float v : image.pixels) ink += 1.0 - double(v);
  EXPECT_NEAR(ink, 20.0 * 10.5, 1e-3);
  EXPECT_FLOAT_EQ(image(15, 20), 0.5f);  // half a pixel covered
  // A stroke's outline keeps its width.
  const std::vector<glm::vec2> outline = stroke_outline({{{0.0f, 5.0f}, {10.0f, 5.0f}}, {2.0f, 2.0f}});
  ASSERT_EQ(outline.size(), 4u);
  EXPECT_FLOAT_EQ(std::abs(outline[0].y - outline[3].y), 2.0f);
}

TEST(LineartVector, SvgHasThePhysicalSizeAndOneGroupPerLayer) {
  Drawing drawing{
      100, 50, {{"region-0-hatches", {{{{1, 1}, {9, 1}, {9, 3}}, Ink::black}}}, {"silhouettes", {}}}};
  const std::string svg = svg_document(drawing, {150.0f});
  EXPECT_NE(svg.find("width=\"150.000mm\" height=\"75.000mm\" viewBox=\"0 0 100 50\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"region-0-hatches\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"silhouettes\""), std::string::npos);
  EXPECT_NE(svg.find("d=\"M1 1l8 0 0 2z\""), std::string::npos);
}

}  // namespace
}  // namespace relievo
