#include "relief/spine.h"

#include <algorithm>

#include "relief/edge_swap.h"
#include "relief/spine_regions.h"

namespace relievo {

namespace {

class Assembler {
 public:
  Assembler(const FlatMesh& flat, const Pruning& pruning, SpineMesh* out)
      : flat_(flat), pruning_(pruning), out_(*out), mid_(flat.triangles.size() * 3, -1) {}

  void run() {
    for (size_t r = 0; r < pruning_.regions.size(); ++r) fan(int32_t(r));
    for (uint32_t f = 0; f < flat_.triangles.size(); ++f) {
      if (pruning_.region_of[f] >= 0) continue;
      const int type = flat_.boundary_edge_count(f);
      if (type == 1)
        split_sleeve(f);
      else if (type == 0)
        split_junction(f);
      else
        fan_terminal(f);  // not reached: every T belongs to a region
    }
  }

 private:
  uint32_t corner(uint32_t f, int k) const { return flat_.triangles[f][k % 3]; }

  uint32_t add_vertex(glm::vec2 p) {
    out_.vertices.push_back(p);
    return uint32_t(out_.vertices.size() - 1);
  }

  // The spine vertex at the midpoint of interior edge (f, k), shared with the triangle across.
  uint32_t midpoint(uint32_t f, int k) {
    int32_t& m = mid_[3 * f + size_t(k)];
    if (m < 0) {
      m = int32_t(add_vertex(0.5f * (flat_.vertices[corner(f, k)] + flat_.vertices[corner(f, k + 1)])));
      const int g = flat_.neighbors[f][k];
      if (g >= 0) mid_[3 * size_t(g) + size_t(twin_edge(flat_, f, k))] = m;
    }
    return uint32_t(m);
  }

  void emit(uint32_t a, uint32_t b, uint32_t c) { out_.triangles.push_back({a, b, c}); }
  void spine_edge(uint32_t a, uint32_t b) { out_.spine_edges.push_back({a, b}); }

  void fan(int32_t r) {
    const FanRegion& region = pruning_.regions[size_t(r)];
    const uint32_t c = region.kind == FanCentre::edge_midpoint ? midpoint(region.face, region.edge)
                                                               : add_vertex(region.centre);
    for (uint32_t f : region.faces) {
      for (int k = 0; k < 3; ++k) {
        const int g = flat_.neighbors[f][k];
        if (g >= 0 && pruning_.region_of[size_t(g)] == r) continue;
        if (region.kind == FanCentre::edge_midpoint && f == region.face && k == region.edge) continue;
        const uint32_t u = corner(f, k), v = corner(f, k + 1);
        if (g < 0) {
          emit(c, u, v);
        } else {
          const uint32_t m = midpoint(f, k);
          emit(c, u, m);
          emit(c, m, v);
          spine_edge(c, m);
        }
      }
    }
  }

  // Sleeve (b1, b2, a) with outline edge b1→b2: the spine m1–m2 cuts off the apex triangle; the quad
  // (b1, b2, m1, m2) is split along its shorter diagonal.
  void split_sleeve(uint32_t f) {
    int kb = 0;
    while (flat_.neighbors[f][kb] >= 0) ++kb;
    const uint32_t b1 = corner(f, kb), b2 = corner(f, kb + 1), a = corner(f, kb + 2);
    const uint32_t m1 = midpoint(f, (kb + 1) % 3), m2 = midpoint(f, (kb + 2) % 3);
    emit(m1, a, m2);
    const auto& V = out_.vertices;
    if (glm::distance(V[b1], V[m1]) <= glm::distance(V[b2], V[m2])) {
      emit(b1, b2, m1);
      emit(b1, m1, m2);
    } else {
      emit(b1, b2, m2);
      emit(b2, m1, m2);
    }
    spine_edge(m1, m2);
  }

  // Junction: six triangles through its centroid and edge midpoints.
  void split_junction(uint32_t f) {
    const glm::vec2 centre =
        (flat_.vertices[corner(f, 0)] + flat_.vertices[corner(f, 1)] + flat_.vertices[corner(f, 2)]) / 3.0f;
    const uint32_t c = add_vertex(centre);
    for (int k = 0; k < 3; ++k) {
      const uint32_t m = midpoint(f, k);
      emit(c, corner(f, k), m);
      emit(c, m, corner(f, k + 1));
      spine_edge(c, m);
    }
  }

  void fan_terminal(uint32_t f) {
    int k = 0;
    while (flat_.neighbors[f][k] < 0) ++k;
    const uint32_t m = midpoint(f, k);
    emit(m, corner(f, k + 1), corner(f, k + 2));
    emit(m, corner(f, k + 2), corner(f, k));
  }

  const FlatMesh& flat_;
  const Pruning& pruning_;
  SpineMesh& out_;
  std::vector<int32_t> mid_;
};

void reclassify(SpineMesh* mesh) {
  for (size_t f = 0; f < mesh->triangles.size(); ++f) {
    const glm::uvec3 t = mesh->triangles[f];
    int spine = 0, constrained = 0;
    for (int k = 0; k < 3; ++k) {
      const bool s0 = mesh->is_spine(t[k]), s1 = mesh->is_spine(t[(k + 1) % 3]);
      spine += s0;
      if (mesh->opposite[3 * f + size_t(k)] < 0 || (s0 && s1)) ++constrained;
    }
    if (spine == 0 || spine == 3) ++mesh->report.unjoined;
    if (constrained == 0) ++mesh->report.junction_like;
  }
}

}  // namespace

SpineMesh spine(const FlatMesh& flat, const SpineParams& params) {
  SpineMesh out;
  out.vertices = flat.vertices;
  out.boundary_count = uint32_t(flat.vertices.size());
  out.loop_starts = flat.loop_starts;
  for (size_t f = 0; f < flat.triangles.size(); ++f) {
    switch (flat.boundary_edge_count(f)) {
      case 0:
        ++out.report.junction;
        break;
      case 1:
        ++out.report.sleeve;
        break;
      case 2:
        ++out.report.terminal;
        break;
      default:
        ++out.report.single;
        break;
    }
  }
  const Pruning pruning = prune_branches(flat, params, &out.report);
  out.triangles.reserve(flat.triangles.size() * 4);
  Assembler(flat, pruning, &out).run();
  link_half_edges(&out);
  if (params.edge_swaps)
    out.report.swaps =
        swap_edges(&out, size_t(std::max(0, params.max_swaps_per_triangle)) * out.triangles.size());
  reclassify(&out);
  return out;
}

}  // namespace relievo
