#include "pipeline/painting.h"

#include <algorithm>
#include <string>
#include <utility>

#include "form/form_balance.h"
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

// The canvas layers a relief on a form base is judged against, kept past the canvas's release.
struct FormLayers {
  Image<float> depth;
  Image<int32_t> object_id;
};

// The baked heights (decoded, nearest texel) at the canvas's pixel centres against the canvas nearness.
Agreement relief_agreement(const ReliefMaps& maps, const FormLayers& layers, float step_threshold) {
  Image<float> height(layers.depth.width, layers.depth.height);
  const float to_map = float(maps.height.width) / float(layers.depth.width);
  for (int j = 0; j < height.height; ++j)
    for (int i = 0; i < height.width; ++i) {
      const int x = std::min(int((float(i) + 0.5f) * to_map), maps.height.width - 1);
      const int y = std::min(int((float(j) + 0.5f) * to_map), maps.height.height - 1);
      height(i, j) = maps.height_at(x, y);
    }
  AgreementParams params;
  params.step_threshold = step_threshold;
  return form_agreement(height, layers.depth, layers.object_id, params);
}

// Evens out the strokes' low-frequency thickness on the form base (form_balance.h), keeping its depth.
FormBalanceReport balance_on_form(const std::vector<StrokeMesh>& meshes, const Image<int32_t>& object_id,
                                  const FormParams& form, Image<float>* base) {
  Image<uint8_t> covered(object_id.width, object_id.height);
  for (size_t k = 0; k < covered.pixels.size(); ++k) covered.pixels[k] = object_id.pixels[k] >= 0;
  FormBalanceParams params;
  params.amount = form.balance;
  params.radius = form.balance_radius;
  params.depth = form.depth;
  return balance_form(meshes, covered, params, base);
}

}  // namespace

void run_painting(const PipelineInput& input, const PipelineOptions& options, StageTimer& timer,
                  PipelineResult* result) {
  const PipelineParams& params = input.params;
  begin(Stage::strokes, timer);
  result->strokes = options.stroke_source ? options.stroke_source(result->canvas.canvas)
                                          : make_strokes(result->canvas.canvas, params.strokes, params.seed);
  result->palette = apply_palette(params.palette, &result->strokes);
  if (options.release_sampler_scratch) release_sampler_scratch();
  const bool more = finish_stage(Stage::strokes, options, timer, result);
  const bool on_form = !result->form.height.empty();
  FormLayers layers;
  // The G-buffer is needed only to make the strokes (and the depth to judge a form by): free the rest
  // before the memory-hungry stages.
  if (more && on_form) {
    layers.depth = options.keep_canvas ? result->canvas.canvas.depth : std::move(result->canvas.canvas.depth);
    layers.object_id =
        options.keep_canvas ? result->canvas.canvas.object_id : std::move(result->canvas.canvas.object_id);
  }
  if (more && !options.keep_canvas) result->canvas.canvas = Canvas{};
  if (!more) return;

  begin(Stage::meshes, timer);
  result->meshing = build_stroke_meshes(result->strokes.strokes, result->strokes.groups, result->width,
                                        result->height, params.relief, params.style);
  if (on_form && params.form.balance > 0.0f) {
    timer.begin("form_balance");
    result->form_balance = balance_on_form(result->meshing.meshes, layers.object_id, params.form,
                                           &result->form.height);
  }
  if (!finish_stage(Stage::meshes, options, timer, result)) return;

  begin(Stage::albedo, timer);
  for (StrokeMesh& mesh : result->meshing.meshes)
    for (glm::vec3& c : mesh.colors) c = styled_albedo(params.material, c);
  if (!finish_stage(Stage::albedo, options, timer, result)) return;

  begin(Stage::compose, timer);
  result->relief = compose(std::move(result->meshing.meshes), {result->width, result->height}, params.compose,
                           on_form ? &result->form.height : nullptr);
  if (!finish_stage(Stage::compose, options, timer, result)) return;

  begin(Stage::bake, timer);
  result->maps = bake(result->relief, params.bake);
  if (on_form) {
    timer.begin("agreement");
    result->agreement = relief_agreement(result->maps, layers, params.form.step_threshold);
  }
  finish_stage(Stage::bake, options, timer, result);
}

}  // namespace relievo
