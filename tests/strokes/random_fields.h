// Test-side helpers for the stroke tests: random detail fields and masks, from a seed.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/image.h"
#include "core/rng.h"

namespace relievo::test {

// Smooth random field in [0, 1]: a few random sine waves.
inline Image<float> smooth_random_field(int w, int h, uint64_t seed) {
  Rng rng(seed, 11);
  float fx[4], fy[4], phase[4];
  for (int i = 0; i < 4; ++i) {
    fx[i] = rng.uniform(-0.08f, 0.08f);
    fy[i] = rng.uniform(-0.08f, 0.08f);
    phase[i] = rng.uniform(0.0f, 6.28f);
  }
  Image<float> field(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float v = 0.0f;
      for (int i = 0; i < 4; ++i) v += std::sin(fx[i] * float(x) + fy[i] * float(y) + phase[i]);
      field(x, y) = 0.5f + 0.125f * v;
    }
  return field;
}

// Per-pixel white noise in [-0.2, 1.2] (clamped by the sampler): the harshest radius changes.
inline Image<float> noise_field(int w, int h, uint64_t seed) {
  Rng rng(seed, 12);
  Image<float> field(w, h);
  for (float& v : field.pixels) v = rng.uniform(-0.2f, 1.2f);
  return field;
}

// A mask of random discs: several disconnected regions, some tiny.
inline Image<uint8_t> blob_mask(int w, int h, uint64_t seed, int blobs) {
  Rng rng(seed, 13);
  Image<uint8_t> mask(w, h, 0);
  for (int b = 0; b < blobs; ++b) {
    const float cx = rng.uniform(0.0f, float(w)), cy = rng.uniform(0.0f, float(h));
    const float r = rng.uniform(1.0f, float(w) / 6.0f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (std::hypot(float(x) + 0.5f - cx, float(y) + 0.5f - cy) < r) mask(x, y) = 1;
  }
  return mask;
}

}  // namespace relievo::test
