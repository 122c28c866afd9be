#include "relief/smooth.h"

#include <algorithm>

namespace relievo {

OneRing one_ring(size_t vertex_count, std::span<const glm::uvec3> triangles) {
  // Each corner lists the vertex after it: around an interior vertex of an oriented manifold every
  // neighbour follows it in exactly one triangle, so each neighbour appears once.
  OneRing ring;
  ring.start.assign(vertex_count + 1, 0);
  for (const glm::uvec3& t : triangles) ++ring.start[t.x + 1], ++ring.start[t.y + 1], ++ring.start[t.z + 1];
  for (size_t v = 0; v < vertex_count; ++v) ring.start[v + 1] += ring.start[v];
  ring.items.resize(ring.start.back());
  std::vector<uint32_t> fill(ring.start.begin(), ring.start.end() - 1);
  for (const glm::uvec3& t : triangles) {
    ring.items[fill[t.x]++] = t.y;
    ring.items[fill[t.y]++] = t.z;
    ring.items[fill[t.z]++] = t.x;
  }
  return ring;
}

namespace {

glm::vec3 umbrella(std::span<const glm::vec3> p, const OneRing& ring, size_t v) {
  const uint32_t begin = ring.start[v], end = ring.start[v + 1];
  glm::vec3 sum(0.0f);
  for (uint32_t i = begin; i < end; ++i) sum += p[ring.items[i]];
  return sum / float(end - begin) - p[v];
}

float area2(glm::vec3 a, glm::vec3 b, glm::vec3 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

}  // namespace

double roughness(std::span<const glm::vec3> positions, const OneRing& ring, std::span<const uint8_t> fixed) {
  double sum = 0.0;
  size_t count = 0;
  for (size_t v = 0; v < positions.size(); ++v) {
    if (fixed[v] || ring.start[v] == ring.start[v + 1]) continue;
    sum += double(glm::length(umbrella(positions, ring, v)));
    ++count;
  }
  return count ? sum / double(count) : 0.0;
}

SmoothReport smooth(StrokeMesh* mesh, const SmoothParams& params) {
  SmoothReport report;
  std::vector<glm::vec3>& p = mesh->positions;
  const size_t nv = p.size();
  const OneRing ring = one_ring(nv, mesh->triangles);
  std::vector<uint8_t> fixed(nv);
  for (size_t v = 0; v < nv; ++v) fixed[v] = (v < mesh->boundary.size() && mesh->boundary[v]) || ring.start[v] == ring.start[v + 1];
  report.roughness_before = roughness(p, ring, fixed);
  // The guard compares with the planar areas before smoothing, so no run of steps can shrink a triangle
  // below min_area_fraction of its original area.
  std::vector<float> reference(mesh->triangles.size());
  for (size_t f = 0; f < reference.size(); ++f) {
    const glm::uvec3 t = mesh->triangles[f];
    reference[f] = params.min_area_fraction * area2(p[t.x], p[t.y], p[t.z]);
  }
  std::vector<glm::vec3> before(nv);
  std::vector<uint8_t> held(nv);
  for (int it = 0; it < params.iterations; ++it) {
    before = p;
    for (size_t v = 0; v < nv; ++v)
      if (!fixed[v]) p[v] = before[v] + params.lambda * umbrella(before, ring, v);
    // Guard: hold back the planar step of the corners of any triangle that would flip or collapse; repeat
    // until every triangle is fine (holding every vertex back restores the previous, valid layout).
    std::fill(held.begin(), held.end(), 0);
    for (;;) {  // ends: every pass that changes something holds back at least one more vertex
      bool changed = false;
      for (size_t f = 0; f < reference.size(); ++f) {
        const glm::uvec3 t = mesh->triangles[f];
        if (area2(p[t.x], p[t.y], p[t.z]) >= reference[f]) continue;
        for (int k = 0; k < 3; ++k) {
          const uint32_t v = t[k];
          if (fixed[v] || held[v]) continue;
          held[v] = 1;
          p[v].x = before[v].x;
          p[v].y = before[v].y;
          changed = true;
          ++report.held_back;
        }
      }
      if (!changed) break;
    }
    ++report.iterations;
  }
  report.roughness_after = roughness(p, ring, fixed);
  return report;
}

}  // namespace relievo
