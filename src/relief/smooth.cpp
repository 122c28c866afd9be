#include "relief/smooth.h"

#include <algorithm>
#include <bit>

#include "relief/float4.h"

namespace relievo {

namespace {

glm::vec3 umbrella(std::span<const glm::vec3> p, const OneRing& ring, size_t v) {
  const uint32_t begin = ring.start[v], end = ring.start[v + 1];
  glm::vec3 sum(0.0f);
  for (uint32_t i = begin; i < end; ++i) sum += p[ring.items[i]];
  return sum / float(end - begin) - p[v];
}

// Twice the signed planar area of (a, b, c), (b.x − a.x)(c.y − a.y) − (b.y − a.y)(c.x − a.x), with one load
// per point: the guard's sweep over all triangles is bound by its loads.
[[gnu::always_inline]] inline float area2(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
  const Float4 pa = load4(a), d1 = load4(b) - pa, d2 = load4(c) - pa;
  const Float4 product = d1 * Float4([&](auto i) { return d2[i ^ 1]; });  // (d1.x·d2.y, d1.y·d2.x, …)
  return product[0] - product[1];
}

// The rows of one_ring, with beside each item the triangle it comes from (a row lists the triangles at its
// vertex in mesh order). Each corner lists the vertex after it: around an interior vertex of an oriented
// manifold every neighbour follows it in exactly one triangle, so each neighbour appears once.
OneRing one_ring_with_faces(size_t vertex_count, std::span<const glm::uvec3> triangles,
                            std::vector<uint32_t>* faces) {
  OneRing ring;
  ring.start.assign(vertex_count + 1, 0);
  for (const glm::uvec3& t : triangles) ++ring.start[t.x + 1], ++ring.start[t.y + 1], ++ring.start[t.z + 1];
  for (size_t v = 0; v < vertex_count; ++v) ring.start[v + 1] += ring.start[v];
  ring.items.resize(ring.start.back());
  if (faces) faces->resize(ring.start.back());
  std::vector<uint32_t> fill(ring.start.begin(), ring.start.end() - 1);
  for (uint32_t f = 0; f < uint32_t(triangles.size()); ++f) {
    const glm::uvec3 t = triangles[f];
    const uint32_t a = fill[t.x]++, b = fill[t.y]++, c = fill[t.z]++;
    ring.items[a] = t.y;
    ring.items[b] = t.z;
    ring.items[c] = t.x;
    if (faces) (*faces)[a] = (*faces)[b] = (*faces)[c] = f;
  }
  return ring;
}

// The fold-over guard of one smoothing step, with what does not change between steps built once. It gives
// exactly the result of the plain rule — sweep all triangles in order, holding back the corners of each
// that fails, until a sweep holds nothing — without re-testing triangles that cannot have changed: a
// triangle's area changes only when one of its corners is held back, so after the first sweep only the
// triangles around newly held vertices are looked at again, in the order the sweeps would reach them.
class FoldGuard {
 public:
  /// @param ring, faces  one_ring_with_faces of the mesh (kept by reference)
  /// @param fixed        #V, vertices that never move (kept by reference)
  FoldGuard(std::span<const glm::uvec3> triangles, const OneRing& ring, std::span<const uint32_t> faces,
            std::span<const uint8_t> fixed, std::span<const glm::vec4> positions, float min_area_fraction)
      : triangles_(triangles),
        ring_(ring),
        faces_(faces),
        fixed_(fixed),
        floors_(triangles.size()),
        blocked_(fixed.size()),
        dirty_((triangles.size() + 63) / 64, 0) {
    for (size_t f = 0; f < triangles.size(); ++f) {
      const glm::uvec3 t = triangles[f];
      floors_[f] = min_area_fraction * area2(positions[t.x], positions[t.y], positions[t.z]);
    }
  }

  /// Holds back the planar step (now.xy ← before.xy) of free vertices until every triangle is at or above
  /// its floor or has no free corner left. Returns the number of vertices held.
  size_t hold_back(std::span<glm::vec4> now, std::span<const glm::vec4> before) {
    std::copy(fixed_.begin(), fixed_.end(), blocked_.begin());
    queued_ = false;
    size_t held = 0;
    // First sweep: every triangle. A hold queues the triangles already passed; those ahead see it anyway.
    for (uint32_t f = 0; f < uint32_t(triangles_.size()); ++f) {
      const glm::uvec3 t = triangles_[f];
      if (area2(now[t.x], now[t.y], now[t.z]) >= floors_[f]) continue;
      held += hold_corners(f, /*queue_ahead=*/false, now, before);
    }
    // Later sweeps: only the queued triangles, in order. A hold queues the triangles behind the current one
    // for the next sweep and those ahead of it for this one, as a full sweep would reach them.
    while (queued_) {
      queued_ = false;
      for (size_t word = 0; word < dirty_.size(); ++word) {
        uint64_t ahead = ~uint64_t(0);  // bits of this word the sweep has not passed yet
        while (const uint64_t bits = dirty_[word] & ahead) {
          const int bit = std::countr_zero(bits);
          dirty_[word] &= ~(uint64_t(1) << bit);
          ahead = bit == 63 ? 0 : ~uint64_t(0) << (bit + 1);
          const uint32_t f = uint32_t(word * 64 + size_t(bit));
          const glm::uvec3 t = triangles_[f];
          if (area2(now[t.x], now[t.y], now[t.z]) >= floors_[f]) continue;
          held += hold_corners(f, /*queue_ahead=*/true, now, before);
        }
      }
    }
    return held;
  }

 private:
  // Holds the free corners of triangle f and queues the other triangles around them: those behind f
  // always, those ahead only when asked (the first sweep reaches them anyway). f itself cannot change
  // again: all its corners are now held or fixed.
  size_t hold_corners(uint32_t f, bool queue_ahead, std::span<glm::vec4> now,
                      std::span<const glm::vec4> before) {
    size_t held = 0;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = triangles_[f][k];
      if (blocked_[v]) continue;
      blocked_[v] = 1;
      now[v].x = before[v].x;
      now[v].y = before[v].y;
      ++held;
      for (uint32_t i = ring_.start[v]; i < ring_.start[v + 1]; ++i) {
        const uint32_t g = faces_[i];
        if (g == f || (g > f && !queue_ahead)) continue;
        dirty_[g >> 6] |= uint64_t(1) << (g & 63);
        queued_ = true;
      }
    }
    return held;
  }

  std::span<const glm::uvec3> triangles_;
  const OneRing& ring_;
  std::span<const uint32_t> faces_;
  std::span<const uint8_t> fixed_;
  std::vector<float> floors_;     ///< #F twice the smallest planar area allowed
  std::vector<uint8_t> blocked_;  ///< #V fixed, or held in this step
  std::vector<uint64_t> dirty_;   ///< bit f: triangle f queued for another look
  bool queued_ = false;           ///< some bit of dirty_ is set
};

}  // namespace

OneRing one_ring(size_t vertex_count, std::span<const glm::uvec3> triangles) {
  return one_ring_with_faces(vertex_count, triangles, nullptr);
}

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
  std::vector<uint32_t> faces;
  const OneRing ring = one_ring_with_faces(nv, mesh->triangles, &faces);
  std::vector<uint8_t> fixed(nv);
  std::vector<float> inverse_valence(nv, 0.0f);
  uint32_t max_valence = 0;
  for (size_t v = 0; v < nv; ++v) {
    const uint32_t valence = ring.start[v + 1] - ring.start[v];
    fixed[v] = (v < mesh->boundary.size() && mesh->boundary[v]) || valence == 0;
    if (fixed[v]) continue;
    inverse_valence[v] = 1.0f / float(valence);
    max_valence = std::max(max_valence, valence);
  }
  // The movable vertices grouped by valence (a counting sort): each step computes every vertex from the
  // previous step alone, so the order is free, and with runs of equal valence the loop over a one-ring
  // ends where the branch predictor expects it to.
  std::vector<uint32_t> movable;
  {
    std::vector<uint32_t> first(max_valence + 2, 0);
    for (size_t v = 0; v < nv; ++v)
      if (!fixed[v]) ++first[ring.start[v + 1] - ring.start[v] + 1];
    for (size_t k = 1; k < first.size(); ++k) first[k] += first[k - 1];
    movable.resize(first.back());
    for (size_t v = 0; v < nv; ++v)
      if (!fixed[v]) movable[first[ring.start[v + 1] - ring.start[v]]++] = uint32_t(v);
  }
  if (params.iterations <= 0) {
    report.roughness_before = report.roughness_after = roughness(mesh->positions, ring, fixed);
    return report;
  }
  // Work on 16-byte points (single loads, no store-forwarding stalls), two buffers swapped per step. Every
  // step rewrites all movable vertices, so the fixed ones, set in both buffers here, never need copying.
  std::vector<glm::vec4> now(nv), before(nv);
  for (size_t v = 0; v < nv; ++v) now[v] = glm::vec4(mesh->positions[v], 0.0f);
  before = now;
  const glm::vec4 lambda(params.lambda, 0.0f);
  // The guard compares with the planar areas before smoothing, so no run of steps can shrink a triangle
  // below min_area_fraction of its original area.
  FoldGuard guard(mesh->triangles, ring, faces, fixed, now, params.min_area_fraction);
  for (int it = 0; it < params.iterations; ++it) {
    std::swap(now, before);
    double step_sum = 0.0;
    for (uint32_t v : movable) {
      glm::vec4 sum(0.0f);
      for (uint32_t i = ring.start[v]; i < ring.start[v + 1]; ++i) sum += before[ring.items[i]];
      const glm::vec4 u = sum * inverse_valence[v] - before[v];
      if (it == 0) step_sum += double(glm::length(glm::vec3(u)));  // the roughness before smoothing, for free
      now[v] = before[v] + lambda * u;
    }
    if (it == 0) report.roughness_before = movable.empty() ? 0.0 : step_sum / double(movable.size());
    report.held_back += guard.hold_back(now, before);
    ++report.iterations;
  }
  for (size_t v = 0; v < nv; ++v) mesh->positions[v] = glm::vec3(now[v]);
  // roughness() on the working points: the same value up to float rounding, at a fraction of the cost.
  double after_sum = 0.0;
  for (uint32_t v : movable) {
    glm::vec4 sum(0.0f);
    for (uint32_t i = ring.start[v]; i < ring.start[v + 1]; ++i) sum += now[ring.items[i]];
    after_sum += double(glm::length(glm::vec3(sum * inverse_valence[v] - now[v])));
  }
  report.roughness_after = movable.empty() ? 0.0 : after_sum / double(movable.size());
  return report;
}

}  // namespace relievo
