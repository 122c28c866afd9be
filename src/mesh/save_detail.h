// Shared by the mesh writers (internal to src/mesh).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// A mesh's normals and colours, computed / defaulted when absent.
struct CompleteMesh {
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;
};

/// Checks the mesh's attribute counts and indices and fills missing normals and colours.
/// @throws GeometryError when the mesh is inconsistent.
CompleteMesh complete_mesh(const Mesh& mesh);

}  // namespace relievo
