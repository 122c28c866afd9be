// ModelRenderer (mode 1): the painted model with the two-pass inverted hull (adaptive-stylization paper §3).
// Pass 1 draws the back faces of the model extruded along its outline normals by lerp(t_min, t_max, red)
// in the outline colour; pass 2 draws the front faces unextruded, toon-shaded (N bands), Lambert-shaded or
// in the vertex-colour view RGB(1, 1-r, 1-r) (shaders/outline.*, model.*).
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>

#include "mesh/mesh.h"
#include "render/outline_render.h"
#include "view/orbit_camera.h"

namespace relievo::view {

class GpuMesh;
class ShaderProgram;

enum class ModelShading { toon, lambert, vertex_colors };

struct ModelSettings {
  /// Hull widths (fractions of the bounding radius), constant width, silhouette only, colours, toon bands,
  /// ambient and the view-space light direction: the parameters of the CPU outline.png render.
  OutlineRenderParams look;
  bool outline = true;                        ///< pass 1 on
  ModelShading shading = ModelShading::toon;  ///< pass 2
};

class ModelRenderer {
 public:
  /// @throws GlError when the shaders do not build.
  explicit ModelRenderer(const std::filesystem::path& shader_directory);
  ~ModelRenderer();

  /// Uploads a mesh (computing smoothed outline normals where it has split normals).
  /// @throws InputError for an empty or inconsistent mesh.
  void set_mesh(const Mesh& mesh);
  /// Re-uploads the colours of the current mesh (painting).
  void update_colors(const Mesh& mesh);
  bool ready() const { return mesh_ != nullptr; }
  const BoundingSphere& bounds() const { return bounds_; }
  /// The default camera: the bounding sphere framed as the canvas camera frames it (canvas/camera.h), from
  /// `yaw`, `pitch` (degrees; 0, 0 = from +z) for a viewport of `aspect`.
  OrbitCamera default_camera(float aspect, float yaw_degrees = 0.0f, float pitch_degrees = 0.0f) const;
  /// Positions whose split normals were smoothed for the hull.
  size_t smoothed_positions() const { return smoothed_positions_; }

  /// Draws into the bound framebuffer (viewport set, colour and depth cleared by the caller).
  void draw(const OrbitCamera& camera, float aspect, const ModelSettings& settings);

 private:
  std::unique_ptr<ShaderProgram> outline_program_, model_program_;
  std::unique_ptr<GpuMesh> mesh_;
  BoundingSphere bounds_;
  size_t smoothed_positions_ = 0;
};

}  // namespace relievo::view
