#include "canvas/distance_transform.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

namespace relievo {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Lower envelope of the parabolas (q - p)² + f[p] over finite f[p]; `site` and `bound` hold n and n + 1
// entries. With integer f (squared column distances) the chosen minimum is exact although breakpoints are
// rounded: where rounding could flip a choice, the two parabolas tie at the integer. Real = float is exact
// while f + q² stays below 2^24, double beyond.
template <class Real>
void lower_envelope(const float* f, int n, float* out, int* site, Real* bound) {
  constexpr Real kRealInf = std::numeric_limits<Real>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!(f[q] < kInf)) continue;
    const Real fq = Real(f[q]) + Real(q) * Real(q);
    if (k < 0) {
      k = 0;
      site[0] = q;
      bound[0] = -kRealInf;
      bound[1] = kRealInf;
      continue;
    }
    Real s;
    for (;;) {
      const int p = site[k];
      s = (fq - (Real(f[p]) + Real(p) * Real(p))) / Real(2 * (q - p));
      if (s > bound[k]) break;
      --k;  // bound[0] is -inf, so k stays >= 0
    }
    ++k;
    site[k] = q;
    bound[k] = s;
    bound[k + 1] = kRealInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[q] = kInf;
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (bound[k + 1] < Real(q)) ++k;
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
  Image<float> result;
  distance_transform(seeds, &result, true);
  return result;
}

Image<float> distance_transform(const Image<uint8_t>& seeds) {
  Image<float> result;
  distance_transform(seeds, &result, false);
  return result;
}

void distance_transform(const Image<uint8_t>& seeds, Image<float>* result, bool squared) {
  const int w = seeds.width, h = seeds.height;
  result->reset(w, h);
  if (w == 0 || h == 0) return;
  // Columns first: for a binary mask the 1-D transform is the distance to the nearest seed in the column,
  // found by one sweep down and one up (row by row, so memory is read in order).
  float* g = result->pixels.data();
  for (int y = 0; y < h; ++y) {
    const uint8_t* seed = seeds.pixels.data() + size_t(y) * size_t(w);
    float* row = g + size_t(y) * size_t(w);
    if (y == 0) {
      for (int x = 0; x < w; ++x) row[x] = seed[x] ? 0.0f : kInf;
    } else {
      const float* above = row - w;
      for (int x = 0; x < w; ++x) row[x] = seed[x] ? 0.0f : above[x] + 1.0f;
    }
  }
  for (int y = h - 2; y >= 0; --y) {
    float* row = g + size_t(y) * size_t(w);
    const float* below = row + w;
    for (int x = 0; x < w; ++x) row[x] = std::min(row[x], below[x] + 1.0f);
  }
  // Rows: the lower envelope of parabolas over the squared column distances.
  std::vector<float> f(static_cast<size_t>(w)), bound(static_cast<size_t>(w) + 2);
  std::vector<double> bound_double;
  const bool single = double(w) * double(w) + double(h) * double(h) < double(1 << 24);
  if (!single) bound_double.resize(size_t(w) + 2);
  std::vector<int> site(static_cast<size_t>(w) + 1);
  for (int y = 0; y < h; ++y) {
    float* row = g + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) f[size_t(x)] = row[x] * row[x];
    if (single)
      lower_envelope(f.data(), w, row, site.data(), bound.data());
    else
      lower_envelope(f.data(), w, row, site.data(), bound_double.data());
    if (!squared)
      for (int x = 0; x < w; ++x) row[x] = std::sqrt(row[x]);
  }
}

}  // namespace relievo
