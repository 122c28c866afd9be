#include "penink/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/parallel.h"
#include "penink/depth_raster.h"

namespace relievo {

namespace {

constexpr int kRowBands = 16;

// The light's camera in model space, framing the bounding sphere.
struct LightView {
  glm::mat4 view{1.0f}, projection{1.0f};
  bool directional = false;
  glm::vec3 position{0.0f};      // model space (point light)
  glm::vec3 direction{0.0f};     // model space, toward the light (directional)
  float texel_per_depth = 0.0f;  // perspective: texel world size per unit of light depth
  float texel = 0.0f;            // orthographic: texel world size
  bool inside = false;
};

glm::vec3 any_up(glm::vec3 forward) {
  return std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

LightView light_view(const Camera& camera, const Mesh& mesh, const ShadowParams& params, int size) {
  const CanvasLight light = canvas_light(camera, params.light_position, params.directional_light);
  const glm::mat4 to_model = glm::inverse(camera.view());
  const BoundingSphere sphere = bounding_sphere(mesh);
  const float r = std::max(sphere.radius, 1e-6f);
  LightView lv;
  lv.directional = light.directional;
  if (light.directional) {
    lv.direction = glm::normalize(glm::mat3(to_model) * light.vector);
    const glm::vec3 eye = sphere.center + 2.0f * r * lv.direction;
    lv.view = glm::lookAt(eye, sphere.center, any_up(lv.direction));
    lv.projection = glm::ortho(-1.02f * r, 1.02f * r, -1.02f * r, 1.02f * r, 0.5f * r, 3.5f * r);
    lv.texel = 2.04f * r / float(size);
    return lv;
  }
  lv.position = glm::vec3(to_model * glm::vec4(light.vector, 1.0f));
  const glm::vec3 to_center = sphere.center - lv.position;
  const float distance = glm::length(to_center);
  lv.inside = distance <= 1.02f * r;
  const float half_fov = lv.inside ? glm::radians(75.0f) : std::asin(std::min(1.0f, r / distance)) * 1.02f;
  const glm::vec3 forward = distance > 0.0f ? to_center / distance : glm::vec3(0, 0, -1);
  lv.view = glm::lookAt(lv.position, lv.position + forward, any_up(forward));
  const float near = std::max(1e-4f * r, distance - 1.05f * r), far = distance + 1.05f * r;
  lv.projection = glm::perspective(2.0f * half_fov, 1.0f, near, far);
  lv.texel_per_depth = 2.0f * std::tan(half_fov) / float(size);
  return lv;
}

// Share of the 2×2 nearest texels around map position (u, v) that hide depth z + bias (bilinear weights).
float shadow_vote(const Image<float>& map, float u, float v, float z) {
  const float fx = u - 0.5f, fy = v - 0.5f;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float tx = fx - float(x0), ty = fy - float(y0);
  const auto hidden = [&](int x, int y) { return map.contains(x, y) && map(x, y) < z ? 1.0f : 0.0f; };
  return (hidden(x0, y0) * (1.0f - tx) + hidden(x0 + 1, y0) * tx) * (1.0f - ty) +
         (hidden(x0, y0 + 1) * (1.0f - tx) + hidden(x0 + 1, y0 + 1) * tx) * ty;
}

void validate(const Canvas& canvas, const Camera& camera, const Mesh& mesh, const ShadowParams& p) {
  if (canvas.width != camera.width || canvas.height != camera.height || canvas.depth.width != canvas.width ||
      canvas.normal.width != canvas.width)
    throw InputError("shadow mask: the canvas (" + std::to_string(canvas.width) + "x" +
                     std::to_string(canvas.height) + ") does not match its camera or its layers");
  if (mesh.positions.empty() || mesh.triangles.empty()) throw InputError("shadow mask: the mesh is empty");
  if (p.resolution != 0 && (p.resolution < 16 || p.resolution > 8192))
    throw InputError("shadow mask: resolution " + std::to_string(p.resolution) + " lies outside [16, 8192]");
  if (!(p.constant_bias >= 0.0f && p.constant_bias <= 1000.0f && p.slope_bias >= 0.0f &&
        p.slope_bias <= 1000.0f))
    throw InputError("shadow mask: the biases must lie in [0, 1000] texels");
  if (p.directional_light && p.light_position && !(glm::length(*p.light_position) > 0.0f))
    throw InputError("shadow mask: a directional light needs a non-zero direction");
}

}  // namespace

ShadowResult shadow_mask(const Canvas& canvas, const Camera& camera, const Mesh& mesh,
                         const ShadowParams& params) {
  validate(canvas, camera, mesh, params);
  const int w = canvas.width, h = canvas.height;
  const int size = params.resolution ? params.resolution : std::min(4096, std::max(w, h));
  const LightView light = light_view(camera, mesh, params, size);
  const Image<float> map = render_view_depth(mesh, light.view, light.projection, size, size, CullMode::none);

  ShadowResult result;
  result.map_size = size;
  result.light_inside = light.inside;
  result.mask.reset(w, h, 0);
  const glm::mat4 to_model = glm::inverse(camera.view()), projection = camera.projection();
  const glm::mat4 light_clip = light.projection * light.view;
  const float ray_x = 1.0f / projection[0][0], ray_y = 1.0f / projection[1][1];
  const int bands = std::min(kRowBands, h);
  std::vector<size_t> counts(size_t(bands), 0);
  parallel_for(size_t(bands), 0, [&](size_t band) {
    for (int y = int(band) * h / bands; y < int(band + 1) * h / bands; ++y) {
      const float ndc_y = 1.0f - 2.0f * (float(y) + 0.5f) / float(h);
      for (int x = 0; x < w; ++x) {
        if (!canvas.covered(x, y)) continue;
        const float d = canvas.depth(x, y);
        const float ndc_x = 2.0f * (float(x) + 0.5f) / float(w) - 1.0f;
        const glm::vec3 p = glm::vec3(to_model * glm::vec4(ndc_x * ray_x * d, ndc_y * ray_y * d, -d, 1.0f));
        const glm::vec3 n = glm::mat3(to_model) * canvas.normal(x, y);
        const glm::vec3 to_light = light.directional ? light.direction : glm::normalize(light.position - p);
        const float cosine = glm::dot(n, to_light);
        bool shadowed = params.attached && cosine <= 0.0f;
        const glm::vec4 c = light_clip * glm::vec4(p, 1.0f);
        if (!shadowed && c.w > 0.0f) {
          const float u = (c.x / c.w * 0.5f + 0.5f) * float(size),
                      v = (0.5f - c.y / c.w * 0.5f) * float(size);
          const float z = -(light.view * glm::vec4(p, 1.0f)).z;
          const float c_abs = std::max(std::abs(cosine), 0.1f);
          const float tangent = std::sqrt(std::max(0.0f, 1.0f - c_abs * c_abs)) / c_abs;
          const float texel = light.directional ? light.texel : light.texel_per_depth * z;
          const float bias = texel * (params.constant_bias + params.slope_bias * tangent);
          shadowed = shadow_vote(map, u, v, z - bias) >= 0.5f;
        }
        if (shadowed) {
          result.mask(x, y) = 1;
          ++counts[band];
        }
      }
    }
  });
  for (size_t n : counts) result.shadowed_pixels += n;
  return result;
}

namespace {

// The mask read bilinearly at p (pixel centres at +0.5), as a value in [0, 1].
float mask_field(const Image<uint8_t>& mask, glm::vec2 p) {
  const float fx = p.x - 0.5f, fy = p.y - 0.5f;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float tx = fx - float(x0), ty = fy - float(y0);
  const auto at = [&](int x, int y) { return float(mask.clamped(x, y) != 0); };
  return (at(x0, y0) * (1.0f - tx) + at(x0 + 1, y0) * tx) * (1.0f - ty) +
         (at(x0, y0 + 1) * (1.0f - tx) + at(x0 + 1, y0 + 1) * tx) * ty;
}

std::vector<StrokePath> clip_stroke(const StrokePath& s, const Image<uint8_t>& mask, bool keep_inside) {
  std::vector<StrokePath> pieces;
  StrokePath piece;
  const auto keep = [&](glm::vec2 p) {
    const glm::vec2 q = glm::clamp(p, glm::vec2(-1e6f), glm::vec2(1e6f));
    return (mask_field(mask, q) >= 0.5f) == keep_inside;
  };
  const auto close = [&] {
    if (piece.points.size() >= 2) pieces.push_back(std::move(piece));
    piece = StrokePath{};
  };
  const size_t n = s.points.size();
  if (n == 0) return pieces;
  bool inside = keep(s.points[0]);
  if (inside) piece.points.push_back(s.points[0]), piece.widths.push_back(s.widths[0]);
  for (size_t i = 0; i + 1 < n; ++i) {
    const glm::vec2 a = s.points[i], b = s.points[i + 1];
    const float wa = s.widths[i], wb = s.widths[i + 1];
    const float length = glm::length(b - a);
    const int steps = int(std::clamp(std::ceil(std::isfinite(length) ? length / 0.5f : 1.0f), 1.0f, 1e6f));
    float previous = 0.0f;
    for (int k = 1; k <= steps; ++k) {
      const float t = float(k) / float(steps);
      const bool now = keep(a + (b - a) * t);
      if (now != inside) {
        float lo = previous, hi = t;  // keep(lo) == inside, keep(hi) == now
        for (int it = 0; it < 24 && (hi - lo) * length > 1e-3f; ++it) {
          const float mid = 0.5f * (lo + hi);
          (keep(a + (b - a) * mid) == inside ? lo : hi) = mid;
        }
        const float cut = inside ? lo : hi;
        piece.points.push_back(a + (b - a) * cut);
        piece.widths.push_back(wa + (wb - wa) * cut);
        if (inside) close();
        inside = now;
      }
      previous = t;
    }
    if (inside) piece.points.push_back(b), piece.widths.push_back(wb);
  }
  close();
  return pieces;
}

}  // namespace

std::vector<StrokePath> clip_to_mask(const std::vector<StrokePath>& strokes, const Image<uint8_t>& mask,
                                     bool keep_inside) {
  std::vector<std::vector<StrokePath>> per_stroke(strokes.size());
  if (mask.empty()) {
    if (!keep_inside) return strokes;
    return {};
  }
  parallel_for(strokes.size(), 0,
               [&](size_t i) { per_stroke[i] = clip_stroke(strokes[i], mask, keep_inside); });
  std::vector<StrokePath> result;
  for (auto& list : per_stroke)
    for (StrokePath& p : list) result.push_back(std::move(p));
  return result;
}

}  // namespace relievo
