#include "view/vertex_brush.h"

#include <algorithm>

namespace relievo::view {

VertexNeighbours vertex_neighbours(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  std::vector<std::vector<uint32_t>> lists(n);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      lists[t[k]].push_back(t[(k + 1) % 3]);
      lists[t[k]].push_back(t[(k + 2) % 3]);
    }
  VertexNeighbours result;
  result.offsets.reserve(n + 1);
  result.offsets.push_back(0);
  for (auto& list : lists) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    result.neighbours.insert(result.neighbours.end(), list.begin(), list.end());
    result.offsets.push_back(uint32_t(result.neighbours.size()));
  }
  return result;
}

size_t paint_dab(Mesh* mesh, glm::vec3 center, glm::vec3 view_direction, const BrushSettings& brush,
                 float model_radius, const VertexNeighbours& neighbours) {
  const float radius = std::max(brush.radius * model_radius, 1e-12f);
  const float strength = std::clamp(brush.strength, 0.0f, 1.0f);
  if (mesh->colors.size() != mesh->positions.size())
    mesh->colors.assign(mesh->positions.size(), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const bool test_facing =
      glm::dot(view_direction, view_direction) > 0.0f && mesh->normals.size() == mesh->positions.size();
  std::vector<std::pair<uint32_t, float>> targets;  // vertex, new red (smooth reads old values only)
  for (size_t v = 0; v < mesh->positions.size(); ++v) {
    const float d2 = glm::dot(mesh->positions[v] - center, mesh->positions[v] - center);
    if (d2 >= radius * radius) continue;
    if (test_facing && glm::dot(mesh->normals[v], view_direction) > 0.2f) continue;
    const float falloff = 1.0f - d2 / (radius * radius);
    const float w = strength * falloff * falloff;
    const float r = mesh->colors[v].r;
    float updated = r;
    if (brush.mode == BrushMode::add) {
      updated = r + w * (1.0f - r);
    } else if (brush.mode == BrushMode::erase) {
      updated = r - w * r;
    } else if (v + 1 < neighbours.offsets.size() && neighbours.offsets[v + 1] > neighbours.offsets[v]) {
      float sum = 0.0f;
      for (uint32_t k = neighbours.offsets[v]; k < neighbours.offsets[v + 1]; ++k)
        sum += mesh->colors[neighbours.neighbours[k]].r;
      const float mean = sum / float(neighbours.offsets[v + 1] - neighbours.offsets[v]);
      updated = r + w * (mean - r);
    }
    updated = std::clamp(updated, 0.0f, 1.0f);
    if (updated != r) targets.emplace_back(uint32_t(v), updated);
  }
  for (const auto& [v, red] : targets) mesh->colors[v].r = red;
  return targets.size();
}

}  // namespace relievo::view
