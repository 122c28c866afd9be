#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "helpers.h"
#include "render/inverted_hull.h"
#include "render/outline_normals.h"
#include "render/outline_render.h"

namespace relievo {
namespace {

// A cube with split normals: 24 vertices, each face with its own four copies and face normal.
Mesh split_cube() {
  Mesh m;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (float sign : {-1.0f, 1.0f}) {
      const glm::vec3 n = sign * axes[a], u = axes[(a + 1) % 3], v = sign * axes[(a + 2) % 3];
      const unsigned base = unsigned(m.positions.size());
      for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        m.positions.push_back(n + c.x * u + c.y * v);
        m.normals.push_back(n);
        m.colors.push_back(glm::vec4(1.0f));
      }
      m.triangles.push_back({base, base + 1, base + 2});
      m.triangles.push_back({base, base + 2, base + 3});
    }
  return m;
}

Mesh translated(Mesh m, glm::vec3 offset) {
  for (glm::vec3& p : m.positions) p += offset;
  return m;
}

Mesh merged(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const unsigned base = unsigned(a.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  m.normals.insert(m.normals.end(), b.normals.begin(), b.normals.end());
  m.colors.insert(m.colors.end(), b.colors.begin(), b.colors.end());
  for (const glm::uvec3& t : b.triangles) m.triangles.push_back(t + base);
  return m;
}

Camera front_camera(const Mesh& mesh, int size = 256) {
  FramingParams framing;
  framing.yaw_degrees = 0.0f;
  framing.pitch_degrees = 0.0f;
  framing.width = framing.height = size;
  framing.margin = 0.2f;
  return frame_bounding_sphere(bounding_sphere(mesh), framing);
}

bool is_outline(Rgb8 c) {
  return c == Rgb8(0, 0, 0);
}

// Outline pixels on the row through the image centre, left and right of the middle.
std::pair<int, int> band_widths(const Image<Rgb8>& image) {
  int left = 0, right = 0;
  const int y = image.height / 2;
  for (int x = 0; x < image.width; ++x)
    if (is_outline(image(x, y))) (x < image.width / 2 ? left : right) += 1;
  return {left, right};
}

TEST(OutlineNormals, SplitCopiesAreAveraged) {
  const OutlineNormals result = outline_normals(split_cube());
  EXPECT_EQ(result.split_positions, 8u);
  const Mesh cube = split_cube();
  for (size_t i = 0; i < cube.positions.size(); ++i)
    EXPECT_NEAR(glm::dot(result.normals[i], glm::normalize(cube.positions[i])), 1.0f, 1e-5f);
}

TEST(OutlineNormals, SmoothMeshKeepsItsNormals) {
  const Mesh sphere = test::make_sphere(1.0f, 12, 24);
  const OutlineNormals result = outline_normals(sphere);
  EXPECT_EQ(result.split_positions, 0u);
  for (size_t i = 0; i < sphere.positions.size(); ++i)
    EXPECT_NEAR(glm::dot(result.normals[i], sphere.normals[i]), 1.0f, 1e-6f);
}

TEST(InvertedHull, ExtrudesByRedAndFlipsWinding) {
  Mesh sphere = test::make_sphere(2.0f, 16, 32, true);  // red 1 on +x, 0 on -x
  HullParams params;
  params.t_min = 0.01f;
  params.t_max = 0.05f;
  const Mesh hull = inverted_hull(sphere, params);
  ASSERT_EQ(hull.positions.size(), sphere.positions.size());
  const float radius = bounding_sphere(sphere).radius;
  for (size_t i = 0; i < sphere.positions.size(); ++i) {
    const float expected = (sphere.colors[i].r > 0.5f ? 0.05f : 0.01f) * radius;
    EXPECT_NEAR(glm::length(hull.positions[i] - sphere.positions[i]), expected, 1e-5f);
    EXPECT_NEAR(glm::dot(hull.normals[i], sphere.normals[i]), -1.0f, 1e-5f);
  }
  for (size_t f = 0; f < sphere.triangles.size(); ++f) {
    const glm::uvec3 a = sphere.triangles[f], b = hull.triangles[f];
    const glm::vec3 na = glm::cross(sphere.positions[a.y] - sphere.positions[a.x],
                                    sphere.positions[a.z] - sphere.positions[a.x]);
    const glm::vec3 nb =
        glm::cross(hull.positions[b.y] - hull.positions[b.x], hull.positions[b.z] - hull.positions[b.x]);
    EXPECT_LT(glm::dot(na, nb), 0.0f);
  }
  params.t_min = -1.0f;
  EXPECT_THROW(inverted_hull(sphere, params), InputError);
  EXPECT_THROW(inverted_hull(Mesh{}, {}), InputError);
}

TEST(RenderOutline, BandIsWiderWhereTheModelIsRed) {
  const Mesh sphere = test::make_sphere(1.0f, 32, 64, true);  // red on +x: the right half on screen
  OutlineRenderParams params;
  params.hull.t_min = 0.0f;
  params.hull.t_max = 0.08f;
  const OutlineRender render = render_outline(sphere, front_camera(sphere), params);
  const auto [left, right] = band_widths(render.image);
  EXPECT_LE(left, 1);   // no extrusion on the blue half (at most a pixel of rounding)
  EXPECT_GE(right, 4);  // 0.08 of the radius, which spans ~100 px
  EXPECT_GT(render.report.outline_pixels, 0u);
  EXPECT_GT(render.report.surface_pixels, 0u);
  // The surface is toon-shaded: at most `bands` distinct surface colours.
  std::vector<Rgb8> colours;
  for (const Rgb8& c : render.image.pixels)
    if (!is_outline(c) && c != Rgb8(255, 255, 255) &&
        std::find(colours.begin(), colours.end(), c) == colours.end())
      colours.push_back(c);
  EXPECT_LE(colours.size(), size_t(params.bands));
  EXPECT_GE(colours.size(), 2u);
}

TEST(RenderOutline, SilhouetteOnlyDropsInteriorLines) {
  const Mesh back = test::make_sphere(1.0f, 24, 48),
             front = translated(test::make_sphere(0.4f, 24, 48), {0.2f, 0.1f, 1.2f});
  const Mesh scene = merged(back, front);
  const Camera camera = front_camera(scene);
  OutlineRenderParams params;
  params.hull.t_min = params.hull.t_max = 0.03f;
  const OutlineRender all = render_outline(scene, camera, params);
  params.silhouette_only = true;
  const OutlineRender outer = render_outline(scene, camera, params);
  // The ring around the small sphere in front lies inside the big one: only the full mode keeps it.
  EXPECT_GT(all.report.outline_pixels, outer.report.outline_pixels + 50);
  EXPECT_GT(outer.report.outline_pixels, 100u);
}

TEST(RenderOutline, ConstantWidthKeepsBandsEqualAtAllDepths) {
  // Two equal spheres, one twice as far from the eye as the other, both on the image's middle row.
  const Mesh sphere = test::make_sphere(1.0f, 32, 64);
  const Mesh scene = merged(translated(sphere, {-1.5f, 0.0f, 0.0f}), translated(sphere, {3.0f, 0.0f, -4.0f}));
  Camera camera;
  camera.eye = {0.0f, 0.0f, 4.0f};
  camera.target = {0.5f, 0.0f, -1.0f};
  camera.fov_y_degrees = 60.0f;
  camera.width = 400;
  camera.height = 200;
  const float split = 0.5f * (camera.project({-1.5f, 0.0f, 0.0f}).x + camera.project({3.0f, 0.0f, -4.0f}).x);
  OutlineRenderParams params;
  params.hull.t_min = params.hull.t_max = 0.02f;
  const auto bands = [&](bool constant) {
    params.hull.constant_width = constant;
    const OutlineRender render = render_outline(scene, camera, params);
    int near = 0, far = 0;
    for (int x = 0; x < camera.width; ++x)
      if (is_outline(render.image(x, camera.height / 2))) (float(x) < split ? near : far) += 1;
    return std::pair<float, float>(float(near), float(far));
  };
  const auto [near_plain, far_plain] = bands(false);
  const auto [near_constant, far_constant] = bands(true);
  ASSERT_GT(near_plain, 4.0f);
  EXPECT_LT(far_plain, 0.7f * near_plain);  // object-space widths shrink with distance
  EXPECT_GT(far_constant, 0.75f * near_constant);
  EXPECT_LT(far_constant, 1.33f * near_constant);
}

TEST(RenderOutline, Deterministic) {
  const Mesh sphere = test::make_sphere(1.0f, 16, 32, true);
  const Camera camera = front_camera(sphere, 96);
  EXPECT_EQ(render_outline(sphere, camera).image.pixels, render_outline(sphere, camera).image.pixels);
  OutlineRenderParams bad;
  bad.bands = 1;
  EXPECT_THROW(render_outline(sphere, camera, bad), InputError);
}

}  // namespace
}  // namespace relievo
