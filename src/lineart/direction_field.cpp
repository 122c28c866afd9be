#include "lineart/direction_field.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/canvas.h"

namespace relievo {

namespace {

std::vector<float> gaussian_kernel(float sigma) {
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> kernel(size_t(2 * radius + 1));
  for (int i = -radius; i <= radius; ++i) kernel[size_t(i + radius)] = std::exp(-0.5f * float(i * i) / (sigma * sigma));
  return kernel;
}

// One separable pass over interleaved channels (`channels` floats per pixel), horizontal or vertical;
// outside the image counts as zero (the normalised convolution divides by the blurred weight anyway).
void blur_pass(std::vector<float>& data, int w, int h, int channels, const std::vector<float>& kernel,
               bool horizontal) {
  const int radius = int(kernel.size() / 2);
  std::vector<float> line, out;
  const int length = horizontal ? w : h, lines = horizontal ? h : w;
  line.resize(size_t(length * channels));
  out.resize(line.size());
  for (int l = 0; l < lines; ++l) {
    for (int i = 0; i < length; ++i) {
      const size_t pixel = horizontal ? size_t(l) * size_t(w) + size_t(i) : size_t(i) * size_t(w) + size_t(l);
      for (int c = 0; c < channels; ++c) line[size_t(i * channels + c)] = data[pixel * size_t(channels) + size_t(c)];
    }
    for (int i = 0; i < length; ++i)
      for (int c = 0; c < channels; ++c) {
        float sum = 0.0f;
        for (int k = -radius; k <= radius; ++k) {
          const int j = i + k;
          if (j >= 0 && j < length) sum += kernel[size_t(k + radius)] * line[size_t(j * channels + c)];
        }
        out[size_t(i * channels + c)] = sum;
      }
    for (int i = 0; i < length; ++i) {
      const size_t pixel = horizontal ? size_t(l) * size_t(w) + size_t(i) : size_t(i) * size_t(w) + size_t(l);
      for (int c = 0; c < channels; ++c) data[pixel * size_t(channels) + size_t(c)] = out[size_t(i * channels + c)];
    }
  }
}

}  // namespace

Image<glm::vec2> filter_directions(const Image<glm::vec2>& directions, const Image<float>& weight,
                                   const Image<int32_t>& mask, float sigma, Image<float>* coherence) {
  const int w = directions.width, h = directions.height;
  Image<glm::vec2> result(w, h, glm::vec2(0.0f));
  if (coherence) coherence->reset(w, h, 0.0f);
  // Normalised convolution: background pixels carry zero weight, so nothing leaks in from outside.
  std::vector<float> data(size_t(w) * size_t(h) * 3, 0.0f);
  for (size_t i = 0; i < directions.pixels.size(); ++i) {
    if (mask.pixels[i] == kBackground) continue;
    const glm::vec2 d = directions.pixels[i];
    const float wt = weight.pixels[i];
    data[3 * i + 0] = wt * (d.x * d.x - d.y * d.y);
    data[3 * i + 1] = wt * (2.0f * d.x * d.y);
    data[3 * i + 2] = wt;
  }
  if (sigma > 0.0f) {
    const std::vector<float> kernel = gaussian_kernel(sigma);
    blur_pass(data, w, h, 3, kernel, true);
    blur_pass(data, w, h, 3, kernel, false);
  }
  for (size_t i = 0; i < directions.pixels.size(); ++i) {
    if (mask.pixels[i] == kBackground) continue;
    const glm::vec2 t(data[3 * i], data[3 * i + 1]);
    const float length = glm::length(t);
    if (!(length > 1e-12f) || !(data[3 * i + 2] > 1e-12f)) continue;
    const float angle = 0.5f * std::atan2(t.y, t.x);
    result.pixels[i] = {std::cos(angle), std::sin(angle)};
    if (coherence) coherence->pixels[i] = std::min(length / data[3 * i + 2], 1.0f);
  }
  return result;
}

glm::vec2 direction_at(const Image<glm::vec2>& field, glm::vec2 p, glm::vec2 previous) {
  const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
  if (!field.contains(x, y)) return glm::vec2(0.0f);
  // Bilinear over the four nearest pixels, each turned to agree with `previous` first.
  const float fx = p.x - 0.5f - std::floor(p.x - 0.5f), fy = p.y - 0.5f - std::floor(p.y - 0.5f);
  const int ax = int(std::floor(p.x - 0.5f)), ay = int(std::floor(p.y - 0.5f));
  glm::vec2 reference = previous == glm::vec2(0.0f) ? field(x, y) : previous;
  glm::vec2 sum(0.0f);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      glm::vec2 d = field.clamped(ax + i, ay + j);
      if (glm::dot(d, reference) < 0.0f) d = -d;
      sum += d * ((i ? fx : 1.0f - fx) * (j ? fy : 1.0f - fy));
    }
  const float length = glm::length(sum);
  return length > 1e-6f ? sum / length : glm::vec2(0.0f);
}

Image<float> gaussian_blur(const Image<float>& image, float sigma) {
  Image<float> result = image;
  if (!(sigma > 0.0f) || image.empty()) return result;
  const std::vector<float> kernel = gaussian_kernel(sigma);
  // Normalised at the borders: the image and a ones image are blurred alike and divided.
  std::vector<float> data(image.pixels.size() * 2);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    data[2 * i] = image.pixels[i];
    data[2 * i + 1] = 1.0f;
  }
  blur_pass(data, image.width, image.height, 2, kernel, true);
  blur_pass(data, image.width, image.height, 2, kernel, false);
  for (size_t i = 0; i < image.pixels.size(); ++i) result.pixels[i] = data[2 * i] / data[2 * i + 1];
  return result;
}

}  // namespace relievo
