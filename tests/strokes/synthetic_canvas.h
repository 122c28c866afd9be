// Canvases built in code for the stroke tests: shaded discs ("spheres") with analytic silhouette
// distance, gradient and tangent fields, so expected directions and weights are known exactly.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "canvas/canvas.h"

namespace relievo::test {

struct Disc {
  glm::vec2 center{0.0f};  ///< pixels
  float radius = 1.0f;     ///< pixels
  int32_t object = 0;
};

/// A canvas of disjoint discs, each shaded as a sphere lit from the upper left. detail(x, y) gives the
/// red channel at pixel centres (default 0.5). Background: object kBackground, detail 0, shade and target black.
inline Canvas make_disc_canvas(int width, int height, const std::vector<Disc>& discs,
                               const std::function<float(float, float)>& detail = {}) {
  Canvas c;
  c.width = width;
  c.height = height;
  c.shade = Image<glm::vec3>(width, height, glm::vec3(0.0f));
  c.target = Image<glm::vec3>(width, height, glm::vec3(0.0f));
  c.albedo = Image<glm::vec3>(width, height, glm::vec3(0.0f));
  c.normal = Image<glm::vec3>(width, height, glm::vec3(0.0f));
  c.depth = Image<float>(width, height, std::numeric_limits<float>::infinity());
  c.detail = Image<float>(width, height, 0.0f);
  c.object_id = Image<int32_t>(width, height, kBackground);
  c.silhouette = Image<uint8_t>(width, height, 0);
  c.silhouette_distance = Image<float>(width, height, 0.0f);
  c.distance_gradient = Image<glm::vec2>(width, height, glm::vec2(0.0f));
  c.tangent = Image<glm::vec2>(width, height, glm::vec2(0.0f));
  const glm::vec3 light = glm::normalize(glm::vec3(-0.4f, 0.5f, 0.8f));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      // Nearest silhouette over all discs (signed distance, positive inside).
      float nearest = std::numeric_limits<float>::infinity();
      const Disc* inside = nullptr;
      const Disc* closest = nullptr;
      for (const Disc& d : discs) {
        const float from_centre = glm::distance(p, d.center);
        const float to_edge = std::abs(d.radius - from_centre);
        if (from_centre < d.radius) inside = &d;
        if (to_edge < nearest) {
          nearest = to_edge;
          closest = &d;
        }
      }
      if (closest != nullptr) {
        c.silhouette_distance(x, y) = nearest;
        const glm::vec2 offset = p - closest->center;
        const float length = glm::length(offset);
        if (length > 1e-4f) {
          // Gradient of the distance: toward the centre inside, away from it outside.
          const glm::vec2 g = (inside == closest ? -1.0f : 1.0f) * offset / length;
          c.distance_gradient(x, y) = g;
          c.tangent(x, y) = glm::vec2(-g.y, g.x);
        }
      }
      if (inside == nullptr) continue;
      const glm::vec2 q = (p - inside->center) / inside->radius;
      const glm::vec3 n(q.x, -q.y, std::sqrt(std::max(0.0f, 1.0f - glm::dot(q, q))));
      const float red = detail ? detail(p.x, p.y) : 0.5f;
      const glm::vec3 albedo(red, 0.45f, 0.3f);
      c.object_id(x, y) = inside->object;
      c.detail(x, y) = red;
      c.albedo(x, y) = albedo;
      c.normal(x, y) = n;
      c.depth(x, y) = 10.0f - n.z * inside->radius * 0.01f;
      const float lit = 0.2f + 0.8f * std::max(0.0f, glm::dot(n, light));
      c.shade(x, y) = glm::vec3(lit);
      c.target(x, y) = albedo * lit;
    }
  // Silhouette pixels: covered pixels with a 4-neighbour of another object.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int32_t id = c.object_id(x, y);
      if (id == kBackground) continue;
      const bool edge = c.object_id.clamped(x - 1, y) != id || c.object_id.clamped(x + 1, y) != id ||
                        c.object_id.clamped(x, y - 1) != id || c.object_id.clamped(x, y + 1) != id ||
                        x == 0 || y == 0 || x == width - 1 || y == height - 1;
      c.silhouette(x, y) = edge ? 1 : 0;
    }
  return c;
}

/// Covered pixels of a canvas as a sampler mask.
inline Image<uint8_t> coverage_mask(const Canvas& c) {
  Image<uint8_t> mask(c.width, c.height, 0);
  for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = c.object_id.pixels[i] != kBackground;
  return mask;
}

}  // namespace relievo::test
