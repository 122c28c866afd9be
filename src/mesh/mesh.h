// Mesh: the painted triangle mesh every later stage reads. Plain data, no library types.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace relievo {

/// An indexed triangle mesh with per-vertex normals and linear RGBA vertex colours.
/// The red channel is the artist's paint: detail (stroke density/size) and outline weight, in [0, 1].
struct Mesh {
  std::vector<glm::vec3> positions;    ///< #V model-space positions
  std::vector<glm::vec3> normals;      ///< #V unit vertex normals (angle-weighted when computed)
  std::vector<glm::vec4> colors;       ///< #V linear RGBA in [0, 1]
  std::vector<glm::uvec3> triangles;   ///< #F counter-clockwise vertex indices
  std::vector<uint32_t> face_objects;  ///< #F object index per face (scene objects); empty = all object 0

  size_t vertex_count() const { return positions.size(); }
  size_t face_count() const { return triangles.size(); }
  /// The object a face belongs to.
  uint32_t object_of(size_t face) const { return face_objects.empty() ? 0u : face_objects[face]; }
  /// Number of distinct objects (1 + the largest object index).
  uint32_t object_count() const;
};

/// The centre and radius of a sphere containing every vertex (bounding-box centre; radius to the farthest).
struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};
BoundingSphere bounding_sphere(const Mesh& mesh);

}  // namespace relievo
