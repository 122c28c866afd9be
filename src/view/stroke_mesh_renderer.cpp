#include "view/stroke_mesh_renderer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "view/gpu_mesh.h"
#include "view/shader_program.h"

namespace relievo::view {

StrokeMeshRenderer::StrokeMeshRenderer(const std::filesystem::path& shader_directory)
    : program_(std::make_unique<ShaderProgram>("stroke_mesh.vert", "stroke_mesh.frag", shader_directory)) {}

StrokeMeshRenderer::~StrokeMeshRenderer() = default;

void StrokeMeshRenderer::set_meshes(std::span<const StrokeMesh> meshes, glm::vec2 extent,
                                    glm::vec3 canvas_color) {
  GpuMeshData data;
  size_t vertices = 4, triangles = 2;
  for (const StrokeMesh& mesh : meshes) {
    vertices += mesh.positions.size();
    triangles += mesh.triangles.size();
  }
  data.positions.reserve(vertices);
  data.normals.reserve(vertices);
  data.colors.reserve(vertices);
  data.triangles.reserve(triangles);
  const glm::vec4 canvas(canvas_color, 1.0f);
  for (const glm::vec2 corner :
       {glm::vec2(0, 0), glm::vec2(extent.x, 0), glm::vec2(extent.x, extent.y), glm::vec2(0, extent.y)}) {
    data.positions.emplace_back(corner, -1e-4f);  // a hair below the stroke boundaries (z = 0)
    data.normals.emplace_back(0.0f, 0.0f, 1.0f);
    data.colors.push_back(canvas);
  }
  data.triangles.push_back({0, 1, 2});
  data.triangles.push_back({0, 2, 3});
  for (const StrokeMesh& mesh : meshes) {
    const size_t n = mesh.positions.size();
    if (mesh.normals.size() != n || mesh.colors.size() != n)
      throw InputError("stroke mesh", "attribute counts differ");
    const uint32_t base = uint32_t(data.positions.size());
    data.positions.insert(data.positions.end(), mesh.positions.begin(), mesh.positions.end());
    data.normals.insert(data.normals.end(), mesh.normals.begin(), mesh.normals.end());
    for (const glm::vec3& c : mesh.colors) data.colors.emplace_back(c, 1.0f);
    for (const glm::uvec3& t : mesh.triangles) {
      if (t.x >= n || t.y >= n || t.z >= n)
        throw InputError("stroke mesh", "a triangle index is out of range");
      data.triangles.push_back(t + base);
    }
  }
  mesh_ = std::make_unique<GpuMesh>(data);
  extent_ = extent;
  top_ = 0.0f;
  for (const glm::vec3& p : data.positions) top_ = std::max(top_, p.z);
}

size_t StrokeMeshRenderer::triangle_count() const {
  return mesh_ ? mesh_->triangle_count() - 2 : 0;
}

OrbitCamera StrokeMeshRenderer::default_camera(float aspect) const {
  const float radius = std::max(0.5f * std::max(extent_.y, extent_.x / std::max(aspect, 1e-6f)), top_);
  OrbitCamera camera = OrbitCamera::framing(glm::vec3(extent_ * 0.5f, 0.0f), radius, 0.95f);
  camera.pitch = -0.5236f;
  return camera;
}

void StrokeMeshRenderer::draw(const OrbitCamera& camera, float aspect, glm::vec3 light,
                              const Material& material) {
  if (!mesh_) return;
  ShaderProgram& p = *program_;
  p.use();
  p.set("u_view_projection", camera.projection(aspect) * camera.view());
  p.set("u_eye", camera.eye());
  p.set("u_light", light);
  p.set(std::string("u_material"), material);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  mesh_->draw();
}

}  // namespace relievo::view
