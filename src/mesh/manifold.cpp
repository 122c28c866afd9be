#include "mesh/manifold.h"

#include <algorithm>
#include <numeric>

namespace relievo {

namespace {

struct HalfEdge {
  uint64_t key;  ///< min << 32 | max
  uint32_t from, to, face;
  bool operator<(const HalfEdge& o) const { return key < o.key || (key == o.key && face < o.face); }
};

uint32_t find(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Every half-edge, sorted so that the two sides of an edge are neighbours.
std::vector<HalfEdge> sorted_half_edges(std::span<const glm::uvec3> triangles) {
  std::vector<HalfEdge> half;
  half.reserve(triangles.size() * 3);
  for (uint32_t f = 0; f < triangles.size(); ++f)
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t u = triangles[f][k], v = triangles[f][(k + 1) % 3];
      half.push_back({uint64_t(std::min(u, v)) << 32 | std::max(u, v), u, v, f});
    }
  std::sort(half.begin(), half.end());
  return half;
}

// The corner of triangle h.face at vertex `end`.
uint32_t corner_at(std::span<const glm::uvec3> triangles, const HalfEdge& h, uint32_t end) {
  const glm::uvec3 t = triangles[h.face];
  return 3 * h.face + (t.x == end ? 0u : t.y == end ? 1u : 2u);
}

// Whether the corners at each vertex form one set under `parent` (one fan), and every vertex has some.
bool one_fan_per_vertex(size_t vertex_count, std::span<const glm::uvec3> triangles,
                        std::vector<uint32_t>& parent) {
  std::vector<int64_t> fan(vertex_count, -1);
  bool ok = true;
  for (uint32_t f = 0; f < triangles.size(); ++f)
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t v = triangles[f][k], root = find(parent, 3 * f + k);
      if (fan[v] < 0)
        fan[v] = root;
      else if (fan[v] != int64_t(root))
        ok = false;
    }
  return ok && std::none_of(fan.begin(), fan.end(), [](int64_t root) { return root < 0; });
}

}  // namespace

EdgeTopology edge_topology(size_t vertex_count, std::span<const glm::uvec3> triangles) {
  EdgeTopology topology;
  topology.manifold = true;
  for (const glm::uvec3& t : triangles)
    if (t.x == t.y || t.y == t.z || t.z == t.x) topology.manifold = false;
  const std::vector<HalfEdge> half = sorted_half_edges(triangles);
  // Corners joined across each interior edge: a vertex's corners must end up in one set.
  std::vector<uint32_t> parent(triangles.size() * 3);
  std::iota(parent.begin(), parent.end(), 0u);
  topology.boundary_next.assign(vertex_count, -1);
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].key == half[i].key) ++j;
    topology.edges.push_back({half[i].from, half[i].to});
    if (j - i == 1) {
      const HalfEdge& h = half[i];
      if (topology.boundary_next[h.from] >= 0) topology.manifold = false;  // two leave one vertex
      topology.boundary_next[h.from] = h.to;
      ++topology.boundary_edges;
    } else if (j - i == 2 && half[i].from == half[i + 1].to) {
      for (uint32_t end : {half[i].from, half[i].to})
        parent[find(parent, corner_at(triangles, half[i], end))] =
            find(parent, corner_at(triangles, half[i + 1], end));
    } else {
      topology.manifold = false;
    }
    i = j;
  }
  if (!one_fan_per_vertex(vertex_count, triangles, parent)) topology.manifold = false;
  return topology;
}

}  // namespace relievo
