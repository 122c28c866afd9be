#include "export/solid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "mesh/manifold.h"

namespace relievo {

SolidMesh relief_solid(const Image<float>& height, float aspect, const SolidParams& params) {
  if (height.empty() || !(aspect > 0.0f)) throw InputError("solid", "empty height field");
  if (!(params.width_mm > 0.0f) || !(params.base_mm > 0.0f) || !(params.relief_scale > 0.0f) ||
      params.max_cells < 1)
    throw InputError("solid", "width, base and scale must be positive and max_cells at least 1");

  SolidMesh solid;
  const int nx = std::min(params.max_cells, height.width);
  const int ny = std::max(1, int(std::lround(double(nx) * double(aspect))));
  solid.cells_x = nx;
  solid.cells_y = ny;
  const float metres = params.width_mm / 1000.0f;  // per relief unit (canvas width)
  const float base = params.base_mm / 1000.0f;
  const float cell = 1.0f / float(height.width);

  // Top grid: node (i, j), i along x, j down from the top edge (as image rows).
  const auto top = [&](int i, int j) { return uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const float x = float(i) / float(nx), y = aspect * (1.0f - float(j) / float(ny));
      const float h = sample_bilinear(height, glm::vec2(x / cell, (aspect - y) / cell));
      solid.positions.push_back(
          {x * metres, y * metres, base + std::max(h, 0.0f) * metres * params.relief_scale});
    }
  }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t tl = top(i, j), tr = top(i + 1, j), bl = top(i, j + 1), br = top(i + 1, j + 1);
      solid.triangles.push_back({bl, br, tr});
      solid.triangles.push_back({bl, tr, tl});
    }

  // The top boundary, counter-clockwise seen from +z: bottom edge, right edge, top edge, left edge.
  std::vector<uint32_t> loop;
  for (int i = 0; i < nx; ++i) loop.push_back(top(i, ny));
  for (int j = ny; j > 0; --j) loop.push_back(top(nx, j));
  for (int i = nx; i > 0; --i) loop.push_back(top(i, 0));
  for (int j = 0; j < ny; ++j) loop.push_back(top(0, j));

  // Bottom ring below it, walls between the two, and a fan closing the bottom.
  const uint32_t ring = uint32_t(solid.positions.size());
  for (uint32_t v : loop) solid.positions.push_back({solid.positions[v].x, solid.positions[v].y, 0.0f});
  const uint32_t centre = uint32_t(solid.positions.size());
  solid.positions.push_back({0.5f * metres, 0.5f * aspect * metres, 0.0f});
  const uint32_t n = uint32_t(loop.size());
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t a = loop[k], b = loop[(k + 1) % n], a_low = ring + k, b_low = ring + (k + 1) % n;
    solid.triangles.push_back({a, a_low, b_low});
    solid.triangles.push_back({a, b_low, b});
    solid.triangles.push_back({centre, b_low, a_low});
  }
  return solid;
}

double signed_volume(const SolidMesh& solid) {
  double volume = 0.0;
  for (const glm::uvec3& t : solid.triangles) {
    const glm::dvec3 a(solid.positions[t.x]), b(solid.positions[t.y]), c(solid.positions[t.z]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

bool is_closed_manifold(const SolidMesh& solid) {
  const EdgeTopology topology = edge_topology(solid.positions.size(), solid.triangles);
  return topology.manifold && topology.boundary_edges == 0;
}

}  // namespace relievo
