#include "view/pipeline.h"

#include <map>
#include <string>

#include "form/form_mesh.h"
#include "pipeline/pipeline.h"
#include "render/preview.h"

namespace relievo::view {

namespace {

// Where each stage starts on the progress bar (the meshes take most of the time).
float stage_fraction(const std::string& stage) {
  static const std::map<std::string, float> kFractions = {
      {"curvature", 0.02f}, {"canvas", 0.05f}, {"form", 0.12f},    {"strokes", 0.2f},
      {"meshes", 0.35f},    {"albedo", 0.72f}, {"compose", 0.75f}, {"bake", 0.9f}};
  const auto it = kFractions.find(stage);
  return it == kFractions.end() ? 0.0f : it->second;
}

// The form base as one more mesh in the canvas colour, a hair below the strokes standing on it (as the
// flat canvas plane of the mesh mode), so the mesh mode shows the bas-relief between the strokes.
StrokeMesh form_base_mesh(const Relief& relief, glm::vec3 color) {
  FormMesh form = form_mesh(relief.base, relief.aspect);
  StrokeMesh mesh;
  mesh.positions = std::move(form.positions);
  for (glm::vec3& p : mesh.positions) p.z -= 1e-4f;
  mesh.normals = std::move(form.normals);
  mesh.colors.assign(mesh.positions.size(), color);
  mesh.triangles = std::move(form.triangles);
  mesh.boundary.assign(mesh.positions.size(), 0);
  mesh.spine.assign(mesh.positions.size(), 0);
  return mesh;
}

}  // namespace

GenerateParams interactive_settings(Style style) {
  GenerateParams settings = style_preset(style);
  settings.canvas.width = 512;
  settings.canvas.height = 0;
  resolve_lengths(&settings);  // the panel then edits the stage sizes in pixels
  return settings;
}

Scene regenerate(const Mesh& model, const GenerateParams& settings, JobProgress& progress) {
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage, stage_fraction(stage)); });
  PipelineResult run = run_pipeline(model, settings, {.until = Stage::bake, .timer = &timer});
  Scene scene;
  scene.relief = relief_images(run.maps);
  scene.stroke_meshes = std::move(run.relief.meshes);
  if (!run.relief.base.empty())
    scene.stroke_meshes.push_back(form_base_mesh(run.relief, settings.compose.canvas_color));
  scene.strokes = std::move(run.strokes.strokes);
  scene.canvas_size = {run.width, run.height};
  scene.canvas_color = settings.compose.canvas_color;
  scene.light = light_from_offset(settings.light_offset, run.maps.aspect);
  scene.style = std::string(style_name(settings.style));
  progress.stage("done", 1.0f);
  return scene;
}

}  // namespace relievo::view
