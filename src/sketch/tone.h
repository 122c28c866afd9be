// Tone preprocessing of the pencil sketch (Wang et al., §3.1): luminance of a picture, high-band
// sharpening, the contrast curve (a cubic B-spline whose two inner weights the user sets) and the
// quantisation to ten tone levels that the graphite density follows.
#pragma once

#include <cstdint>

#include "core/image.h"
#include "core/png.h"

namespace relievo {

/// Number of tone levels a pencil sketch is drawn with (the paper's [0, 9]).
inline constexpr int kToneLevels = 10;

/// Luma of an sRGB-encoded picture, [0, 1] (0.2126 R' + 0.7152 G' + 0.0722 B'; alpha ignored).
Image<float> luminance_of(const Image<Rgba8>& picture);

/// The image resampled to width × height by area averaging (box filter over each target pixel's
/// footprint; bilinear when enlarging). @throws InputError for an empty image or a size below 1.
Image<float> resample(const Image<float>& image, int width, int height);

/// High-band sharpening: image + amount · (image − Gσ * image), clamped to [0, 1].
/// @param sigma  pixels, > 0; amount >= 0 (0 returns the image)
Image<float> sharpen_high_band(const Image<float>& image, float amount, float sigma);

/// The contrast curve: a cubic B-spline on the clamped knot vector (0,0,0,0,1,1,1,1) — on four control
/// points the Bézier curve — with control points P_i = (i/3, i/3 + w_i), w0 = w3 = 0, so it runs from
/// (0, 0) to (1, 1); x(s) = s, hence y(x) = Σ B_i,3(x) (i/3 + w_i). w1 < 0 darkens the shadows, w2 > 0
/// lightens the highlights (an S curve). Monotone non-decreasing exactly when the control ordinates are:
/// 0 ≤ 1/3 + w1 ≤ 2/3 + w2 ≤ 1.
struct ContrastCurve {
  float w1 = -0.12f;  ///< in [-1/3, 1/3]
  float w2 = 0.12f;   ///< in [-1/3, 1/3], with w1 − w2 ≤ 1/3

  /// True when the weights give a monotone curve (see above).
  bool monotone() const;
  /// y(x) for x in [0, 1] (clamped).
  float operator()(float x) const;
};

/// The curve applied to every pixel. @throws InputError when the curve is not monotone.
Image<float> apply_contrast(const Image<float>& image, const ContrastCurve& curve);

/// The tone level of a value in [0, 1]: floor(v · 10) clamped to [0, 9] (0 darkest, 9 lightest).
inline int tone_level(float value) {
  const int level = int(value * float(kToneLevels));
  return level < 0 ? 0 : (level >= kToneLevels ? kToneLevels - 1 : level);
}

/// The grey a tone level stands for: level / 9 (0 black, 1 white).
inline float level_tone(int level) {
  return float(level) / float(kToneLevels - 1);
}

/// Every pixel's tone level (values 0 … 9).
Image<uint8_t> quantize_tone(const Image<float>& image);

}  // namespace relievo
