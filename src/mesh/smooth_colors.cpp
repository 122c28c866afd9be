#include "mesh/smooth_colors.h"

#include <algorithm>

#include "mesh/vertex_adjacency.h"

namespace relievo {

std::vector<glm::vec4> smooth_colors(const Mesh& mesh, const ColorSmoothingParams& params) {
  std::vector<glm::vec4> colors = mesh.colors;
  if (params.iterations <= 0 || colors.empty()) return colors;
  const VertexAdjacency adjacency = vertex_adjacency(mesh.positions, mesh.triangles);
  const size_t groups = adjacency.group_count();

  // Work per welded group, starting from the mean colour of each group's copies.
  std::vector<glm::vec4> current(groups, glm::vec4(0.0f));
  std::vector<float> copies(groups, 0.0f);
  for (size_t v = 0; v < colors.size(); ++v) {
    current[adjacency.group[v]] += colors[v];
    copies[adjacency.group[v]] += 1.0f;
  }
  for (size_t g = 0; g < groups; ++g) current[g] /= copies[g];

  const float lambda = std::clamp(params.lambda, 0.0f, 1.0f);
  const glm::vec4 mask(params.channels);
  std::vector<glm::vec4> next(groups);
  for (int pass = 0; pass < params.iterations; ++pass) {
    for (uint32_t g = 0; g < groups; ++g) {
      if (adjacency.degree(g) == 0) {
        next[g] = current[g];
        continue;
      }
      glm::vec4 mean(0.0f);
      for (const uint32_t* n = adjacency.begin(g); n != adjacency.end(g); ++n) mean += current[*n];
      mean /= float(adjacency.degree(g));
      next[g] = current[g] + lambda * mask * (mean - current[g]);
    }
    std::swap(current, next);
  }
  for (size_t v = 0; v < colors.size(); ++v) {
    const glm::vec4 smoothed = glm::clamp(current[adjacency.group[v]], 0.0f, 1.0f);
    colors[v] = glm::mix(colors[v], smoothed, mask);
  }
  return colors;
}

}  // namespace relievo
