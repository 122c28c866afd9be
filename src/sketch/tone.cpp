#include "sketch/tone.h"

#include <algorithm>
#include <cmath>

#include "core/blur.h"
#include "core/error.h"
#include "core/parallel.h"

namespace relievo {

Image<float> luminance_of(const Image<Rgba8>& picture) {
  Image<float> luma(picture.width, picture.height);
  for (size_t i = 0; i < luma.pixels.size(); ++i) {
    const Rgba8 c = picture.pixels[i];
    luma.pixels[i] = (0.2126f * float(c.r) + 0.7152f * float(c.g) + 0.0722f * float(c.b)) / 255.0f;
  }
  return luma;
}

namespace {

// The source pixels one target pixel of an axis takes, from `first` on, with their weights.
struct Footprint {
  int first = 0;
  std::vector<float> weights;
};

std::vector<Footprint> footprints(int source, int target) {
  std::vector<Footprint> result(static_cast<size_t>(target));
  const double scale = double(source) / double(target);
  for (int t = 0; t < target; ++t) {
    Footprint& f = result[size_t(t)];
    if (scale <= 1.0) {  // enlarging: linear interpolation between the two nearest centres
      const double x = (t + 0.5) * scale - 0.5;
      const int x0 = std::clamp(int(std::floor(x)), 0, source - 1), x1 = std::min(x0 + 1, source - 1);
      const float u = float(std::clamp(x - x0, 0.0, 1.0));
      f.first = x0;
      f.weights = x1 == x0 ? std::vector<float>{1.0f} : std::vector<float>{1.0f - u, u};
      continue;
    }
    const double a = t * scale, b = (t + 1) * scale;
    f.first = int(std::floor(a));
    for (int s = f.first; s < int(std::ceil(b)) && s < source; ++s)
      f.weights.push_back(float((std::min(b, s + 1.0) - std::max(a, double(s))) / scale));
  }
  return result;
}

}  // namespace

Image<float> resample(const Image<float>& image, int width, int height) {
  if (image.empty() || width < 1 || height < 1) throw InputError("cannot resample an empty image");
  if (width == image.width && height == image.height) return image;
  const std::vector<Footprint> fx = footprints(image.width, width), fy = footprints(image.height, height);
  Image<float> rows(width, image.height), result(width, height);
  parallel_for(size_t(image.height), 0, [&](size_t y) {
    for (int x = 0; x < width; ++x) {
      float sum = 0.0f;
      const Footprint& f = fx[size_t(x)];
      for (size_t k = 0; k < f.weights.size(); ++k) sum += f.weights[k] * image(f.first + int(k), int(y));
      rows(x, int(y)) = sum;
    }
  });
  parallel_for(size_t(height), 0, [&](size_t y) {
    const Footprint& f = fy[y];
    for (int x = 0; x < width; ++x) {
      float sum = 0.0f;
      for (size_t k = 0; k < f.weights.size(); ++k) sum += f.weights[k] * rows(x, f.first + int(k));
      result(x, int(y)) = sum;
    }
  });
  return result;
}

Image<float> sharpen_high_band(const Image<float>& image, float amount, float sigma) {
  if (!(amount > 0.0f)) return image;
  const Image<float> low = gaussian_blur(image, sigma);
  Image<float> result(image.width, image.height);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    result.pixels[i] = std::clamp(image.pixels[i] + amount * (image.pixels[i] - low.pixels[i]), 0.0f, 1.0f);
  return result;
}

bool ContrastCurve::monotone() const {
  const float p1 = 1.0f / 3.0f + w1, p2 = 2.0f / 3.0f + w2;
  return std::isfinite(w1) && std::isfinite(w2) && p1 >= 0.0f && p1 <= p2 && p2 <= 1.0f;
}

float ContrastCurve::operator()(float x) const {
  const float s = std::clamp(x, 0.0f, 1.0f), r = 1.0f - s;
  const float p1 = 1.0f / 3.0f + w1, p2 = 2.0f / 3.0f + w2;
  // Bernstein form of the clamped cubic B-spline on four control points; P0 = 0 drops out, P3 = 1.
  return 3.0f * r * r * s * p1 + 3.0f * r * s * s * p2 + s * s * s;
}

Image<float> apply_contrast(const Image<float>& image, const ContrastCurve& curve) {
  if (!curve.monotone())
    throw InputError("the contrast weights " + std::to_string(curve.w1) + "," + std::to_string(curve.w2) +
                     " give a curve that is not monotone (need 0 <= 1/3 + w1 <= 2/3 + w2 <= 1)");
  // A table of 4096 steps: the curve is smooth, the table's error stays below 1e-4.
  constexpr int kSteps = 4096;
  std::vector<float> table(kSteps + 1);
  for (int i = 0; i <= kSteps; ++i) table[size_t(i)] = curve(float(i) / kSteps);
  Image<float> result(image.width, image.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float t = std::clamp(image.pixels[i], 0.0f, 1.0f) * kSteps;
    const int k = std::min(int(t), kSteps - 1);
    result.pixels[i] = table[size_t(k)] + (t - float(k)) * (table[size_t(k) + 1] - table[size_t(k)]);
  }
  return result;
}

Image<uint8_t> quantize_tone(const Image<float>& image) {
  Image<uint8_t> levels(image.width, image.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) levels.pixels[i] = uint8_t(tone_level(image.pixels[i]));
  return levels;
}

}  // namespace relievo
