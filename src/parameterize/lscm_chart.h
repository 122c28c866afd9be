// lscm_chart: the free-boundary least-squares conformal map of one disk-like chart, through CGAL's
// Surface_mesh_parameterization (the only translation unit of the stage that includes CGAL).
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace relievo::parameterize_detail {

/// LSCM_parameterizer_3 with its default border parameterizer (two boundary vertices pinned, far apart
/// along the chart's longest extent) and CGAL's Eigen sparse solver.
/// @param positions  #V vertex positions (model units)
/// @param triangles  #F counter-clockwise vertex indices, each < #V; should form a topological disk
/// @param error      when not null and the map fails: CGAL's reason ("Input mesh is not a topological
///                   disc", "Cannot solve linear system", …) or the mesh construction's
/// @return #V uv per vertex (conformal up to a similarity; not scaled), or nullopt when the mesh could not
///         be built (a non-manifold triangle), has no boundary, or the solve failed. Never throws for
///         geometric reasons.
std::optional<std::vector<glm::dvec2>> lscm_chart(std::span<const glm::dvec3> positions,
                                                  std::span<const glm::uvec3> triangles, std::string* error);

}  // namespace relievo::parameterize_detail
