#include "pipeline/pipeline.h"

#include <vector>

#include "mesh/curvature.h"
#include "pipeline/style_family.h"

namespace relievo {

std::string_view stage_name(Stage stage) {
  switch (stage) {
    case Stage::canvas:
      return "canvas";
    case Stage::form:
      return "form";
    case Stage::strokes:
      return "strokes";
    case Stage::meshes:
      return "meshes";
    case Stage::albedo:
      return "albedo";
    case Stage::compose:
      return "compose";
    case Stage::bake:
      return "bake";
  }
  return "?";
}

namespace {

void render_canvas_stage(const PipelineInput& input, StageTimer& timer, PipelineResult* result) {
  CanvasParams canvas_params = input.params.canvas;
  std::vector<glm::vec3> directions;
  if (input.params.strokes.shape.direction == DirectionSource::curvature) {
    timer.begin("curvature");
    directions = principal_directions(input.model);
    canvas_params.principal_directions = &directions;
  }
  timer.begin(std::string(stage_name(Stage::canvas)));
  result->canvas = render_canvas(input.model, canvas_params);
  timer.end();
  result->width = result->canvas.canvas.width;
  result->height = result->canvas.canvas.height;
  result->last = Stage::canvas;
}

// The form base of the canvas; with form mode none nothing is computed (the result stays empty).
void form_stage(const PipelineInput& input, const PipelineOptions& options, StageTimer& timer,
                PipelineResult* result) {
  result->form = FormResult{};
  if (input.params.form.mode != FormMode::none) {
    timer.begin(std::string(stage_name(Stage::form)));
    result->form = form_base(result->canvas.canvas, input.params.form);
    timer.end();
  }
  result->last = Stage::form;
  if (options.after_stage) options.after_stage(Stage::form, *result);
}

}  // namespace

void run_pipeline(const PipelineInput& input, const PipelineOptions& options, PipelineResult* result) {
  StageTimer own_timer;
  StageTimer& timer = options.timer ? *options.timer : own_timer;
  // The family is looked up first: a style no family renders fails before any work.
  const StyleFamily& family = style_family(input.params.style);
  render_canvas_stage(input, timer, result);
  if (options.after_stage) options.after_stage(Stage::canvas, *result);
  if (options.until != Stage::canvas) form_stage(input, options, timer, result);
  if (options.until != Stage::canvas && options.until != Stage::form)
    family.run(input, options, timer, result);
  timer.end();
  result->timings_ms = timer.stages();
}

PipelineResult run_pipeline(const Mesh& model, const PipelineParams& params, const PipelineOptions& options) {
  PipelineResult result;
  run_pipeline(PipelineInput{model, params}, options, &result);
  return result;
}

nlohmann::json pipeline_counts_json(const PipelineResult& r) {
  nlohmann::json skipped = nlohmann::json::object();
  for (const auto& [reason, count] : r.meshing.report.skipped) skipped[reason] = count;
  return {{"seeds", r.strokes.seeds.size()},
          {"strokes", r.strokes.strokes.size()},
          {"groups", r.strokes.groups.size()},
          {"meshed", r.meshing.report.meshed},
          {"meshes", r.meshing.report.meshes},
          {"skipped", skipped},
          {"skipped_total", r.meshing.report.skipped_total()},
          {"vertices", r.relief.report.vertices},
          {"triangles", r.relief.report.triangles},
          {"painted_pixels", r.maps.report.painted_pixels}};
}

}  // namespace relievo
