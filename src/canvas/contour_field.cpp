#include "canvas/contour_field.h"

#include <cmath>
#include <limits>

namespace relievo {

Image<glm::vec2> unit_gradient(const Image<float>& field, float min_length) {
  Image<glm::vec2> result;
  unit_gradient(field, &result, min_length);
  return result;
}

void unit_gradient(const Image<float>& field, Image<glm::vec2>* result, float min_length) {
  const int w = field.width, h = field.height;
  result->reset(w, h, glm::vec2(0.0f));
  if (w < 2 || h < 2) return;
  const float min_squared = min_length * min_length;
  for (int y = 0; y < h; ++y) {
    const float* row = field.pixels.data() + size_t(y) * size_t(w);
    const float* above = y > 0 ? row - w : row;
    const float* below = y + 1 < h ? row + w : row;
    const float y_scale = (y > 0 && y + 1 < h) ? 0.5f : 1.0f;
    glm::vec2* out = result->pixels.data() + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) {
      const int xa = x > 0 ? x - 1 : x, xb = x + 1 < w ? x + 1 : x;
      const float gx = (row[xb] - row[xa]) * (xb - xa == 2 ? 0.5f : 1.0f);
      const float gy = (below[x] - above[x]) * y_scale;
      const float squared = gx * gx + gy * gy;
      // inf - inf is NaN and inf² is inf: both fail this test, as intended.
      if (squared >= min_squared && squared < std::numeric_limits<float>::infinity())
        out[x] = glm::vec2(gx, gy) * (1.0f / std::sqrt(squared));
    }
  }
}

Image<glm::vec2> contour_tangent(const Image<glm::vec2>& gradient) {
  Image<glm::vec2> result;
  contour_tangent(gradient, &result);
  return result;
}

void contour_tangent(const Image<glm::vec2>& gradient, Image<glm::vec2>* result) {
  result->reset(gradient.width, gradient.height);
  for (size_t i = 0; i < gradient.pixels.size(); ++i)
    result->pixels[i] = glm::vec2(-gradient.pixels[i].y, gradient.pixels[i].x);
}

}  // namespace relievo
