// Synthetic canvases for the form tests and benchmarks: depth and object-id layers of simple scenes seen
// straight on, built in code.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/image.h"

namespace relievo::test {

/// A depth + object-id pair, background depth +inf and id −1 (as the canvas has them).
struct DepthScene {
  Image<float> depth;
  Image<int32_t> object_id;

  DepthScene(int w, int h) : depth(w, h, std::numeric_limits<float>::infinity()), object_id(w, h, -1) {}
  void set(int i, int j, float d, int32_t id) {
    depth(i, j) = d;
    object_id(i, j) = id;
  }
};

/// Distance of pixel (i, j)'s centre from the point (cx, cy), pixels.
inline float pixel_distance(int i, int j, float cx, float cy) {
  return std::hypot(float(i) + 0.5f - cx, float(j) + 0.5f - cy);
}

/// Height of a sphere of radius r above its equator at distance rho from its axis (0 beyond r).
inline float sphere_height(float rho, float r) {
  return rho < r ? std::sqrt(r * r - rho * rho) : 0.0f;
}

/// Adds a hemisphere of radius r pixels centred at (cx, cy), object `id`, its equator at view depth
/// `base_depth`, one pixel being `unit` camera units (an orthographic view straight onto it).
/// `inverted` makes it a bowl: the same profile, receding instead of coming nearer.
inline void add_hemisphere(DepthScene* scene, float cx, float cy, float r, float base_depth, float unit,
                           int32_t id = 0, bool inverted = false) {
  for (int j = 0; j < scene->depth.height; ++j)
    for (int i = 0; i < scene->depth.width; ++i) {
      const float rho = pixel_distance(i, j, cx, cy);
      if (rho >= r) continue;
      const float height = unit * sphere_height(rho, r);
      scene->set(i, j, inverted ? base_depth + height : base_depth - height, id);
    }
}

/// Adds the axis-aligned rectangle [x0, x1) × [y0, y1) of pixels at constant view depth.
inline void add_rectangle(DepthScene* scene, int x0, int y0, int x1, int y1, float depth, int32_t id) {
  for (int j = y0; j < y1; ++j)
    for (int i = x0; i < x1; ++i) scene->set(i, j, depth, id);
}

/// A W×H sphere-and-box scene: a wall (object 0) with a margin of background, a hemisphere resting on it
/// and a box (object 1) standing in front of it. Used by the benchmarks and the integration tests.
inline DepthScene sphere_and_box(int w, int h) {
  DepthScene scene(w, h);
  const float unit = 1.0f / float(w);  // the canvas is 1 camera unit wide
  add_rectangle(&scene, w / 16, h / 16, w - w / 16, h - h / 16, 4.0f, 0);
  add_hemisphere(&scene, 0.38f * float(w), 0.5f * float(h), 0.25f * float(w), 4.0f, unit, 0);
  add_rectangle(&scene, int(0.68f * float(w)), int(0.3f * float(h)), int(0.85f * float(w)),
                int(0.7f * float(h)), 3.7f, 1);
  return scene;
}

}  // namespace relievo::test
