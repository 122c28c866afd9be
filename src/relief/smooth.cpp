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

template <class Point>
float area2(Point a, Point b, Point c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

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
  const size_t nv = mesh->positions.size();
  const OneRing ring = one_ring(nv, mesh->triangles);
  std::vector<uint8_t> fixed(nv);
  std::vector<uint32_t> movable;
  std::vector<float> inverse_valence(nv, 0.0f);
  for (size_t v = 0; v < nv; ++v) {
    fixed[v] = (v < mesh->boundary.size() && mesh->boundary[v]) || ring.start[v] == ring.start[v + 1];
    if (fixed[v]) continue;
    movable.push_back(uint32_t(v));
    inverse_valence[v] = 1.0f / float(ring.start[v + 1] - ring.start[v]);
  }
  if (params.iterations <= 0) {
    report.roughness_before = report.roughness_after = roughness(mesh->positions, ring, fixed);
    return report;
  }
  // Work on 16-byte points (single loads, no store-forwarding stalls), two buffers swapped per step.
  std::vector<glm::vec4> now(nv), before(nv);
  for (size_t v = 0; v < nv; ++v) now[v] = glm::vec4(mesh->positions[v], 0.0f);
  const glm::vec4 lambda(params.lambda, 0.0f);
  // The guard compares with the planar areas before smoothing, so no run of steps can shrink a triangle
  // below min_area_fraction of its original area.
  std::vector<float> reference(mesh->triangles.size());
  for (size_t f = 0; f < reference.size(); ++f) {
    const glm::uvec3 t = mesh->triangles[f];
    reference[f] = params.min_area_fraction * area2(now[t.x], now[t.y], now[t.z]);
  }
  std::vector<uint8_t> held(nv);
  for (int it = 0; it < params.iterations; ++it) {
    std::swap(now, before);
    now = before;  // fixed vertices carry over
    double step_sum = 0.0;
    for (uint32_t v : movable) {
      glm::vec4 sum(0.0f);
      for (uint32_t i = ring.start[v]; i < ring.start[v + 1]; ++i) sum += before[ring.items[i]];
      const glm::vec4 u = sum * inverse_valence[v] - before[v];
      if (it == 0) step_sum += double(glm::length(glm::vec3(u)));  // the roughness before smoothing, for free
      now[v] = before[v] + lambda * u;
    }
    if (it == 0) report.roughness_before = movable.empty() ? 0.0 : step_sum / double(movable.size());
    // Guard: hold back the planar step of the corners of any triangle that would flip or collapse; repeat
    // until every triangle is fine (holding every vertex back restores the previous, valid layout).
    std::fill(held.begin(), held.end(), 0);
    for (;;) {  // ends: every pass that changes something holds back at least one more vertex
      bool changed = false;
      for (size_t f = 0; f < reference.size(); ++f) {
        const glm::uvec3 t = mesh->triangles[f];
        if (area2(now[t.x], now[t.y], now[t.z]) >= reference[f]) continue;
        for (int k = 0; k < 3; ++k) {
          const uint32_t v = t[k];
          if (fixed[v] || held[v]) continue;
          held[v] = 1;
          now[v].x = before[v].x;
          now[v].y = before[v].y;
          changed = true;
          ++report.held_back;
        }
      }
      if (!changed) break;
    }
    ++report.iterations;
  }
  for (size_t v = 0; v < nv; ++v) mesh->positions[v] = glm::vec3(now[v]);
  report.roughness_after = roughness(mesh->positions, ring, fixed);
  return report;
}

}  // namespace relievo
