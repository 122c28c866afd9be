#include "canvas/silhouette.h"

#include <cassert>
#include <cmath>

namespace relievo {

Image<uint8_t> silhouette_pixels(const Image<int32_t>& object_id, const Image<float>& depth,
                                 const SilhouetteParams& params) {
  Image<uint8_t> result;
  silhouette_pixels(object_id, depth, params, &result);
  return result;
}

void silhouette_pixels(const Image<int32_t>& object_id, const Image<float>& depth,
                       const SilhouetteParams& params, Image<uint8_t>* result) {
  assert(object_id.width == depth.width && object_id.height == depth.height);
  const int w = object_id.width, h = object_id.height;
  result->reset(w, h, uint8_t(0));
  if (w == 0 || h == 0) return;
  const float threshold = params.depth_discontinuity;
  const int32_t* id = object_id.pixels.data();
  const float* d = depth.pixels.data();
  uint8_t* mark = result->pixels.data();
  // Each 4-neighbour pair (i, j) once: mark the side(s) that own the contour between them.
  const auto pair = [&](size_t i, size_t j) {
    const int32_t a = id[i], b = id[j];
    if ((a | b) < 0) {  // at least one background
      if (a >= 0) mark[i] = 1;
      if (b >= 0) mark[j] = 1;
      return;
    }
    const float da = d[i], db = d[j];
    if (a != b) {  // the nearer object owns the boundary; both at equal depth
      if (da <= db) mark[i] = 1;
      if (db <= da) mark[j] = 1;
    } else if (db - da > threshold * da) {  // a occludes the much farther b
      mark[i] = 1;
    } else if (da - db > threshold * db) {
      mark[j] = 1;
    }
  };
  for (int y = 0; y < h; ++y) {
    const size_t row = size_t(y) * size_t(w);
    for (int x = 0; x + 1 < w; ++x) pair(row + size_t(x), row + size_t(x) + 1);
    if (y + 1 < h)
      for (int x = 0; x < w; ++x) pair(row + size_t(x), row + size_t(w) + size_t(x));
  }
  // The canvas border counts as background.
  for (int x = 0; x < w; ++x) {
    if (id[x] >= 0) mark[x] = 1;
    const size_t last = size_t(h - 1) * size_t(w) + size_t(x);
    if (id[last] >= 0) mark[last] = 1;
  }
  for (int y = 0; y < h; ++y) {
    const size_t first = size_t(y) * size_t(w), last = first + size_t(w - 1);
    if (id[first] >= 0) mark[first] = 1;
    if (id[last] >= 0) mark[last] = 1;
  }
}

}  // namespace relievo
