// Principal curvatures and directions per vertex, from a local quadric fitted over the two-ring
// (the discrete curvature analysis of Rössl & Kobbelt's line-art renderer, §4 of
// papers/line-art-rendering-3d-models.txt).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// Per-vertex principal curvatures (1 / model units) and their directions.
/// Sign convention: positive where the surface bends away from its normal, i.e. convex for outward normals
/// (a sphere of radius r with outward normals has both curvatures +1/r).
struct PrincipalCurvatures {
  std::vector<float> max_curvature;      ///< #V κ1: the principal curvature of larger magnitude
  std::vector<float> min_curvature;      ///< #V κ2: the other one (|κ2| <= |κ1|)
  std::vector<glm::vec3> max_direction;  ///< #V unit direction of κ1, tangent to the vertex normal
  std::vector<glm::vec3> min_direction;  ///< #V unit direction of κ2 (normal × max_direction)
  size_t fallback_vertices = 0;          ///< vertices with fewer than 3 distinct neighbours: curvature 0,
                                         ///< directions an arbitrary tangent frame
};

/// Fits w = a u² + b uv + c v² + d u + e v over each vertex's two-ring (vertices welded by position), in
/// the tangent frame of its normal, and takes the eigen-decomposition of the fitted surface's shape
/// operator. The linear terms absorb a tilted vertex normal. Directions are arbitrary where κ1 ≈ κ2
/// (flat or umbilic regions).
/// @param mesh  positions, unit normals and triangles (normals are computed when mesh.normals is empty)
PrincipalCurvatures principal_curvatures(const Mesh& mesh);

/// #V unit directions of maximum principal curvature (largest |κ|), tangent to the surface: across a
/// cylinder, around the circumference. Same as principal_curvatures(mesh).max_direction.
std::vector<glm::vec3> principal_directions(const Mesh& mesh);

/// #V mean curvature (κ1 + κ2) / 2 with the sign convention above (positive on convex ridges).
std::vector<float> mean_curvature(const Mesh& mesh);

}  // namespace relievo
