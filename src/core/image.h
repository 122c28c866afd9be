// Image<T>: a dense row-major W×H grid, the plain data every 2-D stage passes along.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/glm.hpp>
#include <vector>

#include "core/memory.h"

namespace relievo {

/// A W×H grid of T, row-major, origin top-left (x right, y down), as images are.
template <class T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> pixels;  ///< width * height values, index y * width + x

  Image() = default;
  Image(int w, int h, const T& fill = T{}) { reset(w, h, fill); }
  /// Copies get their storage advised as huge pages too (a canvas-sized copy would otherwise pay a page
  /// fault every 4 KiB as it is written).
  Image(const Image& other) : width(other.width), height(other.height) { copy_pixels(other.pixels); }
  Image& operator=(const Image& other) {
    if (this != &other) {
      width = other.width;
      height = other.height;
      copy_pixels(other.pixels);
    }
    return *this;
  }
  Image(Image&&) noexcept = default;
  Image& operator=(Image&&) noexcept = default;

  /// Makes this a w × h image of `fill`, keeping the storage when it is large enough (new storage is
  /// advised as huge pages before it is first written).
  void reset(int w, int h, const T& fill = T{}) {
    width = w;
    height = h;
    const size_t n = size_t(w) * size_t(h);
    if (pixels.capacity() < n) {
      pixels.clear();
      pixels.reserve(n);
      advise_huge_pages(pixels.data(), n * sizeof(T));
    }
    pixels.assign(n, fill);
  }

  bool empty() const { return pixels.empty(); }

 private:
  void copy_pixels(const std::vector<T>& source) {
    if (pixels.capacity() < source.size()) {
      pixels = std::vector<T>();
      pixels.reserve(source.size());
      advise_huge_pages(pixels.data(), source.size() * sizeof(T));
    }
    pixels.assign(source.begin(), source.end());
  }

 public:
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }

  T& operator()(int x, int y) {
    assert(contains(x, y));
    return pixels[index(x, y)];
  }
  const T& operator()(int x, int y) const {
    assert(contains(x, y));
    return pixels[index(x, y)];
  }
  /// The value at (x, y) clamped to the border.
  const T& clamped(int x, int y) const {
    return (*this)(std::clamp(x, 0, width - 1), std::clamp(y, 0, height - 1));
  }
};

/// Bilinear sample at a continuous pixel position p, where pixel (x, y) has its centre at (x + 0.5, y + 0.5).
/// Positions outside the image are clamped to the border. T must support T * float and T + T.
template <class T>
T sample_bilinear(const Image<T>& image, glm::vec2 p) {
  assert(!image.empty());
  const float fx = p.x - 0.5f, fy = p.y - 0.5f;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float tx = fx - float(x0), ty = fy - float(y0);
  const T a = image.clamped(x0, y0), b = image.clamped(x0 + 1, y0);
  const T c = image.clamped(x0, y0 + 1), d = image.clamped(x0 + 1, y0 + 1);
  return (a * (1.0f - tx) + b * tx) * (1.0f - ty) + (c * (1.0f - tx) + d * tx) * ty;
}

}  // namespace relievo
