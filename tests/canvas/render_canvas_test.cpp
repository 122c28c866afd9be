// The G-buffer render: coverage, layers, object ids, errors, determinism.
#include "canvas/render_canvas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "canvas/raster.h"
#include "core/error.h"
#include "core/rng.h"
#include "helpers.h"

namespace relievo {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

TEST(RenderCanvas, SphereCoversPiRSquared) {
  const Mesh sphere = test::make_sphere(1.0f, 128, 256);
  struct Case { int width, height; float yaw, pitch; };
  for (const Case c : {Case{512, 0, 30, 15}, Case{400, 300, -70, 40}}) {
    CanvasParams params;
    params.width = c.width;
    params.height = c.height;
    params.framing.yaw_degrees = c.yaw;
    params.framing.pitch_degrees = c.pitch;
    const CanvasResult result = render_canvas(sphere, params);
    const Camera& camera = result.camera;
    const float r = projected_sphere_radius(1.0f, glm::length(camera.eye - camera.target),
                                            camera.focal_length_pixels());
    const double expected = double(kPi) * double(r) * double(r);
    EXPECT_NEAR(double(result.report.covered_pixels) / expected, 1.0, 0.01) << c.width << "x" << c.height;
    EXPECT_GT(result.report.triangles_culled, sphere.triangles.size() / 3);
  }
}

// Monotone-chain convex hull of 2-D points, counter-clockwise in a y-up sense.
std::vector<glm::vec2> convex_hull(std::vector<glm::vec2> p) {
  std::sort(p.begin(), p.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  const auto cross = [](glm::vec2 o, glm::vec2 a, glm::vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<glm::vec2> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Signed distance (pixels) of p inside the convex polygon: positive inside.
float inside_distance(const std::vector<glm::vec2>& hull, glm::vec2 p) {
  float d = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const glm::vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const glm::vec2 e = glm::normalize(b - a);
    d = std::min(d, e.x * (p.y - a.y) - e.y * (p.x - a.x));
  }
  return d;
}

TEST(RenderCanvas, ClosedCubeLeavesNoHoleAndNoOverlap) {
  const Mesh cube = test::make_cube(1.0f);
  CanvasParams params;
  params.width = 256;
  const CanvasResult result = render_canvas(cube, params);
  std::vector<glm::vec2> projected;
  for (const glm::vec3& p : cube.positions) projected.push_back(glm::vec2(result.camera.project(p)));
  const std::vector<glm::vec2> hull = convex_hull(projected);
  const Canvas& canvas = result.canvas;
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x) {
      const float d = inside_distance(hull, glm::vec2(float(x) + 0.5f, float(y) + 0.5f));
      if (d > 1e-2f) {
        EXPECT_TRUE(canvas.covered(x, y)) << "hole at " << x << "," << y;
      } else if (d < -1e-2f) {
        EXPECT_FALSE(canvas.covered(x, y)) << "spill at " << x << "," << y;
      }
    }
  EXPECT_EQ(result.report.triangles_culled, 6u);  // three faces turn away

  // Fragment counts with the same camera: two per covered pixel (front and back) without culling, one with.
  const glm::mat4 vp = result.camera.view_projection();
  for (const CullMode cull : {CullMode::none, CullMode::back}) {
    Image<float> depth(canvas.width, canvas.height, std::numeric_limits<float>::infinity());
    Image<int> count(canvas.width, canvas.height, 0);
    RasterOptions options;
    options.cull = cull;
    options.depth_test = DepthTest::always;
    options.depth_write = false;
    for (const glm::uvec3& t : cube.triangles)
      rasterize_triangle({vp * glm::vec4(cube.positions[t.x], 1), vp * glm::vec4(cube.positions[t.y], 1),
                          vp * glm::vec4(cube.positions[t.z], 1)},
                         depth, options, [&](const Fragment& f) { ++count(f.x, f.y); });
    const int expected = cull == CullMode::none ? 2 : 1;
    for (size_t i = 0; i < count.pixels.size(); ++i)
      ASSERT_EQ(count.pixels[i], canvas.object_id.pixels[i] == kBackground ? 0 : expected) << "pixel " << i;
  }
}

// A grid in the z = 0 plane whose vertices project exactly onto pixel centres of a fixed camera.
Mesh grid_on_pixel_centres(const Camera& camera, int step, Rng* rng) {
  Mesh m;
  const float t = std::tan(0.5f * camera.fov_y_degrees * kPi / 180.0f), d = camera.eye.z;
  const int nx = camera.width / step - 1, ny = camera.height / step - 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float px = float((i + 1) * step) + 0.5f, py = float((j + 1) * step) + 0.5f;
      const float ndc_x = 2.0f * px / float(camera.width) - 1.0f, ndc_y = 1.0f - 2.0f * py / float(camera.height);
      m.positions.push_back({d * ndc_x * t * camera.aspect(), d * ndc_y * t, 0.0f});
      m.colors.push_back({rng->uniform(), rng->uniform(), rng->uniform(), 1.0f});
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const unsigned a = unsigned(j * nx + i), b = a + 1, c = a + unsigned(nx), e = c + 1;
      m.triangles.push_back({a, c, e});  // counter-clockwise seen from +z (rows go down in y)
      m.triangles.push_back({a, e, b});
    }
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  return m;
}

TEST(RenderCanvas, DetailEqualsTheRedChannelAtVertices) {
  Camera camera;
  camera.eye = {0, 0, 4};
  camera.width = 96;
  camera.height = 80;
  Rng rng(3, 7);
  const Mesh grid = grid_on_pixel_centres(camera, 4, &rng);
  CanvasParams params;
  params.camera = camera;
  params.albedo_source = AlbedoSource::vertex;
  const CanvasResult result = render_canvas(grid, params);
  // Vertices on the right and bottom rim sit on edges the fill rule does not own; check the others.
  const int nx = camera.width / 4 - 1, ny = camera.height / 4 - 1;
  int checked = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const size_t v = size_t(j * nx + i);
      const glm::vec3 pixel = result.camera.project(grid.positions[v]);
      const int x = int(std::floor(pixel.x)), y = int(std::floor(pixel.y));
      ASSERT_TRUE(result.canvas.covered(x, y)) << i << "," << j;
      EXPECT_NEAR(result.canvas.detail(x, y), grid.colors[v].r, 1e-3f);
      EXPECT_NEAR(result.canvas.albedo(x, y).g, grid.colors[v].g, 1e-3f);
      ++checked;
    }
  EXPECT_EQ(checked, (nx - 1) * (ny - 1));
}

TEST(RenderCanvas, BaseAlbedoKeepsTheRedChannelAsDetailOnly) {
  Camera camera;
  camera.eye = {0, 0, 4};
  camera.width = 96;
  camera.height = 80;
  Rng rng(3, 7);
  const Mesh grid = grid_on_pixel_centres(camera, 4, &rng);
  CanvasParams params;
  params.camera = camera;
  params.albedo_source = AlbedoSource::base;
  params.base_color = {0.2f, 0.4f, 0.6f};
  const CanvasResult base = render_canvas(grid, params);
  params.albedo_source = AlbedoSource::vertex;
  const CanvasResult vertex = render_canvas(grid, params);
  size_t covered = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      if (!base.canvas.covered(x, y)) continue;
      ++covered;
      ASSERT_EQ(base.canvas.albedo(x, y), glm::vec3(0.2f, 0.4f, 0.6f));
      ASSERT_EQ(base.canvas.detail(x, y), vertex.canvas.detail(x, y));
    }
  EXPECT_GT(covered, size_t(camera.width * camera.height / 2));
}

TEST(RenderCanvas, LayersAreConsistent) {
  const Mesh sphere = test::make_sphere(1.0f, 32, 64, true);
  CanvasParams params;
  params.width = 128;
  const CanvasResult result = render_canvas(sphere, params);
  const Canvas& c = result.canvas;
  size_t covered = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      if (!c.covered(x, y)) {
        EXPECT_EQ(c.depth(x, y), std::numeric_limits<float>::infinity());
        EXPECT_EQ(c.normal(x, y), glm::vec3(0.0f));
        EXPECT_EQ(c.detail(x, y), 0.0f);
        continue;
      }
      ++covered;
      EXPECT_NEAR(glm::length(c.normal(x, y)), 1.0f, 1e-4f);
      EXPECT_GT(c.normal(x, y).z, -0.2f);  // visible surfaces face the camera (view +z)
      EXPECT_GT(c.depth(x, y), 0.0f);
      const float detail = c.detail(x, y);
      EXPECT_TRUE(detail >= 0.0f && detail <= 1.0f);
      for (int k = 0; k < 3; ++k)
        EXPECT_LE(c.target(x, y)[k], c.albedo(x, y)[k] * (params.ambient + params.diffuse) + 1e-5f);
      EXPECT_LE(c.shade(x, y).r, params.ambient + params.diffuse + 1e-5f);
    }
  EXPECT_EQ(covered, result.report.covered_pixels);
  // Sphere depth: between the camera distance minus and plus the radius.
  const float d = glm::length(result.camera.eye - result.camera.target);
  const float centre_depth = c.depth(c.width / 2, c.height / 2);
  EXPECT_GT(centre_depth, d - 1.0f - 1e-3f);
  EXPECT_LT(centre_depth, d);
}

TEST(RenderCanvas, DirectionalLightFacingTheSurfaceGivesFullShade) {
  Camera camera;
  camera.eye = {0, 0, 3};
  camera.width = camera.height = 32;
  CanvasParams params;
  params.camera = camera;
  params.directional_light = true;
  params.light_position = glm::vec3(0, 0, 1);
  const CanvasResult result = render_canvas(test::make_quad(0.5f), params);
  const glm::vec3 shade = result.canvas.shade(16, 16);
  EXPECT_NEAR(shade.r, params.ambient + params.diffuse, 1e-5f);
  params.light_position = glm::vec3(0, 0, -1);  // from behind: ambient only
  EXPECT_NEAR(render_canvas(test::make_quad(0.5f), params).canvas.shade(16, 16).r, params.ambient, 1e-5f);
}

TEST(RenderCanvas, PrincipalDirectionsAreProjected) {
  Camera camera;
  camera.eye = {0, 0, 3};
  camera.width = camera.height = 32;
  CanvasParams params;
  params.camera = camera;
  const Mesh quad = test::make_quad(0.5f);
  const std::vector<glm::vec3> along_x(4, glm::vec3(1, 0, 0)), along_y = {{0, 1, 0}, {0, -1, 0}, {0, 1, 0}, {0, -1, 0}};
  params.principal_directions = &along_x;
  EXPECT_NEAR(std::abs(render_canvas(quad, params).canvas.principal_direction(16, 16).x), 1.0f, 1e-5f);
  params.principal_directions = &along_y;  // signs are arbitrary; the field is still vertical
  EXPECT_NEAR(std::abs(render_canvas(quad, params).canvas.principal_direction(16, 16).y), 1.0f, 1e-5f);
  const std::vector<glm::vec3> too_short(3, glm::vec3(1, 0, 0));
  params.principal_directions = &too_short;
  EXPECT_THROW(render_canvas(quad, params), InputError);
}

TEST(RenderCanvas, ObjectIdsComeFromFaceObjectsAndTheirBoundariesAreSilhouettes) {
  Mesh a = test::make_sphere(0.5f, 24, 48), b = test::make_sphere(0.7f, 24, 48);
  Mesh both;
  for (glm::vec3 p : a.positions) both.positions.push_back(p + glm::vec3(-0.6f, 0, 0.5f));
  for (glm::vec3 p : b.positions) both.positions.push_back(p + glm::vec3(0.4f, 0, 0));
  both.normals = a.normals;
  both.normals.insert(both.normals.end(), b.normals.begin(), b.normals.end());
  both.triangles = a.triangles;
  const unsigned offset = unsigned(a.positions.size());
  for (glm::uvec3 t : b.triangles) both.triangles.push_back(t + glm::uvec3(offset));
  both.face_objects.assign(a.triangles.size(), 0u);
  both.face_objects.resize(both.triangles.size(), 1u);
  CanvasParams params;
  params.width = 200;
  params.framing.yaw_degrees = 0;
  params.framing.pitch_degrees = 0;
  const CanvasResult result = render_canvas(both, params);
  const Canvas& c = result.canvas;
  const glm::vec3 pa = result.camera.project({-0.6f, 0, 0.5f}), pb = result.camera.project({0.4f, 0, 0});
  EXPECT_EQ(c.object_id(int(pa.x), int(pa.y)), 0);
  EXPECT_EQ(c.object_id(int(pb.x), int(pb.y)), 1);
  int boundaries = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x + 1 < c.width; ++x) {
      const int32_t i = c.object_id(x, y), j = c.object_id(x + 1, y);
      if (i == kBackground || j == kBackground || i == j) continue;
      ++boundaries;
      const bool left_nearer = c.depth(x, y) <= c.depth(x + 1, y);
      EXPECT_EQ(c.silhouette(left_nearer ? x : x + 1, y), 1) << x << "," << y;
    }
  EXPECT_GT(boundaries, 10);
  EXPECT_EQ(c.silhouette_distance(int(pa.x), int(pa.y)) > 5.0f, true);
}

TEST(RenderCanvas, EmptyViewIsAnInputError) {
  CanvasParams params;
  Camera away;
  away.eye = {0, 0, 5};
  away.target = {0, 0, 10};
  away.width = away.height = 64;
  params.camera = away;
  try {
    render_canvas(test::make_sphere(), params);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("covers no pixel"), std::string::npos) << e.what();
  }
  // A single triangle seen from behind, with culling on.
  CanvasParams behind;
  behind.width = 64;
  behind.framing.yaw_degrees = 180;
  EXPECT_THROW(render_canvas(test::make_triangle(), behind), InputError);
  behind.cull_back_faces = false;
  const CanvasResult two_sided = render_canvas(test::make_triangle(), behind);
  EXPECT_GT(two_sided.report.covered_pixels, 100u);
  // Lit on the side facing the camera: the normal is flipped toward it.
  for (size_t i = 0; i < two_sided.canvas.normal.pixels.size(); ++i) {
    if (two_sided.canvas.object_id.pixels[i] != kBackground) {
      ASSERT_GT(two_sided.canvas.normal.pixels[i].z, 0.0f);
    }
  }
}

TEST(RenderCanvas, DegenerateInputsAreInputErrors) {
  Mesh point = test::make_triangle();
  point.positions.assign(3, glm::vec3(1, 2, 3));
  EXPECT_THROW(render_canvas(point), InputError);
  EXPECT_THROW(render_canvas(Mesh{}), InputError);
  Mesh bad_index = test::make_triangle();
  bad_index.triangles[0].z = 7;
  EXPECT_THROW(render_canvas(bad_index), InputError);
  CanvasParams zero;
  zero.width = 0;
  EXPECT_THROW(render_canvas(test::make_triangle(), zero), InputError);
}

TEST(RenderCanvas, SameInputSameBytes) {
  const Mesh sphere = test::make_sphere(1.0f, 32, 64, true);
  CanvasParams params;
  params.width = 96;
  const Canvas a = render_canvas(sphere, params).canvas, b = render_canvas(sphere, params).canvas;
  EXPECT_EQ(a.shade.pixels, b.shade.pixels);
  EXPECT_EQ(a.depth.pixels, b.depth.pixels);
  EXPECT_EQ(a.object_id.pixels, b.object_id.pixels);
  EXPECT_EQ(a.silhouette.pixels, b.silhouette.pixels);
  EXPECT_EQ(a.silhouette_distance.pixels, b.silhouette_distance.pixels);
  EXPECT_EQ(a.tangent.pixels, b.tangent.pixels);
}

TEST(RenderCanvas, EveryTriangleIsAccountedFor) {
  const Mesh sphere = test::make_sphere(1.0f, 64, 128);
  CanvasParams params;
  params.width = 1024;
  const CanvasResult result = render_canvas(sphere, params);
  const CanvasReport& r = result.report;
  EXPECT_EQ(r.triangles_drawn + r.triangles_culled + r.triangles_clipped, sphere.triangles.size());
  EXPECT_GT(r.silhouette_pixels, 1000u);
  EXPECT_GE(r.raster_ms, 0.0);
}

}  // namespace
}  // namespace relievo
