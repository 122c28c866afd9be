#include "view/model_renderer.h"

#include <algorithm>
#include <cmath>

#include "canvas/camera.h"
#include "core/error.h"
#include "render/outline_normals.h"
#include "view/gpu_mesh.h"
#include "view/shader_program.h"

namespace relievo::view {

ModelRenderer::ModelRenderer(const std::filesystem::path& shader_directory)
    : outline_program_(std::make_unique<ShaderProgram>("outline.vert", "outline.frag", shader_directory)),
      model_program_(std::make_unique<ShaderProgram>("model.vert", "model.frag", shader_directory)) {}

ModelRenderer::~ModelRenderer() = default;

void ModelRenderer::set_mesh(const Mesh& mesh) {
  if (mesh.positions.empty() || mesh.triangles.empty()) throw InputError("model", "the mesh is empty");
  OutlineNormals outline = outline_normals(mesh);
  GpuMeshData data{mesh.positions, mesh.normals, mesh.colors, std::move(outline.normals), mesh.triangles};
  if (data.colors.size() != data.positions.size())
    data.colors.assign(data.positions.size(), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  mesh_ = std::make_unique<GpuMesh>(data);
  bounds_ = bounding_sphere(mesh);
  smoothed_positions_ = outline.split_positions;
}

void ModelRenderer::update_colors(const Mesh& mesh) {
  if (mesh_) mesh_->update_colors(mesh.colors);
}

OrbitCamera ModelRenderer::default_camera(float aspect, float yaw_degrees, float pitch_degrees) const {
  FramingParams framing;
  framing.yaw_degrees = yaw_degrees;
  framing.pitch_degrees = pitch_degrees;
  framing.height = 1000;
  framing.width = std::max(1, int(std::lround(1000.0f * aspect)));
  const Camera canvas_camera = frame_bounding_sphere(bounds_, framing);
  OrbitCamera camera;
  camera.target = canvas_camera.target;
  camera.distance = glm::length(canvas_camera.eye - canvas_camera.target);
  camera.yaw = glm::radians(yaw_degrees);
  camera.pitch = glm::radians(pitch_degrees);
  camera.fov_y = glm::radians(canvas_camera.fov_y_degrees);
  return camera;
}

void ModelRenderer::draw(const OrbitCamera& camera, float aspect, const ModelSettings& settings) {
  if (!mesh_) return;
  const glm::mat4 model_view = camera.view();
  const glm::mat4 projection = camera.projection(aspect);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CCW);

  const OutlineRenderParams& look = settings.look;
  if (settings.outline) {
    ShaderProgram& p = *outline_program_;
    p.use();
    p.set("u_model_view", model_view);
    p.set("u_projection", projection);
    p.set("u_t_min", look.hull.t_min * bounds_.radius);
    p.set("u_t_max", look.hull.t_max * bounds_.radius);
    p.set("u_constant_width", look.hull.constant_width ? 1 : 0);
    // Widths agree with the fixed ones at the default distance and stay the same on screen when zooming.
    p.set("u_reference_distance", std::max(default_camera(aspect).distance, 1e-6f));
    p.set("u_outline_color", look.outline_color);
    glCullFace(GL_FRONT);  // keep the back faces of the hull
    if (look.silhouette_only) glDisable(GL_DEPTH_TEST);
    mesh_->draw();
    glEnable(GL_DEPTH_TEST);
  }

  ShaderProgram& p = *model_program_;
  p.use();
  p.set("u_model_view", model_view);
  p.set("u_projection", projection);
  p.set("u_normal_matrix", glm::transpose(glm::inverse(glm::mat3(model_view))));
  p.set("u_shading", int(settings.shading));
  p.set("u_bands", std::max(look.bands, 2));
  p.set("u_light_direction", glm::normalize(look.light_direction));
  p.set("u_base_color", look.base_color);
  p.set("u_ambient", std::clamp(look.ambient, 0.0f, 1.0f));
  glCullFace(GL_BACK);
  mesh_->draw();
  glDisable(GL_CULL_FACE);
}

}  // namespace relievo::view
