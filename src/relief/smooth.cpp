#include "relief/smooth.h"

#include <algorithm>
#include <bit>

#include "core/float4.h"
#include "mesh/vertex_adjacency.h"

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

// The rows of one_ring, with beside each item the triangle it comes from (a row lists the corners at its
// vertex in mesh order, vertex_corners). Each corner lists the vertex after it: around an interior vertex
// of an oriented manifold every neighbour follows it in exactly one triangle, so each neighbour appears
// once.
OneRing one_ring_with_faces(size_t vertex_count, std::span<const glm::uvec3> triangles,
                            std::vector<uint32_t>* faces) {
  VertexCorners at = vertex_corners(vertex_count, triangles);
  OneRing ring;
  ring.items.resize(at.corners.size());
  if (faces) faces->resize(at.corners.size());
  for (size_t i = 0; i < at.corners.size(); ++i) {
    const uint32_t f = at.corners[i] / 3, k = at.corners[i] % 3;
    ring.items[i] = triangles[f][(k + 1) % 3];
    if (faces) (*faces)[i] = f;
  }
  ring.start = std::move(at.start);
  return ring;
}

// The fold-over guard of one smoothing step, with what does not change between steps built once. It gives
// exactly the result of the plain rule — sweep all triangles in order, holding back the corners of each
// that fails, until a sweep holds nothing — without re-testing triangles that cannot have changed: a
// triangle's area changes only when one of its corners is held back, so after the first sweep only the
// triangles around newly held vertices are looked at again, in the order the sweeps would reach them.
class FoldGuard {
 public:
  /// @param ring, faces  one_ring_with_faces of the mesh: its rows (ring.start) and faces are used, kept by
  ///                     reference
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

// The one-rings of the movable vertices, grouped by valence (a counting sort) and stored in that order.
// Each step computes every vertex from the previous step alone, so the order is free; within a group the
// loop over a one-ring has one fixed length (unrolled for the common valences), so it needs no row look-ups
// and ends where the branch predictor expects it to.
class UmbrellaRows {
 public:
  UmbrellaRows(const OneRing& ring, std::span<const uint8_t> fixed) {
    const size_t nv = fixed.size();
    uint32_t max_valence = 0;
    for (size_t v = 0; v < nv; ++v)
      if (!fixed[v]) max_valence = std::max(max_valence, ring.start[v + 1] - ring.start[v]);
    std::vector<uint32_t> first(max_valence + 2, 0);  // vertices of valence < k come before first[k]
    for (size_t v = 0; v < nv; ++v)
      if (!fixed[v]) ++first[ring.start[v + 1] - ring.start[v] + 1];
    for (size_t k = 1; k < first.size(); ++k) first[k] += first[k - 1];
    size_t items = 0;
    for (uint32_t k = 1; k <= max_valence; ++k) {
      if (first[k + 1] == first[k]) continue;
      runs_.push_back({k, first[k], first[k + 1], uint32_t(items)});
      items += size_t(k) * (first[k + 1] - first[k]);
    }
    vertices_.resize(first.back());
    for (size_t v = 0; v < nv; ++v)
      if (!fixed[v]) vertices_[first[ring.start[v + 1] - ring.start[v]]++] = uint32_t(v);
    neighbours_.resize(items);
    uint32_t* out = neighbours_.data();
    for (uint32_t v : vertices_)
      out = std::copy(ring.items.begin() + ring.start[v], ring.items.begin() + ring.start[v + 1], out);
  }

  size_t size() const { return vertices_.size(); }

  /// Calls visit(v, U(P)_v) for every movable vertex v, U(P)_v = mean(one-ring of v) − p[v].
  template <class Visit>
  void for_each(std::span<const glm::vec4> p, Visit&& visit) const {
    for (const Run& run : runs_) {
      switch (run.valence) {
        case 3:
          visit_run<3>(run, p, visit);
          break;
        case 4:
          visit_run<4>(run, p, visit);
          break;
        case 5:
          visit_run<5>(run, p, visit);
          break;
        case 6:
          visit_run<6>(run, p, visit);
          break;
        case 7:
          visit_run<7>(run, p, visit);
          break;
        case 8:
          visit_run<8>(run, p, visit);
          break;
        default:
          visit_run<0>(run, p, visit);
      }
    }
  }

 private:
  struct Run {
    uint32_t valence, begin, end;  ///< vertices_[begin, end) have this valence
    uint32_t items;                ///< their one-rings start at neighbours_[items]
  };

  // Valence = kValence when that is > 0 (a loop of constant length), else run.valence.
  template <int kValence, class Visit>
  void visit_run(const Run& run, std::span<const glm::vec4> p, Visit& visit) const {
    const uint32_t valence = kValence > 0 ? uint32_t(kValence) : run.valence;
    const float inverse = 1.0f / float(valence);
    const uint32_t* ring = neighbours_.data() + run.items;
    for (uint32_t i = run.begin; i < run.end; ++i, ring += valence) {
      glm::vec4 sum(0.0f);
      for (uint32_t j = 0; j < valence; ++j) sum += p[ring[j]];
      const uint32_t v = vertices_[i];
      visit(v, sum * inverse - p[v]);
    }
  }

  std::vector<Run> runs_;
  std::vector<uint32_t> vertices_;    ///< the movable vertices, by valence
  std::vector<uint32_t> neighbours_;  ///< their one-rings, in the same order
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
  OneRing ring = one_ring_with_faces(nv, mesh->triangles, &faces);
  std::vector<uint8_t> fixed(nv);
  for (size_t v = 0; v < nv; ++v)
    fixed[v] = (v < mesh->boundary.size() && mesh->boundary[v]) || ring.start[v] == ring.start[v + 1];
  if (params.iterations <= 0) {
    report.roughness_before = report.roughness_after = roughness(mesh->positions, ring, fixed);
    return report;
  }
  const UmbrellaRows rows(ring, fixed);
  std::vector<uint32_t>().swap(ring.items);  // the rows hold what is needed of it; the guard uses start
  // Work on 16-byte points (single loads, no store-forwarding stalls), two buffers swapped per step. Every
  // step rewrites all movable vertices, so the fixed ones, set in both buffers here, never need copying.
  std::vector<glm::vec4> now(nv), before(nv);
  for (size_t v = 0; v < nv; ++v) now[v] = glm::vec4(mesh->positions[v], 0.0f);
  before = now;
  const glm::vec4 lambda(params.lambda, 0.0f);
  // The guard compares with the planar areas before smoothing, so no run of steps can shrink a triangle
  // below min_area_fraction of its original area.
  FoldGuard guard(mesh->triangles, ring, faces, fixed, now, params.min_area_fraction);
  // Mean |U(P)| over the movable vertices, as roughness() computes it (up to float rounding).
  double length_sum = 0.0;
  const auto add_length = [&](const glm::vec4& u) { length_sum += double(glm::length(glm::vec3(u))); };
  const double movable = double(std::max<size_t>(1, rows.size()));
  for (int it = 0; it < params.iterations; ++it) {
    std::swap(now, before);
    const auto step = [&](uint32_t v, const glm::vec4& u) { now[v] = before[v] + lambda * u; };
    if (it == 0) {  // the roughness before smoothing, for free
      rows.for_each(before, [&](uint32_t v, const glm::vec4& u) { add_length(u), step(v, u); });
      report.roughness_before = length_sum / movable;
    } else {
      rows.for_each(before, step);
    }
    report.held_back += guard.hold_back(now, before);
    ++report.iterations;
  }
  for (size_t v = 0; v < nv; ++v) mesh->positions[v] = glm::vec3(now[v]);
  length_sum = 0.0;
  rows.for_each(now, [&](uint32_t, const glm::vec4& u) { add_length(u); });
  report.roughness_after = length_sum / movable;
  return report;
}

}  // namespace relievo
