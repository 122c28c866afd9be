// The differential-histogram entropy of stroke_paths.h (a template: the region test is inlined).
#pragma once

#include <array>
#include <cmath>

namespace relievo {

template <class Inside>
float differential_entropy(const Image<float>& tone, glm::ivec2 lo, glm::ivec2 hi, Inside inside) {
  constexpr int kBins = 16;
  std::array<float, kBins> histogram{};
  float total = 0.0f;
  const auto add = [&](float difference) {
    const int bin = int(std::floor((difference + 0.25f) * (kBins / 0.5f)));
    histogram[size_t(bin < 0 ? 0 : (bin >= kBins ? kBins - 1 : bin))] += 1.0f;
    total += 1.0f;
  };
  for (int y = lo.y; y < hi.y; ++y)
    for (int x = lo.x; x < hi.x; ++x) {
      if (!inside(x, y)) continue;
      if (x + 1 < hi.x && inside(x + 1, y)) add(tone(x + 1, y) - tone(x, y));
      if (y + 1 < hi.y && inside(x, y + 1)) add(tone(x, y + 1) - tone(x, y));
    }
  if (total <= 0.0f) return 0.0f;
  float entropy = 0.0f;
  for (float count : histogram)
    if (count > 0.0f) entropy -= count / total * std::log2(count / total);
  return entropy / std::log2(float(kBins));
}

}  // namespace relievo
