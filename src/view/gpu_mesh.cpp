#include "view/gpu_mesh.h"

#include "core/error.h"

namespace relievo::view {

namespace {

template <class T>
void attribute(const Buffer& buffer, GLuint location, int components, const std::vector<T>& values,
               GLenum usage) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(T)), values.data(), usage);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, sizeof(T), nullptr);
}

}  // namespace

GpuMesh::GpuMesh(const GpuMeshData& data)
    : vertex_count_(data.positions.size()), triangle_count_(data.triangles.size()) {
  const size_t n = vertex_count_;
  if (data.normals.size() != n || data.colors.size() != n ||
      (!data.outline_normals.empty() && data.outline_normals.size() != n))
    throw InputError("mesh", "attribute counts differ from the vertex count");
  for (const glm::uvec3& t : data.triangles)
    if (t.x >= n || t.y >= n || t.z >= n) throw InputError("mesh", "a triangle index is out of range");
  glBindVertexArray(vertex_array_.get());
  attribute(positions_, 0, 3, data.positions, GL_STATIC_DRAW);
  attribute(normals_, 1, 3, data.normals, GL_STATIC_DRAW);
  attribute(colors_, 2, 4, data.colors, GL_DYNAMIC_DRAW);
  attribute(outline_normals_, 3, 3, data.outline_normals.empty() ? data.normals : data.outline_normals,
            GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.triangles.size() * sizeof(glm::uvec3)),
               data.triangles.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("uploading a mesh of " + std::to_string(n) + " vertices");
}

void GpuMesh::update_colors(const std::vector<glm::vec4>& colors) {
  if (colors.size() != vertex_count_) throw InputError("mesh", "colour count differs from the vertex count");
  glBindBuffer(GL_ARRAY_BUFFER, colors_.get());
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(colors.size() * sizeof(glm::vec4)), colors.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::draw() const {
  glBindVertexArray(vertex_array_.get());
  glDrawElements(GL_TRIANGLES, GLsizei(triangle_count_ * 3), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace relievo::view
