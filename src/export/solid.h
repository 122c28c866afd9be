// relief_solid: one closed, watertight solid of the relief at physical size, for printing or milling —
// the height field as the top surface over a base slab, four side walls and a flat bottom.
//
// Units: metres (glTF's unit). The canvas is width_mm wide; heights scale with it (relief units are
// canvas widths), times relief_scale; the base slab is base_mm thick, so the bottom lies at z = 0, the
// bare canvas at z = base_mm and the paint above it. x right, y up (as relief space), origin at the
// bottom-left corner of the bottom face.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

struct SolidParams {
  float width_mm = 150.0f;    ///< physical canvas width, millimetres, > 0
  float base_mm = 3.0f;       ///< thickness of the slab under the bare canvas, millimetres, > 0
  float relief_scale = 1.0f;  ///< height exaggeration, > 0 (1 = true to the relief)
  int max_cells = 512;        ///< grid cells across the width at most (the field's width if smaller), ≥ 1
};

struct SolidMesh {
  std::vector<glm::vec3> positions;   ///< metres; every position used, each edge shared by two faces
  std::vector<glm::uvec3> triangles;  ///< counter-clockwise seen from outside
  int cells_x = 0, cells_y = 0;       ///< top-surface grid
};

/// Builds the solid from a height field (relief units; row 0 at the top, as Relief::height) spanning
/// [0, 1] × [0, aspect]. The top grid samples the field bilinearly at its nodes.
/// @throws InputError for an empty field or a parameter out of range.
SolidMesh relief_solid(const Image<float>& height, float aspect, const SolidParams& params = {});

/// The enclosed volume (divergence theorem), cubic metres; positive when the faces point outward.
double signed_volume(const SolidMesh& solid);

/// True when the solid is a closed, consistently oriented 2-manifold (mesh/manifold.h): every edge is used
/// by exactly two faces, once in each direction, the faces at each vertex form one fan, and every
/// position is used.
bool is_closed_manifold(const SolidMesh& solid);

}  // namespace relievo
