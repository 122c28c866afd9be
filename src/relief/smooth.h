// smooth: Belyaev's umbrella operator, applied iteratively (volumetric-strokes.txt §2.3.3, eq. 1–2):
// P ← P + λ ⊙ U(P), U(P) = mean(one-ring neighbours) − P, λ = (1.2, 1.2, 1.0) component-wise.
// Boundary vertices stay where they are (on the canvas, z = 0).
//
// Stability: with λ_xy = 1.2 > 1 the operator overshoots the neighbours' centroid, and the highest
// frequencies of an irregular one-ring are amplified (gain |1 − λk| > 1 for Laplacian eigenvalues k > 5/3).
// Every step is therefore guarded: a vertex whose move would flip a triangle, or shrink it below
// min_area_fraction of its planar area before smoothing, keeps its previous planar position for that step
// (its z still moves); a guarded vertex whose own triangles still fail (its neighbours moved) is held too,
// until every triangle passes — holding all of them restores the previous, valid step. The stroke stays a
// height field over the canvas (no fold-overs), and z (λ_z = 1, a plain average of non-negative neighbours)
// stays ≥ 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "relief/stroke_mesh.h"

namespace relievo {

struct SmoothParams {
  int iterations = 4;                  ///< umbrella passes
  glm::vec3 lambda{1.2f, 1.2f, 1.0f};  ///< step per component (eq. 1)
  float min_area_fraction = 0.25f;     ///< guard: no triangle's planar area may fall below this × its area
                                       ///< before smoothing
};

struct SmoothReport {
  int iterations = 0;
  double roughness_before = 0.0;  ///< mean |U(P)| over interior vertices, relief units
  double roughness_after = 0.0;
  size_t held_back = 0;  ///< vertex steps whose planar part was withheld by the guard
};

/// One-ring adjacency in compressed rows, built once per mesh (a flat array, cheaper to build and walk
/// than a half-edge mesh for the many small stroke meshes): items[start[v] …
/// start[v+1]) lists, for each triangle at v, the vertex following v in it. For an interior vertex of an
/// oriented 2-manifold that is each neighbour exactly once; boundary vertices (which never move) miss one.
struct OneRing {
  std::vector<uint32_t> start;
  std::vector<uint32_t> items;
};
OneRing one_ring(size_t vertex_count, std::span<const glm::uvec3> triangles);

/// Mean |U(P)| over the vertices not flagged `fixed` (0 when there are none).
double roughness(std::span<const glm::vec3> positions, const OneRing& ring, std::span<const uint8_t> fixed);

/// Smooths the mesh in place (positions; normals are left to the caller). Vertices with boundary[v] set
/// never move.
SmoothReport smooth(StrokeMesh* mesh, const SmoothParams& params = {});

}  // namespace relievo
