#include "core/blur.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace relievo {

Image<float> gaussian_blur(const Image<float>& field, float sigma) {
  const int r = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> kernel(size_t(2 * r + 1));
  float sum = 0.0f;
  for (int k = -r; k <= r; ++k)
    sum += kernel[size_t(k + r)] = std::exp(-0.5f * float(k * k) / (sigma * sigma));
  for (float& k : kernel) k /= sum;
  const int w = field.width, h = field.height;
  Image<float> rows(w, h), out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc = 0.0f;
      for (int k = -r; k <= r; ++k) acc += kernel[size_t(k + r)] * field(std::clamp(x + k, 0, w - 1), y);
      rows(x, y) = acc;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc = 0.0f;
      for (int k = -r; k <= r; ++k) acc += kernel[size_t(k + r)] * rows(x, std::clamp(y + k, 0, h - 1));
      out(x, y) = acc;
    }
  return out;
}

}  // namespace relievo
