#include "view/height_pyramid.h"

#include <algorithm>

#include "core/error.h"

namespace relievo::view {

namespace {
int power_of_two_at_least(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}
}  // namespace

std::vector<Image<float>> height_pyramid(const Image<float>& height) {
  if (height.empty()) throw InputError("height map", "is empty");
  std::vector<Image<float>> levels;
  Image<float> base(power_of_two_at_least(height.width), power_of_two_at_least(height.height), 0.0f);
  for (int j = 0; j < height.height; ++j)
    for (int i = 0; i < height.width; ++i) {
      float m = height(i, j);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) m = std::max(m, height.clamped(i + di, j + dj));
      base(i, j) = m;
    }
  levels.push_back(std::move(base));
  while (levels.back().width > 1 || levels.back().height > 1) {
    const Image<float>& fine = levels.back();
    Image<float> coarse(std::max(1, fine.width / 2), std::max(1, fine.height / 2));
    for (int j = 0; j < coarse.height; ++j)
      for (int i = 0; i < coarse.width; ++i)
        coarse(i, j) = std::max({fine.clamped(2 * i, 2 * j), fine.clamped(2 * i + 1, 2 * j),
                                 fine.clamped(2 * i, 2 * j + 1), fine.clamped(2 * i + 1, 2 * j + 1)});
    levels.push_back(std::move(coarse));
  }
  return levels;
}

}  // namespace relievo::view
