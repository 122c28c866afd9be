#include "relief/edge_swap.h"

#include <algorithm>
#include <cmath>

#include "core/geometry.h"
#include "mesh/vertex_adjacency.h"

namespace relievo {

void link_half_edges(SpineMesh* mesh) {
  const size_t nf = mesh->triangles.size();
  // Each half-edge u→v (corner k of f, u at it) finds v→u among the corners at v: the one whose next
  // vertex is u. Should several match (a non-manifold edge), the last corner wins.
  const VertexCorners at = vertex_corners(mesh->vertices.size(), mesh->triangles);
  mesh->opposite.assign(nf * 3, -1);
  for (uint32_t f = 0; f < nf; ++f) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t u = mesh->triangles[f][k], v = mesh->triangles[f][(k + 1) % 3];
      for (uint32_t i = at.start[v]; i < at.start[v + 1]; ++i) {
        const uint32_t corner = at.corners[i];
        if (mesh->triangles[corner / 3][(corner % 3 + 1) % 3] == u)
          mesh->opposite[3 * f + k] = int32_t(corner);
      }
    }
  }
}

namespace {

// > 0 when d lies inside the circle through the counter-clockwise triangle (a, b, c).
double in_circle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const glm::dvec2 ad = a - d, bd = b - d, cd = c - d;
  const double a2 = glm::dot(ad, ad), b2 = glm::dot(bd, bd), c2 = glm::dot(cd, cd);
  return ad.x * (bd.y * c2 - b2 * cd.y) - ad.y * (bd.x * c2 - b2 * cd.x) + a2 * (bd.x * cd.y - bd.y * cd.x);
}

}  // namespace

size_t swap_edges(SpineMesh* mesh, size_t max_swaps) {
  auto& tri = mesh->triangles;
  auto& opp = mesh->opposite;
  const auto vertex = [&](int32_t he) { return tri[size_t(he / 3)][size_t(he % 3)]; };
  const auto next = [](int32_t he) { return he - he % 3 + (he % 3 + 1) % 3; };
  std::vector<int32_t> stack;
  std::vector<uint8_t> queued(opp.size(), 0);
  for (int32_t he = 0; he < int32_t(opp.size()); ++he)
    if (opp[size_t(he)] > he) stack.push_back(he), queued[size_t(he)] = 1;
  size_t swaps = 0;
  while (!stack.empty() && swaps < max_swaps) {
    const int32_t he = stack.back();
    stack.pop_back();
    queued[size_t(he)] = 0;
    const int32_t tw = opp[size_t(he)];
    if (tw < 0) continue;
    // Triangle f = (p, q, r) with he = p→q; triangle g = (q, p, s) with tw = q→p.
    const uint32_t p = vertex(he), q = vertex(next(he)), r = vertex(next(next(he)));
    const uint32_t s = vertex(next(next(tw)));
    const bool ps = mesh->is_spine(p), qs = mesh->is_spine(q), rs = mesh->is_spine(r), ss = mesh->is_spine(s);
    if (ps && qs) continue;  // a spine edge
    if (rs == ss) continue;  // the new edge would join two spine or two boundary vertices
    const glm::dvec2 P(mesh->vertices[p]), Q(mesh->vertices[q]), R(mesh->vertices[r]), S(mesh->vertices[s]);
    const double scale = glm::dot(Q - P, Q - P) + glm::dot(R - S, R - S);
    if (!(orient(P, S, R) > 1e-9 * scale) || !(orient(S, Q, R) > 1e-9 * scale)) continue;  // not convex
    if (!(in_circle(P, Q, R, S) > 1e-12 * scale * scale)) continue;                        // already Delaunay
    // Outer half-edges before the swap.
    const int32_t qr = opp[size_t(next(he))], rp = opp[size_t(next(next(he)))];
    const int32_t ps_ = opp[size_t(next(tw))], sq = opp[size_t(next(next(tw)))];
    const uint32_t f = uint32_t(he / 3), g = uint32_t(tw / 3);
    tri[f] = glm::uvec3(p, s, r);  // edges p→s, s→r, r→p
    tri[g] = glm::uvec3(s, q, r);  // edges s→q, q→r, r→s
    const auto link = [&](int32_t a, int32_t b) {
      opp[size_t(a)] = b;
      if (b >= 0) opp[size_t(b)] = a;
    };
    link(int32_t(3 * f + 0), ps_);
    link(int32_t(3 * f + 1), int32_t(3 * g + 2));
    link(int32_t(3 * f + 2), rp);
    link(int32_t(3 * g + 0), sq);
    link(int32_t(3 * g + 1), qr);
    ++swaps;
    for (int32_t e : {int32_t(3 * f + 0), int32_t(3 * f + 2), int32_t(3 * g + 0), int32_t(3 * g + 1)}) {
      if (opp[size_t(e)] < 0) continue;  // outline
      const int32_t key = std::min(e, opp[size_t(e)]);
      if (!queued[size_t(key)]) stack.push_back(key), queued[size_t(key)] = 1;
    }
  }
  return swaps;
}

}  // namespace relievo
