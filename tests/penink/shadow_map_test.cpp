#include "penink/shadow_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/png.h"
#include "helpers.h"
#include "penink/scenes.h"

namespace relievo {
namespace {

// A unit box standing on a ground square, lit from the left and above by a directional light.
struct BoxOnGround {
  glm::vec3 lo{-0.5f, 0.0f, -0.5f}, hi{0.5f, 1.0f, 0.5f};
  glm::vec3 to_light = glm::normalize(glm::vec3(-1.0f, 1.1f, 0.35f));  // model space
  float ground = 3.0f;                                                 // half side of the ground square
  Mesh scene;
  Camera camera;
  BoxOnGround() {
    Mesh plane = test::make_quad(ground);  // z = 0, facing +z: turn it into y = 0, facing +y
    for (glm::vec3& p : plane.positions) p = glm::vec3(p.x, 0.0f, -p.y);
    for (glm::vec3& n : plane.normals) n = glm::vec3(0.0f, 1.0f, 0.0f);
    test::add_object(&scene, plane, 0);
    test::add_object(&scene, test::make_flat_box(lo, hi), 1);
    camera.eye = {1.5f, 4.0f, 6.0f};
    camera.target = {0.0f, 0.3f, 0.0f};
    camera.near_plane = 1.0f;
    camera.far_plane = 30.0f;
    camera.width = camera.height = 400;
  }
  glm::vec3 view_light() const { return glm::mat3(camera.view()) * to_light; }

  // Ray against the box: the entry distance, or +inf.
  float hit_box(glm::vec3 o, glm::vec3 d, glm::vec3* normal) const {
    float t0 = 0.0f, t1 = std::numeric_limits<float>::infinity();
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      const float inv = 1.0f / d[a];
      float n = (lo[a] - o[a]) * inv, f = (hi[a] - o[a]) * inv;
      if (n > f) std::swap(n, f);
      if (n > t0) t0 = n, axis = a;
      t1 = std::min(t1, f);
      if (t0 > t1) return std::numeric_limits<float>::infinity();
    }
    if (normal && axis >= 0) *normal = glm::vec3(0.0f), (*normal)[axis] = d[axis] > 0.0f ? -1.0f : 1.0f;
    return axis >= 0 ? t0 : std::numeric_limits<float>::infinity();
  }
  // Ground truth by ray casting through pixel (x, y): -1 nothing hit, 0 lit, 1 in shadow.
  int truth(int x, int y) const {
    const glm::mat4 inverse = glm::inverse(camera.view_projection());
    const float nx = 2.0f * (float(x) + 0.5f) / float(camera.width) - 1.0f;
    const float ny = 1.0f - 2.0f * (float(y) + 0.5f) / float(camera.height);
    const glm::vec4 far = inverse * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - camera.eye);
    glm::vec3 n(0.0f, 1.0f, 0.0f);
    float t = hit_box(camera.eye, d, &n);
    const float t_ground = d.y < 0.0f ? -camera.eye.y / d.y : std::numeric_limits<float>::infinity();
    const glm::vec3 g = camera.eye + t_ground * d;
    if (t_ground < t && std::abs(g.x) <= ground && std::abs(g.z) <= ground)
      t = t_ground, n = {0.0f, 1.0f, 0.0f};
    if (!std::isfinite(t)) return -1;
    if (glm::dot(n, to_light) <= 0.0f) return 1;
    const glm::vec3 p = camera.eye + t * d + 1e-4f * n;
    return std::isfinite(hit_box(p, to_light, nullptr)) ? 1 : 0;
  }
  CanvasResult render() const {
    CanvasParams params;
    params.camera = camera;
    params.light_position = view_light();
    params.directional_light = true;
    return render_canvas(scene, params);
  }
};

TEST(ShadowMask, BoxOnGroundMatchesRayCastShadow) {
  const BoxOnGround s;
  const CanvasResult canvas = s.render();
  ShadowParams params;
  params.light_position = s.view_light();
  params.directional_light = true;
  const ShadowResult shadow = shadow_mask(canvas.canvas, canvas.camera, s.scene, params);
  size_t both = 0, either = 0, cast = 0;
  Image<uint8_t> picture(s.camera.width, s.camera.height, 255);
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const int t = s.truth(x, y);
      const bool m = shadow.mask(x, y) != 0;
      if (t < 0) {
        EXPECT_FALSE(m);
        continue;
      }
      both += m && t == 1;
      either += m || t == 1;
      cast += t == 1 && canvas.canvas.object_id(x, y) == 0;
      picture(x, y) = uint8_t(m ? (t == 1 ? 60 : 0) : (t == 1 ? 180 : 230));
    }
  write_png(test::output_dir("penink_shadow") / "mask.png", picture);
  ASSERT_GT(cast, 2000u);  // a real cast shadow on the ground, not only the box's dark sides
  const double iou = double(both) / double(either);
  RecordProperty("iou", std::to_string(iou));
  EXPECT_GE(iou, 0.9);
  EXPECT_EQ(shadow.shadowed_pixels,
            size_t(std::count(shadow.mask.pixels.begin(), shadow.mask.pixels.end(), 1)));
}

TEST(ShadowMask, PointLightAndDefaultsWork) {
  const BoxOnGround s;
  const CanvasResult canvas = s.render();
  ShadowParams params;
  params.light_position =
      s.view_light() * 20.0f;  // far away along the same direction: nearly the same shadow
  const ShadowResult point = shadow_mask(canvas.canvas, canvas.camera, s.scene, params);
  params.light_position = s.view_light();
  params.directional_light = true;
  const ShadowResult directional = shadow_mask(canvas.canvas, canvas.camera, s.scene, params);
  size_t same = 0;
  for (size_t i = 0; i < point.mask.pixels.size(); ++i)
    same += point.mask.pixels[i] == directional.mask.pixels[i];
  EXPECT_GT(double(same) / double(point.mask.pixels.size()), 0.97);
  EXPECT_GT(shadow_mask(canvas.canvas, canvas.camera, s.scene).shadowed_pixels, 0u);  // the default key light
  params.resolution = 5;
  EXPECT_THROW(shadow_mask(canvas.canvas, canvas.camera, s.scene, params), InputError);
}

TEST(ClipToMask, KeepsHatchesOnlyInTheShadow) {
  const BoxOnGround s;
  const CanvasResult canvas = s.render();
  ShadowParams params;
  params.light_position = s.view_light();
  params.directional_light = true;
  const Image<uint8_t> mask = shadow_mask(canvas.canvas, canvas.camera, s.scene, params).mask;
  // Diagonal hatches across the whole canvas, 4 px apart.
  std::vector<StrokePath> hatches;
  for (float c = -400.0f; c < 400.0f; c += 4.0f)
    hatches.push_back({{{c, 0.0f}, {c + 400.0f, 400.0f}}, {1.0f, 2.0f}});
  const std::vector<StrokePath> inside = clip_to_mask(hatches, mask, true);
  const std::vector<StrokePath> outside = clip_to_mask(hatches, mask, false);
  ASSERT_FALSE(inside.empty());
  double in_length = 0.0, shadow_length = 0.0;
  size_t in_truth = 0, samples = 0;
  for (const StrokePath& p : inside)
    for (size_t i = 1; i < p.points.size(); ++i) {
      const glm::vec2 a = p.points[i - 1], b = p.points[i];
      in_length += glm::length(b - a);
      for (float t = 0.05f; t < 1.0f; t += 0.1f) {
        const glm::vec2 q = glm::mix(a, b, t);
        ++samples;
        in_truth += s.truth(int(q.x), int(q.y)) == 1;
      }
      // Widths follow the stroke's own interpolation (1 at the top row, 2 at the bottom).
      EXPECT_NEAR(p.widths[i], 1.0f + b.y / 400.0f, 1e-3f);
    }
  EXPECT_GE(double(in_truth) / double(samples), 0.95);
  // Its length matches the mask's pixels along the hatches (each pixel centre crossed ≈ √2 px of line).
  for (const StrokePath& h : hatches)
    for (float t = 0.0f; t < 1.0f; t += 1.0f / 1131.0f) {
      const glm::vec2 q = glm::mix(h.points[0], h.points[1], t);
      if (mask.contains(int(q.x), int(q.y)) && mask(int(q.x), int(q.y)))
        shadow_length += 400.0 * std::sqrt(2.0) / 1131.0;
    }
  EXPECT_NEAR(in_length, shadow_length, 0.03 * shadow_length);
  double out_length = 0.0, total = 0.0;
  for (const StrokePath& p : outside)
    for (size_t i = 1; i < p.points.size(); ++i) out_length += glm::length(p.points[i] - p.points[i - 1]);
  for (const StrokePath& h : hatches) total += glm::length(h.points[1] - h.points[0]);
  EXPECT_NEAR(in_length + out_length, total, 1e-3 * total);
}

}  // namespace
}  // namespace relievo
