#include "lineart/lic.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/canvas.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "lineart/fishbone.h"

namespace relievo {

namespace {

// The convolution at the field's own resolution.
Image<float> convolve(const Image<glm::vec2>& field, const Image<int32_t>& mask, uint64_t seed,
                      const LicParams& params) {
  // The noise is drawn once, in pixel order, so the picture does not depend on the thread count.
  Image<float> noise(field.width, field.height, 0.0f);
  Rng rng(seed, 0x11c);
  for (float& v : noise.pixels) v = rng.uniform();
  const int steps = int(std::lround(params.length));
  Image<float> lic(field.width, field.height, 1.0f);
  parallel_for(size_t(field.height), 0, [&](size_t row) {
    const int y = int(row);
    for (int x = 0; x < field.width; ++x) {
      if (mask(x, y) == kBackground) continue;
      const TraceDomain domain{&mask, mask(x, y)};
      const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
      const std::vector<glm::vec2> line = trace_streamline(field, domain, centre, 1.0f, steps);
      double sum = 0.0;
      for (glm::vec2 p : line) sum += noise.clamped(int(std::floor(p.x)), int(std::floor(p.y)));
      const float mean = float(sum / double(line.size()));
      // A mean of n uniform samples spreads by 1/√(12 n): the gain gives long and short streamlines
      // (and lone pixels) the same spread.
      const float gain = params.spread * std::sqrt(12.0f * float(line.size()));
      lic(x, y) = std::clamp(0.5f + (mean - 0.5f) * gain, 0.0f, 1.0f);
    }
  });
  return lic;
}

// The centre pixel of every f×f block (clamped to the image).
template <class T>
Image<T> block_centres(const Image<T>& image, int f) {
  Image<T> small((image.width + f - 1) / f, (image.height + f - 1) / f);
  for (int j = 0; j < small.height; ++j)
    for (int i = 0; i < small.width; ++i) small(i, j) = image.clamped(i * f + f / 2, j * f + f / 2);
  return small;
}

}  // namespace

Image<float> line_integral_convolution(const Image<glm::vec2>& field, const Image<int32_t>& mask,
                                       uint64_t seed, const LicParams& params) {
  if (field.width != mask.width || field.height != mask.height)
    throw InputError("line_integral_convolution: the field and the mask differ in size");
  if (!(params.length >= 1.0f && params.length <= 256.0f))
    throw InputError("line_integral_convolution: the length must lie in [1, 256] pixels");
  if (params.max_width < 16) throw InputError("line_integral_convolution: max_width must be at least 16");
  int f = 1;
  while ((field.width + f - 1) / f > params.max_width) f *= 2;
  if (f == 1) return convolve(field, mask, seed, params);
  LicParams reduced = params;
  reduced.length = std::max(1.0f, params.length / float(f));
  const Image<float> small = convolve(block_centres(field, f), block_centres(mask, f), seed, reduced);
  Image<float> lic(field.width, field.height, 1.0f);
  const float to_small = 1.0f / float(f);
  parallel_for(size_t(field.height), 0, [&](size_t row) {
    const int y = int(row);
    for (int x = 0; x < field.width; ++x)
      if (mask(x, y) != kBackground)
        lic(x, y) = sample_bilinear(small, {(float(x) + 0.5f) * to_small, (float(y) + 0.5f) * to_small});
  });
  return lic;
}

}  // namespace relievo
