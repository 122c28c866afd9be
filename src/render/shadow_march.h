// ShadowMarcher: render/shading.h formula 2 (the self-shadowing march toward a point light) on a decoded
// height map, fast: samples are stepped in texel space on a border-padded copy of the map (no clamping
// per tap), and a grid of tile bounds lets the march skip, a tile at a time, samples whose ray height
// already clears the highest texel their bilinear footprint can reach. Skipped samples could never
// register a hit (the ray only rises toward the light), so visibility() equals visibility_plain(),
// sample for sample; both evaluate formula 2 (up to float rounding in where a sample lands).
//
// A light of size (formula 2b in shading.h): with light_size > 0 an occluder at horizontal distance s
// from the shaded point is tested against the height low-passed over about light_size · s texels, the
// penumbra a light of that angular radius throws there. The low-passed heights come from a pyramid of
// the map (each level the previous one filtered with [1 3 3 1] / 8 and halved), interpolated between
// the two levels around log2(light_size · s) (itself interpolated linearly between powers of two). Near
// the point the heights are the map's own, so small strokes still shade their neighbours; far away the
// shadow follows the relief's smooth shape instead of every stroke on its rim. low_pass_level_count and
// low_pass_pyramid build that pyramid for the viewer's GPU march too (shaders/relief_shadow.frag).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

/// The most levels a low-pass pyramid has: penumbrae up to 16 texels wide.
inline constexpr int kLowPassMaxLevels = 5;

/// How many levels of the low-pass pyramid formula 2b reads on a width × height map: levels are added
/// while the penumbra can reach them (level ℓ + 1 exists when 2^ℓ < light_size · the map's diagonal in
/// texels) and the last level still has room to halve (both sides ≥ 2), up to kLowPassMaxLevels. 1 for a
/// point light (light_size 0); light_size = +infinity gives every level the map has room for.
int low_pass_level_count(int width, int height, float light_size);

/// The low-pass pyramid of formula 2b, as ShadowMarcher reads it. Level 0 is `heights`; level ℓ + 1 is
/// level ℓ filtered with [1 3 3 1] / 8 per axis (border texels repeated) and halved, ⌈w / 2⌉ × ⌈h / 2⌉,
/// its texel k centred between texels 2k and 2k + 1 of level ℓ. So texel (k, m) of level ℓ is centred at
/// map texel position ((k + ½)·2^ℓ, (m + ½)·2^ℓ), and an odd-sized level reaches half a texel past the map.
/// Formula 2b samples every level bilinearly with border clamping at its own size.
/// @param heights  not empty
/// @param count    levels wanted, 1 … (low_pass_level_count); fewer when a level is too small to halve
std::vector<Image<float>> low_pass_pyramid(const Image<float>& heights, int count);

class ShadowMarcher {
 public:
  /// @param heights     decoded heights, relief units, texel (i, j) centred at relief ((i + ½)·cell,
  ///                    aspect − (j + ½)·cell)
  /// @param top         the largest height (formula 2's `top`)
  /// @param light_size  the light's angular radius as a slope (tan), ≥ 0; 0 = a point light, formula 2
  ///                    exactly
  ShadowMarcher(const Image<float>& heights, float cell, float aspect, float top, float light_size = 0.0f);

  /// 1 lit, 0 shadowed: formula 2 (2b with a light size) for surface point p (relief space) and a light.
  float visibility(glm::vec3 p, glm::vec3 light, int shadow_max) const;
  /// The same without the tile skips: every sample evaluated (the reference for tests).
  float visibility_plain(glm::vec3 p, glm::vec3 light, int shadow_max) const;

  /// The bilinear, border-clamped height at a continuous texel position (texel (i, j) centred at i + ½, j +
  /// ½).
  float height_at_texel(glm::vec2 t) const;
  /// The occluder height the march tests at texel position t for a sample s texels (horizontally) away
  /// from the shaded point: height_at_texel(t) when light_size · s ≤ 1, the low-passed height beyond.
  float occluder_height(glm::vec2 t, float s) const;

 private:
  // One level of the pyramid: level ℓ has texels 2^ℓ map texels wide.
  struct Level {
    int width = 0, height = 0;
    float inverse_scale = 1.0f;  ///< 2^−ℓ
    std::vector<float> padded;   ///< (width + 3) × (height + 3): the level, its border repeated once
                                 ///< before and twice after
    std::vector<float> bound;    ///< per map tile: the most a sample of this level or a coarser one can
                                 ///< read from a position within one texel of the tile (later samples of
                                 ///< a march only use coarser levels)
  };

  template <bool kSkip>
  float march(glm::vec3 p, glm::vec3 light, int shadow_max) const;
  // The level (0 … levels − 1, fractional) for a sample s texels away.
  float level_at(float s) const;
  // The most any sample from one at `level` (level_at of its distance) on, while within a texel of tile
  // (tx, ty), can read.
  float bound(int tx, int ty, float level) const;
  // occluder_height at a level.
  float height_at_level(glm::vec2 t, float level) const;
  float level_height(const Level& level, glm::vec2 t) const;
  void add_bounds();

  static constexpr int kTile = 8;  ///< map texels per tile side
  int width_ = 0, height_ = 0;
  float cell_, aspect_, top_, light_size_;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<Level> levels_;  ///< level 0 is the map; one level when light_size is 0
};

}  // namespace relievo
