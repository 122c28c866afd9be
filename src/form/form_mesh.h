// form_mesh: a height field (the form base) as an adaptive triangle mesh — flat parts take few triangles,
// curved parts many — for the relief's glTF.
//
// Method (restricted quadtree): the canvas rectangle is tiled by square root cells of `block` grid cells;
// each is split into four while the height field deviates from the cell's triangulation by more than
// `tolerance` at any grid node inside it (a cell is drawn as a fan of four triangles around its centre),
// down to one grid cell. The leaves are then balanced 2:1 (no leaf borders one less than half its size),
// so a side of a leaf carries at most its midpoint as an extra vertex, which the fan takes in: the mesh
// has no cracks (no T-junctions).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

struct FormMeshParams {
  float tolerance = 1e-3f;    ///< largest height deviation of a leaf from the field at its grid nodes,
                              ///< height units (relief units: one pixel at 1024 px), > 0
  int block = 64;             ///< root cell size in grid cells, a power of two in [1, 4096]
};

struct FormMesh {
  std::vector<glm::vec3> positions;   ///< relief space (x right, y up, z = height), on [0, 1] × [0, aspect]
  std::vector<glm::vec3> normals;     ///< unit normals of the height field at the vertices
  std::vector<glm::uvec3> triangles;  ///< counter-clockwise seen from +z
  size_t leaves = 0;                  ///< quadtree leaves
  float max_error = 0.0f;  ///< largest deviation from the field found at the grid nodes while splitting
};

/// Meshes `height` (W×H, row 0 at the top, as Relief::height; pixel (i, j) is the sample at relief
/// ((i + 0.5) / W, aspect − (j + 0.5) / W)) over the rectangle [0, 1] × [0, aspect]. The grid has a node
/// spacing of at most one pixel; node heights are the field sampled bilinearly there.
/// @throws InputError for an empty field, a non-positive aspect or a parameter out of range.
FormMesh form_mesh(const Image<float>& height, float aspect, const FormMeshParams& params = {});

}  // namespace relievo
