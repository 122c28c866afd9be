// GpuMesh: an indexed triangle mesh in GL buffers. Attribute locations, shared by every mesh shader:
// 0 position (vec3), 1 normal (vec3), 2 colour (vec4, linear RGBA), 3 outline normal (vec3).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "view/gl_objects.h"

namespace relievo::view {

struct GpuMeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;          ///< #V
  std::vector<glm::vec4> colors;           ///< #V
  std::vector<glm::vec3> outline_normals;  ///< #V, or empty (then the normals are used)
  std::vector<glm::uvec3> triangles;
};

class GpuMesh {
 public:
  /// @throws InputError when the attribute counts differ or an index is out of range; GlError on GL failure.
  explicit GpuMesh(const GpuMeshData& data);
  /// Rewrites the colours (same vertex count), e.g. while painting.
  void update_colors(const std::vector<glm::vec4>& colors);
  void draw() const;
  size_t vertex_count() const { return vertex_count_; }
  size_t triangle_count() const { return triangle_count_; }

 private:
  VertexArray vertex_array_;
  Buffer positions_, normals_, colors_, outline_normals_, indices_;
  size_t vertex_count_ = 0;
  size_t triangle_count_ = 0;
};

}  // namespace relievo::view
