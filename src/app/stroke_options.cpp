#include "app/stroke_options.h"

#include <vector>

#include "core/error.h"
#include "core/report.h"
#include "mesh/curvature.h"

namespace relievo {

void add_stroke_options(CLI::App* cmd, StrokeOptions* o) {
  cmd->add_option("MODEL", o->model, "Vertex-painted model (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  cmd->add_option("--seed", o->seed, "Seed of every random choice")->capture_default_str();
  cmd->add_option("--size", o->size, "Canvas width and height, pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  cmd->add_option("--r-min", o->r_min, "Poisson radius where red = 1 (dense), pixels")
      ->check(CLI::Range(0.5f, 512.0f))
      ->capture_default_str();
  cmd->add_option("--r-max", o->r_max, "Poisson radius where red = 0 (sparse), pixels, >= --r-min")
      ->check(CLI::Range(0.5f, 512.0f))
      ->capture_default_str();
  cmd->add_option("--k", o->k, "Candidates per active sample")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--direction", o->direction,
                  "Stroke direction: contour tangent, image gradient or curvature")
      ->check(CLI::IsMember({"contour", "gradient", "curvature"}))
      ->capture_default_str();
  cmd->add_option("--angle", o->angle, "Merge angle threshold, degrees")
      ->check(CLI::Range(0.0f, 90.0f))
      ->capture_default_str();
  cmd->add_option("--window", o->window, "Merge window length, pixels (sides in the golden ratio)")
      ->check(CLI::Range(0.5f, 4096.0f))
      ->capture_default_str();
}

StrokeParams stroke_params(const StrokeOptions& o) {
  StrokeParams params;
  params.seed = o.seed;
  params.sampler.r_min = o.r_min;
  params.sampler.r_max = o.r_max;
  params.sampler.k = o.k;
  params.shape.direction = o.direction == "gradient"    ? DirectionSource::gradient
                           : o.direction == "curvature" ? DirectionSource::curvature
                                                        : DirectionSource::contour;
  params.merge.angle_threshold = o.angle;
  params.merge.window_length = o.window;
  return params;
}

nlohmann::json stroke_options_json(const StrokeOptions& o) {
  return {{"seed", o.seed},
          {"size", o.size},
          {"r_min", o.r_min},
          {"r_max", o.r_max},
          {"k", o.k},
          {"direction", o.direction},
          {"angle_threshold_degrees", o.angle},
          {"window_length", o.window}};
}

StrokedModel stroke_model(const StrokeOptions& o, const Verbosity& verbosity, Progress* progress) {
  if (o.r_max < o.r_min) throw UsageError("--r-max must be at least --r-min");
  if (o.r_max > 64.0f * o.r_min) throw UsageError("--r-max must be at most 64 times --r-min");
  StrokedModel result;
  Stopwatch clock;

  progress->stage("load");
  result.loaded = load_mesh(o.model);
  if (!result.loaded.report.had_colors) warn(verbosity, missing_colors_warning(o.model));
  for (const std::string& warning : result.loaded.report.warnings) warn(verbosity, o.model + ": " + warning);
  result.load_ms = clock.lap_ms();

  result.params = stroke_params(o);
  CanvasParams canvas_params;
  canvas_params.width = o.size;
  std::vector<glm::vec3> directions;
  if (result.params.shape.direction == DirectionSource::curvature) {
    progress->stage("curvature");
    directions = principal_directions(result.loaded.mesh);
    canvas_params.principal_directions = &directions;
  }
  progress->stage("rasterize");
  try {
    result.canvas = render_canvas(result.loaded.mesh, canvas_params);
  } catch (const InputError& e) {
    throw InputError(o.model, e.what());
  }
  result.canvas_ms = clock.lap_ms();

  progress->stage("strokes");
  result.strokes = make_strokes(result.canvas.canvas, result.params);
  result.strokes_ms = clock.lap_ms();
  return result;
}

}  // namespace relievo
