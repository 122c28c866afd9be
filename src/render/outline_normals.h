// outline_normals: the directions the inverted hull extrudes along. Where a mesh has split normals (hard
// edges: several vertices at one position with different normals), extruding each copy along its own
// normal tears the hull open; every copy at one position gets the angle-weighted mean normal of all the
// faces around that position instead. Vertices without differing copies keep their own normal (or the
// angle-weighted face normal when the mesh has none).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

struct OutlineNormals {
  std::vector<glm::vec3> normals;  ///< #V unit extrusion directions
  size_t split_positions = 0;      ///< positions whose copies carried different normals (smoothed)
};

/// Copies are vertices with bit-identical positions. Deterministic.
OutlineNormals outline_normals(const Mesh& mesh);

}  // namespace relievo
