#include "lineart/direction_field.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/canvas.h"
#include "core/memory.h"
#include "core/parallel.h"

namespace relievo {

namespace {

// A zeroed buffer of n floats advised as huge pages before it is first written: canvas-sized scratch
// would otherwise pay a page fault every 4 KiB.
std::vector<float> scratch(size_t n) {
  std::vector<float> buffer;
  buffer.reserve(n);
  advise_huge_pages(buffer.data(), n * sizeof(float));
  buffer.assign(n, 0.0f);
  return buffer;
}

// Radius of each of three box filters whose succession approximates a Gaussian of standard deviation
// sigma (the variance of a box of width 2r + 1 is ((2r + 1)² − 1) / 12).
int box_radius(float sigma) {
  const float width = std::sqrt(12.0f * sigma * sigma / 3.0f + 1.0f);
  return std::max(1, int(std::lround((width - 1.0f) / 2.0f)));
}

// Three box passes along every row (horizontal) or column over interleaved channels (`channels` floats
// per pixel), by running sums; outside the image counts as zero (callers normalise by a blurred weight).
// Columns are summed a whole row at a time, so memory is read in order.
void blur_pass(std::vector<float>& data, int w, int h, int channels, float sigma, bool horizontal) {
  const int radius = box_radius(sigma);
  const float scale = 1.0f / float(2 * radius + 1);
  if (horizontal) {
    parallel_for(size_t(h), 0, [&](size_t l) {
      std::vector<float> line(static_cast<size_t>(w)), out(static_cast<size_t>(w));
      for (int c = 0; c < channels; ++c) {
        float* base = data.data() + l * size_t(w) * size_t(channels) + size_t(c);
        for (int i = 0; i < w; ++i) line[size_t(i)] = base[size_t(i) * size_t(channels)];
        for (int pass = 0; pass < 3; ++pass) {
          float sum = 0.0f;
          for (int i = 0; i <= std::min(radius, w - 1); ++i) sum += line[size_t(i)];
          for (int i = 0; i < w; ++i) {
            out[size_t(i)] = sum * scale;
            if (i + radius + 1 < w) sum += line[size_t(i + radius + 1)];
            if (i - radius >= 0) sum -= line[size_t(i - radius)];
          }
          line.swap(out);
        }
        for (int i = 0; i < w; ++i) base[size_t(i) * size_t(channels)] = line[size_t(i)];
      }
    });
    return;
  }
  // Columns in blocks of a few hundred floats, each block summed down the image a row at a time.
  const size_t row = size_t(w) * size_t(channels), block = 512;
  std::vector<float> out = scratch(data.size());
  for (int pass = 0; pass < 3; ++pass) {
    parallel_for((row + block - 1) / block, 0, [&](size_t b) {
      const size_t k0 = b * block, k1 = std::min(row, k0 + block);
      std::vector<float> sum(k1 - k0, 0.0f);
      for (int y = 0; y <= std::min(radius, h - 1); ++y)
        for (size_t k = k0; k < k1; ++k) sum[k - k0] += data[size_t(y) * row + k];
      for (int y = 0; y < h; ++y) {
        float* o = out.data() + size_t(y) * row;
        for (size_t k = k0; k < k1; ++k) o[k] = sum[k - k0] * scale;
        if (y + radius + 1 < h)
          for (size_t k = k0; k < k1; ++k) sum[k - k0] += data[size_t(y + radius + 1) * row + k];
        if (y - radius >= 0)
          for (size_t k = k0; k < k1; ++k) sum[k - k0] -= data[size_t(y - radius) * row + k];
      }
    });
    data.swap(out);
  }
}

}  // namespace

Image<glm::vec2> filter_directions(const Image<glm::vec2>& directions, const Image<float>& weight,
                                   const Image<int32_t>& mask, float sigma, Image<float>* coherence) {
  const int w = directions.width, h = directions.height;
  Image<glm::vec2> result(w, h, glm::vec2(0.0f));
  if (coherence) coherence->reset(w, h, 0.0f);
  // Normalised convolution: background pixels carry zero weight, so nothing leaks in from outside.
  std::vector<float> data = scratch(size_t(w) * size_t(h) * 3);
  for (size_t i = 0; i < directions.pixels.size(); ++i) {
    if (mask.pixels[i] == kBackground) continue;
    const glm::vec2 d = directions.pixels[i];
    const float wt = weight.pixels[i];
    data[3 * i + 0] = wt * (d.x * d.x - d.y * d.y);
    data[3 * i + 1] = wt * (2.0f * d.x * d.y);
    data[3 * i + 2] = wt;
  }
  if (sigma > 0.0f) {
    blur_pass(data, w, h, 3, sigma, true);
    blur_pass(data, w, h, 3, sigma, false);
  }
  // Back from the doubled angle: the unit t = (cos 2θ, sin 2θ) gives cos θ = √((1 + cos 2θ) / 2) ≥ 0 and
  // sin θ = ±√((1 − cos 2θ) / 2) with the sign of sin 2θ (θ ∈ (−90°, 90°], as ½ atan2 gives).
  parallel_for(size_t(h), 0, [&](size_t row) {
    for (size_t i = row * size_t(w); i < (row + 1) * size_t(w); ++i) {
      if (mask.pixels[i] == kBackground) continue;
      const glm::vec2 t(data[3 * i], data[3 * i + 1]);
      const float length = glm::length(t);
      if (!(length > 1e-12f) || !(data[3 * i + 2] > 1e-12f)) continue;
      const float c = std::clamp(t.x / length, -1.0f, 1.0f);
      const float sine = std::sqrt(0.5f * (1.0f - c));
      result.pixels[i] = {std::sqrt(0.5f * (1.0f + c)), t.y < 0.0f ? -sine : sine};
      if (coherence) coherence->pixels[i] = std::min(length / data[3 * i + 2], 1.0f);
    }
  });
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

Image<float> box_gaussian_blur(const Image<float>& image, float sigma) {
  Image<float> result = image;
  if (!(sigma > 0.0f) || image.empty()) return result;
  // Normalised at the borders: the image and a ones image are blurred alike and divided.
  std::vector<float> data = scratch(image.pixels.size() * 2);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    data[2 * i] = image.pixels[i];
    data[2 * i + 1] = 1.0f;
  }
  blur_pass(data, image.width, image.height, 2, sigma, true);
  blur_pass(data, image.width, image.height, 2, sigma, false);
  for (size_t i = 0; i < image.pixels.size(); ++i) result.pixels[i] = data[2 * i] / data[2 * i + 1];
  return result;
}

}  // namespace relievo
