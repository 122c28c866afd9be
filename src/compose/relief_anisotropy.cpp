#include "compose/relief_anisotropy.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/blur.h"
#include "core/error.h"

namespace relievo {

ReliefAnisotropy relief_anisotropy(const Image<float>& height, const Image<glm::vec2>& direction,
                                   const Image<uint8_t>& painted, float sigma_px) {
  if (direction.width != height.width || direction.height != height.height || painted.width != height.width ||
      painted.height != height.height)
    throw InputError("relief_anisotropy: height, direction and painted differ in size");
  if (!(sigma_px > 0.0f)) throw InputError("relief_anisotropy: sigma must be > 0");
  const Image<float> blurred = gaussian_blur(height, sigma_px);
  Image<float> fine(height.width, height.height);
  for (size_t k = 0; k < fine.pixels.size(); ++k) fine.pixels[k] = height.pixels[k] - blurred.pixels[k];
  ReliefAnisotropy out;
  for (int y = 1; y + 1 < height.height; ++y)
    for (int x = 1; x + 1 < height.width; ++x) {
      const glm::vec2 u = direction(x, y);
      if (!(glm::dot(u, u) > 0.25f)) continue;
      bool inside = true;
      for (int j = -1; j <= 1 && inside; ++j)
        for (int i = -1; i <= 1 && inside; ++i) inside = painted(x + i, y + j) != 0;
      if (!inside) continue;
      const glm::vec2 g(0.5f * (fine(x + 1, y) - fine(x - 1, y)), 0.5f * (fine(x, y + 1) - fine(x, y - 1)));
      const glm::vec2 n = glm::normalize(u);
      const double along = double(glm::dot(g, n)), across = double(n.x * g.y - n.y * g.x);
      out.along += along * along;
      out.across += across * across;
      ++out.pixels;
    }
  if (out.pixels) out.along /= double(out.pixels), out.across /= double(out.pixels);
  return out;
}

}  // namespace relievo
