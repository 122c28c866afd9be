// ShadowMarcher: render/shading.h formula 2 (the self-shadowing march toward a point light) on a decoded
// height map, fast: samples are stepped in texel space on a border-padded copy of the map (no clamping
// per tap), and a grid of tile maxima lets the march skip, a tile at a time, samples whose ray height
// already clears the highest texel their bilinear footprint can reach. Skipped samples could never
// register a hit (the ray only rises toward the light), so visibility() equals visibility_plain(),
// sample for sample; both evaluate formula 2 (up to float rounding in where a sample lands).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

class ShadowMarcher {
 public:
  /// @param heights  decoded heights, relief units, texel (i, j) centred at relief ((i + ½)·cell, aspect − (j
  /// + ½)·cell)
  /// @param top      the largest height (formula 2's `top`)
  ShadowMarcher(const Image<float>& heights, float cell, float aspect, float top);

  /// 1 lit, 0 shadowed: formula 2 for surface point p (relief space) and a point light.
  float visibility(glm::vec3 p, glm::vec3 light, int shadow_max) const;
  /// The same without the tile skips: every sample evaluated (the reference for tests).
  float visibility_plain(glm::vec3 p, glm::vec3 light, int shadow_max) const;

  /// The bilinear, border-clamped height at a continuous texel position (texel (i, j) centred at i + ½, j +
  /// ½).
  float height_at_texel(glm::vec2 t) const;

 private:
  template <bool kSkip>
  float march(glm::vec3 p, glm::vec3 light, int shadow_max) const;

  static constexpr int kTile = 8;  ///< texels per tile side
  int width_ = 0, height_ = 0;
  float cell_, aspect_, top_;
  std::vector<float> padded_;  ///< (width + 3) × (height + 3): the map, its border repeated once before and twice after
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<float>
      tile_max_;  ///< over each tile grown by 2 texels on every side (bilinear footprint + slack)
};

}  // namespace relievo
