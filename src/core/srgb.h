// The sRGB transfer function (IEC 61966-2-1), exactly as GLSL code must write it to match:
//   encode(c) = c ≤ 0.0031308 ? 12.92·c : 1.055·c^(1/2.4) − 0.055
//   decode(s) = s ≤ 0.04045   ? s / 12.92 : ((s + 0.055) / 1.055)^2.4
// Colour images Relievo writes for people and for glTF (albedo.png, preview.png, outline.png) are
// sRGB-encoded; every computation happens on linear values.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

#include "core/png.h"

namespace relievo {

/// Relative luminance of a linear RGB colour (Rec. 709 / sRGB primaries).
inline float luminance(glm::vec3 linear) { return 0.2126f * linear.r + 0.7152f * linear.g + 0.0722f * linear.b; }

/// Linear [0, 1] → sRGB-encoded [0, 1] (input clamped).
inline float srgb_encode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// sRGB-encoded [0, 1] → linear [0, 1] (input clamped).
inline float srgb_decode(float encoded) {
  const float s = std::clamp(encoded, 0.0f, 1.0f);
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

inline glm::vec3 srgb_encode(glm::vec3 linear) {
  return {srgb_encode(linear.r), srgb_encode(linear.g), srgb_encode(linear.b)};
}
inline glm::vec3 srgb_decode(glm::vec3 encoded) {
  return {srgb_decode(encoded.r), srgb_decode(encoded.g), srgb_decode(encoded.b)};
}

/// Linear [0, 1] → 8-bit sRGB, rounded: to_unorm8(srgb_encode(c)), without a pow per value. The code
/// steps at the 255 linear values decode((k + 0.5) / 255); they lie at least 0.0003 apart, so a table
/// over 4096 equal buckets gives the code at each bucket's start and one comparison settles the rest.
inline uint8_t to_srgb_unorm8(float linear) {
  struct Tables {
    std::array<float, 256> steps{};     ///< steps[k]: the least linear value encoded as k + 1 (k < 255)
    std::array<uint8_t, 4097> start{};  ///< start[b]: the code of linear value b / 4096
  };
  static const Tables tables = [] {
    Tables t;
    for (int k = 0; k < 255; ++k) t.steps[size_t(k)] = srgb_decode((float(k) + 0.5f) / 255.0f);
    t.steps[255] = 2.0f;  // never reached
    int code = 0;
    for (int b = 0; b <= 4096; ++b) {
      const float value = float(b) / 4096.0f;
      while (code < 255 && t.steps[size_t(code)] <= value) ++code;
      t.start[size_t(b)] = uint8_t(code);
    }
    return t;
  }();
  if (!(linear > 0.0f)) return 0;
  if (linear >= 1.0f) return 255;
  uint8_t code = tables.start[size_t(linear * 4096.0f)];
  if (linear >= tables.steps[code]) ++code;  // at most one step inside a bucket
  return code;
}

/// Linear RGB → 8-bit sRGB, rounded, per channel (to_srgb_unorm8).
inline Rgb8 to_srgb8(glm::vec3 linear) {
  return {to_srgb_unorm8(linear.r), to_srgb_unorm8(linear.g), to_srgb_unorm8(linear.b)};
}
/// 8-bit sRGB → linear RGB.
inline glm::vec3 from_srgb8(Rgb8 encoded) {
  return srgb_decode(glm::vec3(encoded) / 255.0f);
}

}  // namespace relievo
