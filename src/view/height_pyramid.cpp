#include "view/height_pyramid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace relievo::view {

namespace {

int power_of_two_at_least(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

void check(const std::vector<Image<float>>& low_pass) {
  if (low_pass.empty() || low_pass.front().empty()) throw InputError("height map", "is empty");
  for (size_t l = 1; l < low_pass.size(); ++l) {
    assert(low_pass[l].width == (low_pass[l - 1].width + 1) / 2);
    assert(low_pass[l].height == (low_pass[l - 1].height + 1) / 2);
  }
}

struct Range {
  int lo = 0, hi = 0;  ///< inclusive
};

// Per map texel column (or row) i of a map `map_size` texels long: the texels of a low-pass level (its
// texel k centred at (k + ½)·2^level) a bilinear read at a position in [i, i + 1) reads, ⌊t / 2^level − ½⌋
// and the next, clamped to the level; the first and last texel also stand for every position beyond the
// map's edge, where reads clamp to the level's border texels.
std::vector<Range> read_ranges(int map_size, int level_size, int level) {
  const float scale = std::ldexp(1.0f, -level);
  std::vector<Range> ranges(static_cast<size_t>(map_size));
  for (int i = 0; i < map_size; ++i) {
    const int lo = int(std::floor(float(i) * scale - 0.5f));
    const int hi = i + 1 == map_size ? level_size - 1 : int(std::floor(float(i + 1) * scale - 0.5f)) + 1;
    ranges[size_t(i)] = {std::clamp(lo, 0, level_size - 1), std::clamp(hi, 0, level_size - 1)};
  }
  return ranges;
}

// The largest value a bilinear read of low-pass level `index` can return at a position in each 2×2-texel
// cell of a width × height map (cell (I, J) holds map texels 2I, 2I + 1 and 2J, 2J + 1, those that exist):
// a separable maximum over the read ranges.
Image<float> read_maxima(const Image<float>& level, int index, int width, int height) {
  const auto cells = [](const std::vector<Range>& texels) {
    std::vector<Range> merged((texels.size() + 1) / 2);
    for (size_t c = 0; c < merged.size(); ++c)
      merged[c] = {texels[2 * c].lo, texels[std::min(2 * c + 1, texels.size() - 1)].hi};
    return merged;
  };
  const std::vector<Range> xs = cells(read_ranges(width, level.width, index));
  const std::vector<Range> ys = cells(read_ranges(height, level.height, index));
  Image<float> rows(int(xs.size()), level.height);
  for (int y = 0; y < level.height; ++y)
    for (int i = 0; i < rows.width; ++i) {
      float m = level(xs[size_t(i)].lo, y);
      for (int x = xs[size_t(i)].lo + 1; x <= xs[size_t(i)].hi; ++x) m = std::max(m, level(x, y));
      rows(i, y) = m;
    }
  Image<float> maxima(rows.width, int(ys.size()));
  for (int j = 0; j < maxima.height; ++j)
    for (int i = 0; i < maxima.width; ++i) {
      float m = rows(i, ys[size_t(j)].lo);
      for (int y = ys[size_t(j)].lo + 1; y <= ys[size_t(j)].hi; ++y) m = std::max(m, rows(i, y));
      maxima(i, j) = m;
    }
  return maxima;
}

// `base` and its 2×2 maxima, down to 1×1.
std::vector<Image<float>> maximum_mips(Image<float> base) {
  std::vector<Image<float>> levels;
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

}  // namespace

std::vector<Image<float>> low_pass_texture_levels(const std::vector<Image<float>>& low_pass) {
  check(low_pass);
  const int multiple = 1 << (low_pass.size() - 1);
  const int p = (low_pass.front().width + multiple - 1) / multiple * multiple;
  const int q = (low_pass.front().height + multiple - 1) / multiple * multiple;
  std::vector<Image<float>> levels;
  for (size_t l = 0; l < low_pass.size(); ++l) {
    Image<float> level(p >> l, q >> l);
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) level(x, y) = low_pass[l].clamped(x, y);
    levels.push_back(std::move(level));
  }
  return levels;
}

std::vector<std::vector<Image<float>>> height_pyramid(const std::vector<Image<float>>& low_pass) {
  check(low_pass);
  const int width = low_pass.front().width, height = low_pass.front().height;
  // Mip level 1 of the map padded to powers of two.
  const int p = std::max(1, power_of_two_at_least(width) / 2);
  const int q = std::max(1, power_of_two_at_least(height) / 2);
  const size_t count = low_pass.size();
  std::vector<Image<float>> maxima(count);
  parallel_for(count, 0, [&](size_t l) { maxima[l] = read_maxima(low_pass[l], int(l), width, height); });
  // From the coarsest level down, so that layer l bounds level l and every coarser one.
  std::vector<Image<float>> bases(count, Image<float>(p, q, 0.0f));
  for (size_t l = count; l-- > 0;)
    for (int j = 0; j < maxima[l].height; ++j)
      for (int i = 0; i < maxima[l].width; ++i)
        bases[l](i, j) = l + 1 < count ? std::max(maxima[l](i, j), bases[l + 1](i, j)) : maxima[l](i, j);
  std::vector<std::vector<Image<float>>> layers(count);
  parallel_for(count, 0, [&](size_t l) { layers[l] = maximum_mips(std::move(bases[l])); });
  return layers;
}

}  // namespace relievo::view
