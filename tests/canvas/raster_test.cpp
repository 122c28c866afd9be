// The rasterizer: fill rule (no gaps, no double coverage), culling, depth test, perspective-correct
// barycentrics and near-plane clipping.
#include "canvas/raster.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "canvas/camera.h"
#include "core/rng.h"
#include "helpers.h"

namespace relievo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

ScreenVertex at(float x, float y) { return ScreenVertex{{x, y}, 0.5f, 1.0f}; }

RasterOptions counting() {
  RasterOptions options;
  options.cull = CullMode::none;
  options.depth_test = DepthTest::always;
  options.depth_write = false;
  return options;
}

// Rasterizes pixel-space triangles and counts fragments per pixel.
Image<int> coverage(int w, int h, const std::vector<std::array<ScreenVertex, 3>>& triangles) {
  Image<float> depth(w, h, kInf);
  Image<int> count(w, h, 0);
  for (const auto& t : triangles)
    rasterize_screen_triangle(t, depth, counting(), [&](const Fragment& f) { ++count(f.x, f.y); });
  return count;
}

// Signed distance (pixels) of p from the nearest edge of t: positive inside, negative outside.
float inside_distance(glm::vec2 p, const std::array<ScreenVertex, 3>& t) {
  const auto cross = [](glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; };
  const float orientation = cross(t[1].pixel - t[0].pixel, t[2].pixel - t[0].pixel) > 0 ? 1.0f : -1.0f;
  float d = 1e30f;
  for (int i = 0; i < 3; ++i) {
    const glm::vec2 a = t[size_t(i)].pixel, b = t[size_t((i + 1) % 3)].pixel;
    d = std::min(d, orientation * cross(glm::normalize(b - a), p - a));
  }
  return d;
}

TEST(Raster, TwoTrianglesSharingAnEdgeCoverEachPixelOnce) {
  // A square whose diagonal runs exactly through pixel centres, and whose sides lie on pixel edges.
  const std::vector<std::array<ScreenVertex, 3>> square = {{at(2, 2), at(18, 2), at(18, 18)},
                                                           {at(2, 2), at(18, 18), at(2, 18)}};
  const Image<int> count = coverage(20, 20, square);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const bool inside = x >= 2 && x < 18 && y >= 2 && y < 18;
      EXPECT_EQ(count(x, y), inside ? 1 : 0) << "pixel " << x << "," << y;
    }
}

TEST(Raster, FanAroundAPixelCentreCoversItOnce) {
  // Eight triangles around a vertex placed exactly on a pixel centre, outer ring on pixel centres too.
  const glm::vec2 c(10.5f, 10.5f);
  std::vector<std::array<ScreenVertex, 3>> fan;
  const glm::vec2 ring[8] = {{4, 0}, {4, 4}, {0, 4}, {-4, 4}, {-4, 0}, {-4, -4}, {0, -4}, {4, -4}};
  for (int i = 0; i < 8; ++i) {
    const glm::vec2 a = c + ring[i], b = c + ring[(i + 1) % 8];
    fan.push_back({at(c.x, c.y), at(a.x, a.y), at(b.x, b.y)});
  }
  const Image<int> count = coverage(21, 21, fan);
  EXPECT_EQ(count(10, 10), 1);
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x) EXPECT_LE(count(x, y), 1) << "pixel " << x << "," << y;
  // Interior of the octagon's square part: every pixel exactly once.
  for (int y = 7; y <= 13; ++y)
    for (int x = 7; x <= 13; ++x) EXPECT_EQ(count(x, y), 1) << "pixel " << x << "," << y;
}

TEST(Raster, JitteredTriangulationHasNoGapAndNoOverlap) {
  // A grid of random vertices (many on exact pixel centres and edges) triangulating [0, 64)²: every pixel
  // centre lies in exactly one triangle, whatever ties the fill rule has to break.
  Rng rng(7, 1);
  const int n = 16, size = 64;
  std::vector<glm::vec2> grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      glm::vec2 p(float(i * size / n), float(j * size / n));
      if (i > 0 && i < n && j > 0 && j < n) {
        // Half-pixel steps make centre and edge ties frequent; some vertices get a fine offset instead.
        const float step = rng.below(3) == 0 ? 1.0f / 64.0f : 0.5f;
        p += step * glm::vec2(float(int(rng.below(5)) - 2), float(int(rng.below(5)) - 2));
      }
      grid.push_back(p);
    }
  std::vector<std::array<ScreenVertex, 3>> triangles;
  const auto v = [&](int i, int j) { const glm::vec2 p = grid[size_t(j * (n + 1) + i)]; return at(p.x, p.y); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool flip = rng.below(2) == 1;  // both diagonals and both windings
      if (flip) {
        triangles.push_back({v(i, j), v(i + 1, j), v(i, j + 1)});
        triangles.push_back({v(i + 1, j + 1), v(i, j + 1), v(i + 1, j)});
      } else {
        triangles.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
        triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
      }
    }
  const Image<int> count = coverage(size + 4, size + 4, triangles);
  for (int y = 0; y < size + 4; ++y)
    for (int x = 0; x < size + 4; ++x)
      ASSERT_EQ(count(x, y), x < size && y < size ? 1 : 0) << "pixel " << x << "," << y;
}

TEST(Raster, CoverageMatchesPixelCentresInside) {
  Rng rng(11, 2);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<ScreenVertex, 3> t;
    for (auto& v : t) v = at(rng.uniform(-5.0f, 45.0f), rng.uniform(-5.0f, 45.0f));
    const Image<int> count = coverage(40, 40, {t});
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
        // Snapping to 1/256 pixel moves edges by less than 0.003 pixel; closer centres may go either way.
        const float d = inside_distance(p, t);
        if (d > 0.003f) {
          EXPECT_EQ(count(x, y), 1) << x << "," << y;
        } else if (d < -0.003f) {
          EXPECT_EQ(count(x, y), 0) << x << "," << y;
        }
      }
  }
}

TEST(Raster, CullsByNdcWinding) {
  // Counter-clockwise in NDC (y up) is clockwise in pixel space (y down): front.
  const std::array<ScreenVertex, 3> front = {at(2, 2), at(2, 12), at(12, 2)};
  const std::array<ScreenVertex, 3> back = {at(2, 2), at(12, 2), at(2, 12)};
  Image<float> depth(16, 16, kInf);
  RasterOptions options;
  options.cull = CullMode::back;
  int fragments = 0;
  const auto count = [&](const Fragment&) { ++fragments; };
  EXPECT_EQ(rasterize_screen_triangle(front, depth, options, count), RasterOutcome::drawn);
  EXPECT_GT(fragments, 0);
  EXPECT_EQ(rasterize_screen_triangle(back, depth, options, count), RasterOutcome::culled);
  options.cull = CullMode::front;
  EXPECT_EQ(rasterize_screen_triangle(front, depth, options, count), RasterOutcome::culled);
  // The clip-space test agrees with the pixel-space one.
  const std::array<glm::vec4, 3> clip_front = {glm::vec4(-0.5f, -0.5f, 0, 1), glm::vec4(0.5f, -0.5f, 0, 1),
                                               glm::vec4(0, 0.5f, 0, 1)};
  EXPECT_TRUE(raster_detail::front_facing(clip_front));
  options.cull = CullMode::back;
  EXPECT_EQ(rasterize_triangle(clip_front, depth, options, count), RasterOutcome::drawn);
  EXPECT_EQ(rasterize_triangle({clip_front[0], clip_front[2], clip_front[1]}, depth, options, count),
            RasterOutcome::culled);
}

TEST(Raster, DegenerateAndOffscreenTriangles) {
  Image<float> depth(8, 8, kInf);
  const auto none = [](const Fragment&) { FAIL() << "no fragment expected"; };
  EXPECT_EQ(rasterize_screen_triangle({at(1, 1), at(5, 5), at(3, 3)}, depth, counting(), none),
            RasterOutcome::degenerate);
  EXPECT_EQ(rasterize_screen_triangle({at(20, 1), at(25, 5), at(30, 1)}, depth, counting(), none),
            RasterOutcome::clipped);
  // A sliver between two rows of pixel centres is drawn but covers nothing.
  EXPECT_EQ(rasterize_screen_triangle({at(1, 2.6f), at(7, 2.7f), at(1, 2.8f)}, depth, counting(), none),
            RasterOutcome::drawn);
}

TEST(Raster, DepthTestKeepsTheNearestAndDiscardSkipsTheWrite) {
  Image<float> depth(8, 8, kInf);
  Image<int> owner(8, 8, -1);
  RasterOptions options;
  options.cull = CullMode::none;
  const auto quad = [](float z) {
    return std::array<ScreenVertex, 3>{ScreenVertex{{0, 0}, z, 1}, ScreenVertex{{16, 0}, z, 1},
                                       ScreenVertex{{0, 16}, z, 1}};
  };
  rasterize_screen_triangle(quad(0.6f), depth, options, [&](const Fragment& f) { owner(f.x, f.y) = 0; });
  rasterize_screen_triangle(quad(0.4f), depth, options, [&](const Fragment& f) { owner(f.x, f.y) = 1; });
  rasterize_screen_triangle(quad(0.5f), depth, options, [&](const Fragment& f) { owner(f.x, f.y) = 2; });
  rasterize_screen_triangle(quad(0.1f), depth, options, [&](const Fragment&) { return false; });
  EXPECT_EQ(owner(1, 1), 1);
  EXPECT_FLOAT_EQ(depth(1, 1), 0.4f);
}

// A plane slanted in depth: the perspective-correct weights reproduce an attribute that is linear on the
// surface (here its model-space x), which an affine (screen-linear) interpolation would not.
TEST(Raster, PerspectiveCorrectInterpolationOnASlantedQuad) {
  Camera camera;
  camera.eye = {0, 0, 2};
  camera.width = camera.height = 128;
  camera.fov_y_degrees = 60;
  // Quad from z = 0.5 (near) to z = -6 (far), x in [-1, 1].
  const glm::vec3 corner[4] = {{-1, -0.6f, 0.5f}, {1, -0.6f, 0.5f}, {1, 0.3f, -6.0f}, {-1, 0.3f, -6.0f}};
  const glm::mat4 vp = camera.view_projection();
  Image<float> depth(128, 128, kInf);
  RasterOptions options;
  options.cull = CullMode::none;
  double worst = 0.0, worst_affine = 0.0;
  int fragments = 0;
  const glm::uvec3 tris[2] = {{0, 1, 2}, {0, 2, 3}};
  for (const glm::uvec3& t : tris) {
    const std::array<glm::vec4, 3> clip = {vp * glm::vec4(corner[t.x], 1), vp * glm::vec4(corner[t.y], 1),
                                           vp * glm::vec4(corner[t.z], 1)};
    const glm::vec3 depth_attr(corner[t.x].z, corner[t.y].z, corner[t.z].z);
    rasterize_triangle(clip, depth, options, [&](const Fragment& f) {
      ++fragments;
      // The analytic surface point under the pixel centre: intersect the view ray with the quad's plane.
      const glm::vec4 ndc_near((float(f.x) + 0.5f) / 64.0f - 1.0f, 1.0f - (float(f.y) + 0.5f) / 64.0f, -1, 1);
      glm::vec4 far_point = glm::inverse(vp) * glm::vec4(glm::vec2(ndc_near), 1, 1);
      glm::vec4 near_point = glm::inverse(vp) * ndc_near;
      const glm::vec3 a = glm::vec3(near_point) / near_point.w, b = glm::vec3(far_point) / far_point.w;
      const glm::vec3 n = glm::cross(corner[1] - corner[0], corner[3] - corner[0]);
      const float s = glm::dot(corner[0] - a, n) / glm::dot(b - a, n);
      const float z_exact = (a + s * (b - a)).z;
      worst = std::max(worst, double(std::abs(glm::dot(f.barycentric, depth_attr) - z_exact)));
      // Affine weights for comparison: undo the perspective weighting by 1/w.
      const glm::vec3 inv_w(1 / clip[0].w, 1 / clip[1].w, 1 / clip[2].w);
      glm::vec3 affine = f.barycentric / inv_w;
      affine /= affine.x + affine.y + affine.z;
      worst_affine = std::max(worst_affine, double(std::abs(glm::dot(affine, depth_attr) - z_exact)));
    });
  }
  ASSERT_GT(fragments, 1000);
  EXPECT_LT(worst, 2e-3);         // float rounding only (6.5 units of depth range)
  EXPECT_GT(worst_affine, 0.1);  // the test would notice affine interpolation
}

// A triangle crossing the near plane (one corner behind the camera) is clipped: the covered pixels are
// exactly those whose view ray meets the triangle beyond the near plane, and the weights stay in [0, 1].
TEST(Raster, ClipsAgainstTheNearPlane) {
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.target = {0, 0, -1};
  camera.near_plane = 0.5f;
  camera.width = camera.height = 96;
  camera.fov_y_degrees = 90;
  const glm::vec3 p[3] = {{-3, -1, -4}, {3, -1, -4}, {0, -1, 3}};  // a floor reaching behind the eye
  const glm::mat4 vp = camera.view_projection();
  const std::array<glm::vec4, 3> clip = {vp * glm::vec4(p[0], 1), vp * glm::vec4(p[1], 1), vp * glm::vec4(p[2], 1)};
  Image<float> depth(96, 96, kInf);
  Image<int> count(96, 96, 0);
  RasterOptions options;
  options.cull = CullMode::none;
  float min_weight = 1.0f;
  const RasterOutcome outcome = rasterize_triangle(clip, depth, options, [&](const Fragment& f) {
    ++count(f.x, f.y);
    min_weight = std::min({min_weight, f.barycentric.x, f.barycentric.y, f.barycentric.z});
    const glm::vec3 q = f.barycentric.x * p[0] + f.barycentric.y * p[1] + f.barycentric.z * p[2];
    EXPECT_NEAR(q.y, -1.0f, 1e-4f);
    EXPECT_LE(q.z, -camera.near_plane + 1e-4f);
  });
  EXPECT_EQ(outcome, RasterOutcome::drawn);
  EXPECT_GT(min_weight, -1e-4f);
  int covered = 0, mismatches = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      EXPECT_LE(count(x, y), 1);
      covered += count(x, y);
      // Analytic: the ray through the pixel centre, direction (u, v, -1) in view space (fov 90, square).
      const float u = (float(x) + 0.5f) / 48.0f - 1.0f, v = 1.0f - (float(y) + 0.5f) / 48.0f;
      bool hit = false;
      if (v < 0.0f) {
        const float t = -1.0f / v;  // reaches y = -1 at depth t
        const glm::vec3 q = t * glm::vec3(u, v, -1.0f);
        const auto side = [&](glm::vec3 a, glm::vec3 b) { return (b.x - a.x) * (q.z - a.z) - (b.z - a.z) * (q.x - a.x); };
        const float s0 = side(p[0], p[1]), s1 = side(p[1], p[2]), s2 = side(p[2], p[0]);
        hit = ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0)) && t >= camera.near_plane &&
              t <= camera.far_plane;
      }
      mismatches += hit != (count(x, y) == 1);
    }
  EXPECT_GT(covered, 1000);
  EXPECT_LE(mismatches, 2);  // pixel centres within rounding of an edge
}

}  // namespace
}  // namespace relievo
