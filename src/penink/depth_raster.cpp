#include "penink/depth_raster.h"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "core/parallel.h"

namespace relievo {

namespace {

// Fixed, so that the snapped sub-pixel positions (and so the image) never depend on the thread count.
constexpr int kBands = 4;

// Maps clip space of the whole viewport to clip space of its rows [first_row, first_row + rows): pixel
// y' = y - first_row in a viewport `rows` high. Linear in clip space, so clipping stays exact.
glm::mat4 band_transform(int height, int first_row, int rows) {
  glm::mat4 band(1.0f);
  const float scale = float(height) / float(rows);
  band[1][1] = scale;                                               // y' gets scale * y
  band[3][1] = float(rows - height + 2 * first_row) / float(rows);  // ... + offset * w
  return band;
}

}  // namespace

Image<float> render_view_depth(const Mesh& mesh, const glm::mat4& view, const glm::mat4& projection,
                               int width, int height, CullMode cull) {
  const float infinity = std::numeric_limits<float>::infinity();
  Image<float> result(width, height, infinity);
  const size_t n = mesh.positions.size();
  std::vector<glm::vec4> clip(n);
  std::vector<float> view_depth(n);
  const glm::mat4 view_projection = projection * view;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec4 p(mesh.positions[i], 1.0f);
    clip[i] = view_projection * p;
    view_depth[i] = -(view * p).z;
  }
  const int bands = std::min(kBands, height);
  parallel_for(size_t(bands), 0, [&](size_t band) {
    const int first_row = int(band) * height / bands, last_row = int(band + 1) * height / bands;
    const int rows = last_row - first_row;
    const glm::mat4 to_band = band_transform(height, first_row, rows);
    Image<float> window_depth(width, rows, infinity);
    RasterOptions options;
    options.cull = cull;
    for (const glm::uvec3& t : mesh.triangles) {
      const std::array<glm::vec4, 3> triangle = {to_band * clip[t.x], to_band * clip[t.y],
                                                 to_band * clip[t.z]};
      const float d0 = view_depth[t.x], d1 = view_depth[t.y], d2 = view_depth[t.z];
      rasterize_triangle(triangle, window_depth, options, [&](const Fragment& f) {
        const glm::vec3 b = f.barycentric;
        result(f.x, f.y + first_row) = b.x * d0 + b.y * d1 + b.z * d2;
      });
    }
  });
  return result;
}

}  // namespace relievo
