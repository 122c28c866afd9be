#include "canvas/silhouette.h"

#include <cassert>
#include <cmath>

namespace relievo {

Image<uint8_t> silhouette_pixels(const Image<int32_t>& object_id, const Image<float>& depth,
                                 const SilhouetteParams& params) {
  assert(object_id.width == depth.width && object_id.height == depth.height);
  const int w = object_id.width, h = object_id.height;
  Image<uint8_t> result(w, h, uint8_t(0));
  const float threshold = params.depth_discontinuity;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int32_t id = object_id(x, y);
      if (id < 0) continue;
      const float d = depth(x, y);
      bool contour = false;
      for (int k = 0; k < 4 && !contour; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (!object_id.contains(nx, ny)) {
          contour = true;  // the canvas border counts as background
          continue;
        }
        const int32_t other = object_id(nx, ny);
        const float dn = depth(nx, ny);
        if (other < 0)
          contour = true;
        else if (other != id)
          contour = d <= dn;  // the nearer object owns the boundary; both at equal depth
        else
          contour = dn - d > threshold * d;  // the neighbour lies much farther: this pixel occludes it
      }
      result(x, y) = contour ? 1 : 0;
    }
  }
  return result;
}

}  // namespace relievo
