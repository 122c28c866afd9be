#include "view/pipeline.h"

#include "compose/bake.h"
#include "compose/compose.h"
#include "mesh/curvature.h"
#include "relief/build_meshes.h"
#include "render/preview.h"
#include "strokes/make_strokes.h"

namespace relievo::view {

GenerateParams interactive_settings(Style style) {
  GenerateParams settings = style_preset(style);
  settings.canvas.width = 512;
  settings.canvas.height = 0;
  resolve_lengths(&settings);  // the panel then edits the stage sizes in pixels
  return settings;
}

Scene regenerate(const Mesh& model, const GenerateParams& settings, JobProgress& progress) {
  GenerateParams params = settings;
  params.relief.style = params.style;
  params.strokes.seed = params.seed;

  std::vector<glm::vec3> directions;
  if (params.strokes.shape.direction == DirectionSource::curvature) {
    progress.stage("curvature", 0.02f);
    directions = principal_directions(model);
    params.canvas.principal_directions = &directions;
  }
  progress.stage("canvas", 0.05f);
  const CanvasResult canvas = render_canvas(model, params.canvas);
  const int width = canvas.canvas.width, height = canvas.canvas.height;

  progress.stage("strokes", 0.2f);
  StrokeSet strokes = make_strokes(canvas.canvas, params.strokes);

  progress.stage("meshes", 0.35f);
  MeshingResult meshing = build_stroke_meshes(strokes.strokes, strokes.groups, width, height, params.relief);
  for (StrokeMesh& mesh : meshing.meshes)
    for (glm::vec3& c : mesh.colors) c = styled_albedo(params.material, c);

  progress.stage("compose", 0.75f);
  Relief relief = compose(meshing.meshes, {width, height}, params.compose);

  progress.stage("bake", 0.9f);
  const ReliefMaps maps = bake(relief, params.bake);

  Scene scene;
  scene.relief = relief_images(maps);
  scene.stroke_meshes = std::move(relief.meshes);
  scene.strokes = std::move(strokes.strokes);
  scene.canvas_size = {width, height};
  scene.canvas_color = params.compose.canvas_color;
  scene.light = light_from_offset(params.light_offset, maps.aspect);
  scene.style = std::string(style_name(params.style));
  progress.stage("done", 1.0f);
  return scene;
}

}  // namespace relievo::view
