#include "canvas/contour_field.h"

#include <cmath>

namespace relievo {

Image<glm::vec2> unit_gradient(const Image<float>& field, float min_length) {
  const int w = field.width, h = field.height;
  Image<glm::vec2> result(w, h, glm::vec2(0.0f));
  if (w < 2 || h < 2) return result;
  for (int y = 0; y < h; ++y) {
    const int ya = y > 0 ? y - 1 : y, yb = y + 1 < h ? y + 1 : y;
    for (int x = 0; x < w; ++x) {
      const int xa = x > 0 ? x - 1 : x, xb = x + 1 < w ? x + 1 : x;
      const float gx = (field(xb, y) - field(xa, y)) / float(xb - xa);
      const float gy = (field(x, yb) - field(x, ya)) / float(yb - ya);
      const float length = std::sqrt(gx * gx + gy * gy);
      if (std::isfinite(length) && length >= min_length) result(x, y) = glm::vec2(gx, gy) / length;
    }
  }
  return result;
}

Image<glm::vec2> contour_tangent(const Image<glm::vec2>& gradient) {
  Image<glm::vec2> result(gradient.width, gradient.height);
  for (size_t i = 0; i < gradient.pixels.size(); ++i)
    result.pixels[i] = glm::vec2(-gradient.pixels[i].y, gradient.pixels[i].x);
  return result;
}

}  // namespace relievo
