// Fishbones and tone mapping: ribs along the maximum curvature, the blend of key-ribs, the bit-reversed
// drawing order, the tone of a lit sphere and where cross hatches go.
#include "lineart/fishbone.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "canvas/render_canvas.h"
#include "core/png.h"
#include "helpers.h"
#include "lineart/direction_field.h"
#include "lineart/lineart.h"
#include "lineart/tone_map.h"
#include "vector/polygon_raster.h"

namespace relievo {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// An open cylinder about the y axis, radius 1, from y = -2 to 2, outward normals.
Mesh make_cylinder(int segments = 96, int rings = 48) {
  Mesh m;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * kPi * float(s) / float(segments);
      m.positions.push_back({std::cos(a), -2.0f + 4.0f * float(r) / float(rings), -std::sin(a)});
      m.normals.push_back({std::cos(a), 0.0f, -std::sin(a)});
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const unsigned a = unsigned(r * segments + s), b = unsigned(r * segments + (s + 1) % segments);
      const unsigned c = a + unsigned(segments), d = b + unsigned(segments);
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  m.colors.assign(m.positions.size(), glm::vec4(1.0f));
  return m;
}

LineartResult draw(const Mesh& mesh, int size, const LineartParams& params,
                   CanvasResult* canvas_out = nullptr) {
  CanvasParams canvas;
  canvas.width = size;
  canvas.framing.yaw_degrees = 0.0f;
  canvas.framing.pitch_degrees = 0.0f;
  const CanvasResult canvas_result = render_canvas(mesh, canvas);
  StageTimer timer;
  LineartResult result = render_lineart(mesh, canvas_result, params, 1, timer);
  if (canvas_out) *canvas_out = canvas_result;
  return result;
}

// The exact direction of maximum curvature of the cylinder (around its axis) at pixel p, projected:
// the surface point from the canvas depth, its circumferential tangent, the projection's derivative.
glm::vec2 true_max_direction(const CanvasResult& canvas, glm::vec2 p) {
  const Camera& camera = canvas.camera;
  const float depth = canvas.canvas.depth(int(p.x), int(p.y));
  const float tan_half = std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
  const glm::vec2 ndc(2.0f * p.x / float(camera.width) - 1.0f, 1.0f - 2.0f * p.y / float(camera.height));
  const glm::vec4 view_point(ndc.x * depth * tan_half * camera.aspect(), ndc.y * depth * tan_half, -depth,
                             1.0f);
  const glm::vec3 q = glm::vec3(glm::inverse(camera.view()) * view_point);
  const glm::vec3 tangent = glm::normalize(glm::vec3(q.z, 0.0f, -q.x));
  const glm::mat4 vp = camera.view_projection();
  const glm::vec4 c = vp * glm::vec4(q, 1.0f), dc = vp * glm::vec4(tangent, 0.0f);
  const glm::vec2 dndc = (glm::vec2(dc) * c.w - glm::vec2(c) * dc.w) / (c.w * c.w);
  return glm::normalize(glm::vec2(dndc.x * float(camera.width), -dndc.y * float(camera.height)));
}

TEST(LineartFishbone, RibsFollowTheMaximumCurvatureOnACylinder) {
  CanvasResult canvas;
  const LineartResult art = draw(make_cylinder(), 256, LineartParams{}, &canvas);
  size_t segments = 0, aligned = 0;
  const float tolerance = std::cos(5.0f * kPi / 180.0f);
  for (const Fishbone& fish : art.fishbones)
    for (const Rib& rib : fish.ribs) {
      const std::vector<glm::vec2> line = rib.polyline();
      for (size_t i = 1; i < line.size(); ++i) {
        const glm::vec2 mid = 0.5f * (line[i] + line[i - 1]);
        if (!canvas.canvas.covered(int(mid.x), int(mid.y))) continue;
        ++segments;
        if (std::abs(glm::dot(glm::normalize(line[i] - line[i - 1]), true_max_direction(canvas, mid))) >=
            tolerance)
          ++aligned;
      }
    }
  ASSERT_GT(segments, 1000u);
  EXPECT_GE(double(aligned), 0.95 * double(segments)) << aligned << " of " << segments;
  write_png(test::output_dir("lineart_cylinder") / "lineart.png", grey8(rasterize_drawing(art.drawing)));
}

// A smoothly turning field: directions at angle 0.004·x radians.
Image<glm::vec2> turning_field(int w, int h) {
  Image<glm::vec2> field(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float a = 0.004f * float(x) + 0.002f * float(y);
      field(x, y) = {std::cos(a + kPi / 2.0f), std::sin(a + kPi / 2.0f)};
    }
  return field;
}

TEST(LineartFishbone, BlendedRibsEqualTheKeyRibsAtBothEnds) {
  const Image<glm::vec2> field = turning_field(200, 200);
  const Image<int32_t> labels(200, 200, 0);
  const TraceDomain domain{&labels, 0};
  const Rib a = trace_rib(field, domain, {60.5f, 100.5f}, {0.0f, 1.0f}, 2.0f, 200);
  const Rib b = trace_rib(field, domain, {140.5f, 100.5f}, {0.0f, 1.0f}, 2.0f, 200);
  ASSERT_GT(a.forward.size(), 10u);
  ASSERT_GT(b.backward.size(), 10u);
  const RibShape sa = rib_shape(a), sb = rib_shape(b);
  for (const auto& [t, key] : {std::pair{0.0f, &a}, std::pair{1.0f, &b}}) {
    const Rib blended = build_rib(blend_ribs(sa, sb, t), key->origin, 2.0f, domain, 0);
    ASSERT_EQ(blended.forward.size(), key->forward.size());
    ASSERT_EQ(blended.backward.size(), key->backward.size());
    for (size_t i = 0; i < key->forward.size(); ++i)
      EXPECT_LT(glm::length(blended.forward[i] - key->forward[i]), 1e-3f);
    for (size_t i = 0; i < key->backward.size(); ++i)
      EXPECT_LT(glm::length(blended.backward[i] - key->backward[i]), 1e-3f);
  }
  // Half way, the first edge points half way between the two key-ribs' first edges.
  const RibShape mid = blend_ribs(sa, sb, 0.5f);
  const float angle_a = std::atan2(sa.first_edge.y, sa.first_edge.x),
              angle_b = std::atan2(sb.first_edge.y, sb.first_edge.x);
  EXPECT_NEAR(std::atan2(mid.first_edge.y, mid.first_edge.x), 0.5f * (angle_a + angle_b), 1e-4f);
}

TEST(LineartToneMap, BitReversedOrderIsThePapersLevels) {
  EXPECT_EQ(bit_reversed_order(8), (std::vector<size_t>{0, 4, 2, 6, 1, 5, 3, 7}));
  std::vector<size_t> order = bit_reversed_order(13);
  ASSERT_EQ(order.size(), 13u);
  // Even lines first, then 4i + 1, then 8i + 3, … : every index once.
  EXPECT_EQ(std::set<size_t>(order.begin(), order.end()).size(), 13u);
  for (size_t j = 0; j < 7; ++j) EXPECT_EQ(order[j] % 2, 0u);
}

// The heights at a column (rib vertex `vertex`) of the lines that stay visible in black after every
// line's white band and black core were painted there in drawing order: a line survives where at
// least half a pixel of its core is left.
std::vector<float> survivors_at(const HatchStrokes& strokes, size_t vertex) {
  const int samples = 4000;
  std::vector<int> owner(size_t(samples), -1);  // drawing position of the core seen there, -1 for white
  float lo = 1e9f, hi = -1e9f;
  for (const StrokePath& s : strokes.bands)
    lo = std::min(lo, s.points[vertex].y), hi = std::max(hi, s.points[vertex].y);
  lo -= 10.0f, hi += 10.0f;
  for (size_t i = 0; i < strokes.bands.size(); ++i) {
    const float y = strokes.bands[i].points[vertex].y;
    const float band = strokes.bands[i].widths[vertex] / 2.0f, core = strokes.cores[i].widths[vertex] / 2.0f;
    for (int k = 0; k < samples; ++k) {
      const float v = lo + (hi - lo) * float(k) / float(samples);
      if (std::abs(v - y) <= core)
        owner[size_t(k)] = int(i);
      else if (std::abs(v - y) <= band)
        owner[size_t(k)] = -1;
    }
  }
  std::vector<int> visible(strokes.bands.size(), 0);
  for (int o : owner)
    if (o >= 0) ++visible[size_t(o)];
  std::vector<float> heights;
  const float per_pixel = float(samples) / (hi - lo);
  for (size_t i = 0; i < visible.size(); ++i)
    if (float(visible[i]) >= 0.5f * per_pixel) heights.push_back(strokes.bands[i].points[vertex].y);
  return heights;
}

// Variance of the distances (pixels) between neighbouring survivors, the fan's outermost lines counting
// as ends: a band of suppressed lines is one large gap.
double gap_variance(std::vector<float> heights, const HatchStrokes& strokes, size_t vertex) {
  float lo = 1e9f, hi = -1e9f;
  for (const StrokePath& s : strokes.bands)
    lo = std::min(lo, s.points[vertex].y), hi = std::max(hi, s.points[vertex].y);
  heights.push_back(lo);
  heights.push_back(hi);
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  std::vector<double> gaps;
  for (size_t i = 1; i < heights.size(); ++i) gaps.push_back(double(heights[i] - heights[i - 1]));
  double mean = 0.0, var = 0.0;
  for (double g : gaps) mean += g / double(gaps.size());
  for (double g : gaps) var += (g - mean) * (g - mean) / double(gaps.size());
  return var;
}

TEST(LineartToneMap, BitReversedOrderSpreadsTheSurvivorsOfConvergingLines) {
  // 64 straight ribs 6 px apart at x = 0, converging unevenly: at x = 300 from 0.8 px apart (line 0) to
  // 5.8 px apart (line 63), under mid grey.
  Fishbone fan;
  const int lines = 64;
  for (int l = 0; l < lines; ++l) {
    Rib rib;
    const float y0 = 6.0f * float(l), y1 = 0.8f * float(l) + 0.04f * float(l * l);
    rib.origin = {0.0f, y0};
    for (int k = 1; k <= 150; ++k)
      rib.forward.push_back({2.0f * float(k), y0 + (y1 - y0) * float(k) / 150.0f});
    fan.ribs.push_back(rib);
    fan.backbone.push_back(rib.origin);
  }
  const Image<float> grey(400, 400, 0.5f);
  ToneParams params;
  params.width = 6.0f;
  params.cross_hatches = false;
  std::vector<size_t> sequential(lines);
  for (int i = 0; i < lines; ++i) sequential[size_t(i)] = size_t(i);
  const HatchStrokes top_down = tone_map(fan, grey, params, sequential);
  const HatchStrokes spread = tone_map(fan, grey, params, bit_reversed_order(lines));
  const std::vector<float> top_down_survivors = survivors_at(top_down, 149),
                           spread_survivors = survivors_at(spread, 149);
  ASSERT_GT(top_down_survivors.size(), 4u);
  ASSERT_GT(spread_survivors.size(), 4u);
  const double v_spread = gap_variance(spread_survivors, spread, 149);
  const double v_top_down = gap_variance(top_down_survivors, top_down, 149);
  EXPECT_LT(v_spread, 0.25 * v_top_down) << v_spread << " vs " << v_top_down;
}

TEST(LineartToneMap, CrossHatchesOnlyWhereTheShadeIsBelowCMin) {
  // Horizontal ribs over a shade rising from black at the left to white at the right.
  Fishbone fish;
  for (int l = 0; l < 40; ++l) {
    Rib rib;
    rib.origin = {100.0f, 10.0f + 5.0f * float(l)};
    for (int k = 1; k <= 38; ++k) rib.forward.push_back(rib.origin + glm::vec2(2.5f * float(k), 0.0f));
    for (int k = 1; k <= 38; ++k) rib.backward.push_back(rib.origin - glm::vec2(2.5f * float(k), 0.0f));
    fish.ribs.push_back(rib);
    fish.backbone.push_back(rib.origin);
  }
  Image<float> shade(200, 220);
  for (int y = 0; y < 220; ++y)
    for (int x = 0; x < 200; ++x) shade(x, y) = float(x) / 200.0f;
  ToneParams params;
  params.c_min = 0.3f;
  const HatchStrokes strokes = tone_map(fish, shade, params, bit_reversed_order(fish.ribs.size()));
  ASSERT_FALSE(strokes.cross.empty());
  float rightmost = 0.0f;
  for (const StrokePath& s : strokes.cross)
    for (size_t i = 0; i < s.points.size(); ++i) {
      ASSERT_GT(s.widths[i], 0.0f);
      EXPECT_LT(sample_bilinear(shade, s.points[i]), params.c_min);
      rightmost = std::max(rightmost, s.points[i].x);
    }
  EXPECT_GT(rightmost, 0.8f * params.c_min * 200.0f);  // they reach most of the dark part
}

TEST(LineartToneMap, ALitSphereDrawnAndBlurredMatchesTheClampedTone) {
  LineartParams params;
  params.spacing = 0.016f;
  params.cross_hatches = false;
  params.silhouette_width = 0.0f;
  CanvasResult canvas;
  const LineartResult art = draw(test::make_sphere(1.0f, 64, 128), 320, params, &canvas);
  const float spacing = params.spacing * 320.0f;
  const Image<float> drawn = box_gaussian_blur(rasterize_drawing(art.drawing), spacing);
  Image<float> target(320, 320, 1.0f);
  for (size_t i = 0; i < target.pixels.size(); ++i)
    if (canvas.canvas.object_id.pixels[i] != kBackground)
      target.pixels[i] = std::clamp(canvas.canvas.shade.pixels[i].x, params.c_min, params.c_max);
  target = box_gaussian_blur(target, spacing);
  double error = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < target.pixels.size(); ++i)
    if (canvas.canvas.object_id.pixels[i] != kBackground &&
        canvas.canvas.silhouette_distance.pixels[i] > 3.0f * spacing) {
      error += std::abs(double(drawn.pixels[i]) - double(target.pixels[i]));
      ++count;
    }
  ASSERT_GT(count, 20000u);
  EXPECT_LT(error / double(count), 0.08);
}

}  // namespace
}  // namespace relievo
