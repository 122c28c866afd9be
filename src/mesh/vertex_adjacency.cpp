#include "mesh/vertex_adjacency.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace relievo {

namespace {

struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& other) const { return std::memcmp(bits, other.bits, sizeof(bits)) == 0; }
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return (size_t(k.bits[0]) * 73856093u) ^ (size_t(k.bits[1]) * 19349663u) ^
           (size_t(k.bits[2]) * 83492791u);
  }
};

PositionKey key_of(glm::vec3 p) {
  for (int k = 0; k < 3; ++k)
    if (p[k] == 0.0f) p[k] = 0.0f;  // -0 and +0 are the same position
  PositionKey key;
  std::memcpy(key.bits, &p, sizeof(key.bits));
  return key;
}

}  // namespace

VertexCorners vertex_corners(size_t vertex_count, std::span<const glm::uvec3> triangles) {
  VertexCorners at;
  at.start.assign(vertex_count + 1, 0);
  for (const glm::uvec3& t : triangles) ++at.start[t.x + 1], ++at.start[t.y + 1], ++at.start[t.z + 1];
  for (size_t v = 0; v < vertex_count; ++v) at.start[v + 1] += at.start[v];
  at.corners.resize(at.start.back());
  std::vector<uint32_t> fill(at.start.begin(), at.start.end() - 1);
  for (uint32_t f = 0; f < uint32_t(triangles.size()); ++f)
    for (uint32_t k = 0; k < 3; ++k) at.corners[fill[triangles[f][k]]++] = 3 * f + k;
  return at;
}

VertexAdjacency vertex_adjacency(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::uvec3>& triangles) {
  VertexAdjacency adjacency;
  adjacency.group.resize(positions.size());
  std::unordered_map<PositionKey, uint32_t, PositionHash> groups;
  groups.reserve(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    const auto [it, inserted] =
        groups.try_emplace(key_of(positions[v]), uint32_t(adjacency.representative.size()));
    if (inserted) adjacency.representative.push_back(uint32_t(v));
    adjacency.group[v] = it->second;
  }

  // The triangles over groups; a group's neighbours are the other corners of the triangles at it, each
  // row sorted and without repeats.
  std::vector<glm::uvec3> welded(triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f) {
    const glm::uvec3 t = triangles[f];
    welded[f] = {adjacency.group[t.x], adjacency.group[t.y], adjacency.group[t.z]};
  }
  const VertexCorners at = vertex_corners(adjacency.group_count(), welded);
  adjacency.offsets.assign(adjacency.group_count() + 1, 0);
  adjacency.neighbors.reserve(2 * at.corners.size());
  for (uint32_t g = 0; g < uint32_t(adjacency.group_count()); ++g) {
    const auto row = adjacency.neighbors.end() - adjacency.neighbors.begin();
    for (uint32_t i = at.start[g]; i < at.start[g + 1]; ++i) {
      const glm::uvec3 t = welded[at.corners[i] / 3];
      const uint32_t k = at.corners[i] % 3;
      for (const uint32_t other : {t[(k + 1) % 3], t[(k + 2) % 3]})
        if (other != g) adjacency.neighbors.push_back(other);
    }
    const auto first = adjacency.neighbors.begin() + row;
    std::sort(first, adjacency.neighbors.end());
    adjacency.neighbors.erase(std::unique(first, adjacency.neighbors.end()), adjacency.neighbors.end());
    adjacency.offsets[g + 1] = uint32_t(adjacency.neighbors.size());
  }
  return adjacency;
}

}  // namespace relievo
