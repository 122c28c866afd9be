#include "canvas/tile_order.h"

#include <algorithm>
#include <array>

#include "canvas/raster.h"

namespace relievo {

namespace {

// Spreads the low 16 bits of v to the even bits (half a Morton code).
uint32_t spread_bits(uint32_t v) {
  v &= 0xffffu;
  v = (v | (v << 8)) & 0x00ff00ffu;
  v = (v | (v << 4)) & 0x0f0f0f0fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

}  // namespace

const std::vector<uint32_t>& ScreenTileOrder::sort(const std::vector<glm::uvec3>& triangles,
                                                   const std::vector<glm::vec4>& clip, int width, int height,
                                                   bool keep_back_faces) {
  const int tile = std::max(16, (std::max(width, height) + 255) / 256);  // at most 256 × 256 tiles
  const int tiles_x = std::max(1, (width + tile - 1) / tile),
            tiles_y = std::max(1, (height + tile - 1) / tile);
  const uint32_t culled_key =
      (spread_bits(uint32_t(tiles_x - 1)) | (spread_bits(uint32_t(tiles_y - 1)) << 1)) + 1;
  key_.resize(triangles.size());
  count_.assign(size_t(culled_key) + 1, 0u);
  for (size_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    const glm::vec4 a = clip[t.x];
    uint32_t key = 0;  // behind the eye or not finite: anywhere
    if (!keep_back_faces && !raster_detail::front_facing({a, clip[t.y], clip[t.z]})) {
      key = culled_key;
    } else if (a.w > 0.0f) {
      const float tx = (a.x / a.w * 0.5f + 0.5f) * float(tiles_x);
      const float ty = (0.5f - a.y / a.w * 0.5f) * float(tiles_y);
      // Compare before converting: far outside (or NaN) clamps without overflowing the int conversion.
      const int x = tx >= 0.0f ? (tx < float(tiles_x) ? int(tx) : tiles_x - 1) : 0;
      const int y = ty >= 0.0f ? (ty < float(tiles_y) ? int(ty) : tiles_y - 1) : 0;
      key = spread_bits(uint32_t(x)) | (spread_bits(uint32_t(y)) << 1);
    }
    key_[f] = key;
    ++count_[key];
  }
  culled_ = count_[culled_key];
  uint32_t offset = 0;
  for (uint32_t& c : count_) {
    const uint32_t n = c;
    c = offset;
    offset += n;
  }
  order_.resize(triangles.size());
  sorted_.resize(triangles.size());
  for (size_t f = 0; f < key_.size(); ++f) {
    const uint32_t slot = count_[key_[f]]++;
    order_[slot] = uint32_t(f);
    sorted_[slot] = triangles[f];
  }
  order_.resize(triangles.size() - culled_);
  sorted_.resize(order_.size());
  return order_;
}

}  // namespace relievo
