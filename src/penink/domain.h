// SurfaceDomain: the parameter domain (u, v) the pen-and-ink strokes are laid out in, as plain data: a
// (u, v) per triangle corner and a chart per triangle. Hatching lines are straight lines of one chart's
// domain (Winkenbach & Salesin 1996, §3.1).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

struct SurfaceDomain {
  /// #F × 3 per-corner (u, v); each chart scaled so that its uv area equals its 3D area (model units²),
  /// so one uv unit is about one model unit on the surface.
  std::vector<std::array<glm::vec2, 3>> corner_uv;
  std::vector<uint32_t> face_chart;  ///< #F chart index in [0, chart_count)
  uint32_t chart_count = 0;
};

/// The domain of a mesh: its first texture-coordinate set (Mesh::corner_texcoords[0]) with one chart per
/// object, each scaled to its 3D area. Faces whose uv triangle is degenerate keep their uvs (no line
/// crosses them); `warning` (when not null) receives a line when some are.
/// @throws InputError when the mesh has no texture coordinates, they are mis-sized or not finite, or a
///         chart's uv area is zero.
SurfaceDomain penink_domain(const Mesh& mesh, std::string* warning);

}  // namespace relievo
