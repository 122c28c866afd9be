#include "canvas/distance_transform.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

namespace relievo {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Lower envelope of the parabolas (q - p)² + f[p] over finite f[p]; `site` and `bound` hold n and n + 1
// entries. Breakpoints are computed in double: with integer f the exact minimum is then always chosen.
void lower_envelope(const float* f, int n, float* out, int* site, double* bound) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!(f[q] < kInf)) continue;
    const double fq = double(f[q]) + double(q) * double(q);
    if (k < 0) {
      k = 0;
      site[0] = q;
      bound[0] = -std::numeric_limits<double>::infinity();
      bound[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    double s;
    for (;;) {
      const int p = site[k];
      s = (fq - (double(f[p]) + double(p) * double(p))) / (2.0 * double(q - p));
      if (s > bound[k]) break;
      --k;  // bound[0] is -inf, so k stays >= 0
    }
    ++k;
    site[k] = q;
    bound[k] = s;
    bound[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[q] = kInf;
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (bound[k + 1] < double(q)) ++k;
    const float d = float(q - site[k]);
    out[q] = d * d + f[site[k]];
  }
}

}  // namespace

void squared_distance_transform_1d(std::span<const float> f, std::span<float> out) {
  assert(out.size() == f.size());
  const int n = int(f.size());
  std::vector<int> site(size_t(n) + 1);
  std::vector<double> bound(size_t(n) + 2);
  lower_envelope(f.data(), n, out.data(), site.data(), bound.data());
}

Image<float> squared_distance_transform(const Image<uint8_t>& seeds) {
  const int w = seeds.width, h = seeds.height;
  Image<float> result(w, h, kInf);
  if (w == 0 || h == 0) return result;
  // Columns first: for a binary mask the 1-D transform is the distance to the nearest seed in the column,
  // found by one sweep down and one up (row by row, so memory is read in order).
  std::vector<float>& g = result.pixels;
  for (int y = 0; y < h; ++y) {
    const uint8_t* seed = seeds.pixels.data() + size_t(y) * size_t(w);
    float* row = g.data() + size_t(y) * size_t(w);
    const float* above = y > 0 ? row - w : nullptr;
    for (int x = 0; x < w; ++x) row[x] = seed[x] ? 0.0f : (above ? above[x] + 1.0f : kInf);
  }
  for (int y = h - 2; y >= 0; --y) {
    float* row = g.data() + size_t(y) * size_t(w);
    const float* below = row + w;
    for (int x = 0; x < w; ++x) row[x] = std::min(row[x], below[x] + 1.0f);
  }
  // Rows: the lower envelope of parabolas over the squared column distances.
  std::vector<float> f(static_cast<size_t>(w));
  std::vector<int> site(size_t(w) + 1);
  std::vector<double> bound(size_t(w) + 2);
  for (int y = 0; y < h; ++y) {
    float* row = g.data() + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) f[size_t(x)] = row[x] * row[x];
    lower_envelope(f.data(), w, row, site.data(), bound.data());
  }
  return result;
}

Image<float> distance_transform(const Image<uint8_t>& seeds) {
  Image<float> result = squared_distance_transform(seeds);
  for (float& v : result.pixels) v = std::sqrt(v);
  return result;
}

}  // namespace relievo
