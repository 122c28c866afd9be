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

  // Directed edge list between groups, both directions, then sorted and de-duplicated per row.
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(triangles.size() * 6);
  for (const glm::uvec3& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = adjacency.group[t[k]], b = adjacency.group[t[(k + 1) % 3]];
      if (a == b) continue;
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  adjacency.offsets.assign(adjacency.group_count() + 1, 0);
  for (const auto& [a, b] : edges) ++adjacency.offsets[a + 1];
  for (size_t g = 0; g < adjacency.group_count(); ++g) adjacency.offsets[g + 1] += adjacency.offsets[g];
  adjacency.neighbors.reserve(edges.size());
  for (const auto& [a, b] : edges) adjacency.neighbors.push_back(b);
  return adjacency;
}

}  // namespace relievo
