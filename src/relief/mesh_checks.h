// check_stroke_mesh: the promises a stroke mesh keeps (the "mesh properties" of the relief stage), checked
// one by one so tests and the stress tool can tell exactly which one failed.
#pragma once

#include <cstddef>
#include <string>

#include "relief/polygon.h"
#include "relief/stroke_mesh.h"

namespace relievo {

struct MeshCheckParams {
  float min_area_fraction = 1e-6f;  ///< ε: no triangle's planar area below this × (shortest outline edge)²
  float min_upward = 0.99f;         ///< share of faces whose normal has z > 0
  float spine_dip_tolerance = 0.0f;  ///< a spine vertex counts as a dip when lower than all its (≥ 2) spine
                                     ///< neighbours by more than this × the mesh's maximum height
};

struct MeshCheck {
  bool sizes = false;  ///< all per-vertex arrays have #V entries, indices in range, values finite
  bool manifold =
      false;      ///< every edge has one or two triangles (opposite orientations), every vertex one fan
  int euler = 0;  ///< V − E + F
  size_t boundary_loops = 0;         ///< closed boundary-edge loops
  bool boundary_flags = false;       ///< the vertices on boundary edges are exactly those flagged boundary
  float upward = 0.0f;               ///< share of faces with normal z > 0
  bool boundary_on_canvas = false;   ///< boundary vertices at z = 0
  bool boundary_on_outline = false;  ///< boundary vertices are the outline's points (when one is given)
  bool heights_nonnegative = false;
  float min_area = 0.0f;      ///< smallest planar triangle area
  float area_epsilon = 0.0f;  ///< the ε it is compared with
  size_t spine_dips = 0;      ///< spine vertices lower than all their spine neighbours (≥ 2 of them)
  std::string failure;        ///< first failed property, empty when all pass

  bool ok() const { return failure.empty(); }
};

/// Checks a stroke mesh: sizes, 2-manifold disc with holes (Euler characteristic 1 − holes, one boundary
/// loop per outline loop), boundary flags, orientation, boundary on the canvas and on the outline, heights,
/// minimum triangle area, spine dips.
/// @param outline  the polygon it was built from (its loop count and points are compared), or nullptr
///                 (then the mesh must be one disc with as many holes as it has extra boundary loops)
MeshCheck check_stroke_mesh(const StrokeMesh& mesh, const Polygon* outline,
                            const MeshCheckParams& params = {});

}  // namespace relievo
