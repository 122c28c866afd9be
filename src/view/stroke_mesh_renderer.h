// StrokeMeshRenderer (mode 3): the volumetric stroke meshes in relief space on their canvas plane,
// Gouraud-lit by the point light (shaders/stroke_mesh.*), seen by an orbit camera.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <span>

#include "relief/stroke_mesh.h"
#include "render/shading.h"
#include "view/orbit_camera.h"

namespace relievo::view {

class GpuMesh;
class ShaderProgram;

class StrokeMeshRenderer {
 public:
  /// @throws GlError when the shaders do not build.
  explicit StrokeMeshRenderer(const std::filesystem::path& shader_directory);
  ~StrokeMeshRenderer();

  /// Uploads the meshes as one buffer, with the canvas plane [0, extent.x] × [0, extent.y] at z = 0 in
  /// `canvas_color` (linear RGB) beneath them.
  void set_meshes(std::span<const StrokeMesh> meshes, glm::vec2 extent, glm::vec3 canvas_color);
  bool ready() const { return mesh_ != nullptr; }
  glm::vec2 extent() const { return extent_; }
  size_t triangle_count() const;
  /// A perspective view of the whole canvas, tilted back by 30°.
  OrbitCamera default_camera(float aspect) const;

  void draw(const OrbitCamera& camera, float aspect, glm::vec3 light, const Material& material);

 private:
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<GpuMesh> mesh_;
  glm::vec2 extent_{1.0f};
  float top_ = 0.0f;  ///< highest vertex, relief units
};

}  // namespace relievo::view
