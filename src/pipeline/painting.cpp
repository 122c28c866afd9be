#include "pipeline/painting.h"

#include <string>
#include <utility>

#include "render/material.h"
#include "strokes/poisson_sampler.h"

namespace relievo {

namespace {

// Ends stage `stage`: records it as the last one run and tells the caller. True when the run goes on.
bool finish_stage(Stage stage, const PipelineOptions& options, StageTimer& timer, PipelineResult* result) {
  timer.end();
  result->last = stage;
  if (options.after_stage) options.after_stage(stage, *result);
  return stage != options.until;
}

void begin(Stage stage, StageTimer& timer) {
  timer.begin(std::string(stage_name(stage)));
}

}  // namespace

void run_painting(const PipelineInput& input, const PipelineOptions& options, StageTimer& timer,
                  PipelineResult* result) {
  const PipelineParams& params = input.params;
  begin(Stage::strokes, timer);
  result->strokes = make_strokes(result->canvas.canvas, stroke_stage_params(params));
  if (options.release_sampler_scratch) release_sampler_scratch();
  const bool more = finish_stage(Stage::strokes, options, timer, result);
  // The G-buffer is needed only to make the strokes: free it before the memory-hungry stages.
  if (more && !options.keep_canvas) result->canvas.canvas = Canvas{};
  if (!more) return;

  begin(Stage::meshes, timer);
  result->meshing = build_stroke_meshes(result->strokes.strokes, result->strokes.groups, result->width,
                                        result->height, relief_stage_params(params));
  if (!finish_stage(Stage::meshes, options, timer, result)) return;

  begin(Stage::albedo, timer);
  for (StrokeMesh& mesh : result->meshing.meshes)
    for (glm::vec3& c : mesh.colors) c = styled_albedo(params.material, c);
  if (!finish_stage(Stage::albedo, options, timer, result)) return;

  begin(Stage::compose, timer);
  result->relief =
      compose(std::move(result->meshing.meshes), {result->width, result->height}, params.compose);
  if (!finish_stage(Stage::compose, options, timer, result)) return;

  begin(Stage::bake, timer);
  result->maps = bake(result->relief, params.bake);
  finish_stage(Stage::bake, options, timer, result);
}

}  // namespace relievo
