#include "render/outline_normals.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace relievo {
namespace {

struct PositionKey {
  uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return size_t(k.x) * 73856093u ^ size_t(k.y) * 19349663u ^ size_t(k.z) * 83492791u;
  }
};

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

}  // namespace

OutlineNormals outline_normals(const Mesh& mesh) {
  const size_t n = mesh.positions.size();
  // Angle-weighted face normals summed per vertex.
  std::vector<glm::vec3> face_sum(n, glm::vec3(0.0f));
  for (const glm::uvec3& t : mesh.triangles) {
    const unsigned v[3] = {t.x, t.y, t.z};
    if (v[0] >= n || v[1] >= n || v[2] >= n) continue;
    const glm::vec3 face =
        glm::cross(mesh.positions[v[1]] - mesh.positions[v[0]], mesh.positions[v[2]] - mesh.positions[v[0]]);
    if (!(glm::length(face) > 0.0f)) continue;
    const glm::vec3 unit = glm::normalize(face);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 a = mesh.positions[v[(k + 1) % 3]] - mesh.positions[v[k]];
      const glm::vec3 b = mesh.positions[v[(k + 2) % 3]] - mesh.positions[v[k]];
      const float la = glm::length(a), lb = glm::length(b);
      if (!(la > 0.0f && lb > 0.0f)) continue;
      face_sum[v[k]] += unit * std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
    }
  }

  // Group the vertices by position (first occurrence order, so the result is deterministic).
  std::unordered_map<PositionKey, uint32_t, PositionHash> group_of;
  group_of.reserve(n);
  std::vector<uint32_t> group(n);
  std::vector<glm::vec3> group_sum;
  std::vector<uint32_t> group_size;
  std::vector<uint8_t> group_split;
  std::vector<uint32_t> group_first;
  const bool has_normals = mesh.normals.size() == n;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = mesh.positions[i];
    const PositionKey key{std::bit_cast<uint32_t>(p.x + 0.0f), std::bit_cast<uint32_t>(p.y + 0.0f),
                          std::bit_cast<uint32_t>(p.z + 0.0f)};  // + 0 folds −0 into +0
    const auto [it, inserted] = group_of.try_emplace(key, uint32_t(group_sum.size()));
    if (inserted) {
      group_sum.push_back(glm::vec3(0.0f));
      group_size.push_back(0);
      group_split.push_back(0);
      group_first.push_back(uint32_t(i));
    }
    const uint32_t g = it->second;
    group[i] = g;
    // The copies differ when any normal differs from the first copy's.
    if (has_normals && group_size[g] > 0 && glm::dot(mesh.normals[group_first[g]], mesh.normals[i]) < 0.9999f)
      group_split[g] = 1;
    group_sum[g] += face_sum[i];
    ++group_size[g];
  }

  OutlineNormals result;
  result.normals.resize(n);
  for (uint8_t s : group_split) result.split_positions += s;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t g = group[i];
    const glm::vec3 smooth = unit_or(group_sum[g], glm::vec3(0.0f, 0.0f, 1.0f));
    if (group_split[g] || !has_normals) {
      result.normals[i] = smooth;
    } else {
      result.normals[i] = unit_or(mesh.normals[i], smooth);
    }
  }
  return result;
}

}  // namespace relievo
