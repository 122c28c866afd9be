#include "app/stroke_options.h"

#include <vector>

#include "core/error.h"
#include "export/generate_params.h"

namespace relievo {

namespace {

std::vector<std::string> direction_names() {
  std::vector<std::string> names;
  for (const auto& [name, value] : direction_choices()) names.push_back(name);
  return names;
}

}  // namespace

void add_stroke_options(CLI::App* cmd, StrokeOptions* o) {
  cmd->add_option("MODEL", o->model, "Vertex-painted model (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  cmd->add_option("--seed", o->seed, "Seed of every random choice (a non-negative integer)")
      ->capture_default_str();
  add_camera_options(*cmd, o->camera);
  cmd->add_option("--r-min", o->r_min, "Poisson radius where red = 1 (dense), pixels")
      ->check(finite_range(0.5, 512))
      ->capture_default_str();
  cmd->add_option("--r-max", o->r_max,
                  "Poisson radius where red = 0 (sparse), pixels, in [--r-min, 64 --r-min]")
      ->check(finite_range(0.5, 512))
      ->capture_default_str();
  cmd->add_option("--k", o->k, "Candidates per active sample")
      ->check(finite_range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--direction", o->direction,
                  "Stroke direction: contour tangent, image gradient or curvature")
      ->check(CLI::IsMember(direction_names()))
      ->capture_default_str();
  cmd->add_option("--angle", o->angle, "Merge angle threshold, degrees")
      ->check(finite_range(0, 90))
      ->capture_default_str();
  cmd->add_option("--window", o->window, "Merge window length, pixels (sides in the golden ratio)")
      ->check(finite_range(0.5, 4096))
      ->capture_default_str();
}

void apply_stroke_options(const StrokeOptions& o, PipelineParams* params) {
  if (o.r_max < o.r_min) throw UsageError("--r-max must be at least --r-min");
  if (o.r_max > 64.0f * o.r_min) throw UsageError("--r-max must be at most 64 times --r-min");
  params->seed = o.seed;
  o.camera.apply(params->canvas);
  StrokeParams& s = params->strokes;
  s.sampler.r_min = o.r_min;
  s.sampler.r_max = o.r_max;
  s.sampler.k = o.k;
  for (const auto& [name, value] : direction_choices())
    if (name == o.direction) s.shape.direction = value;
  s.merge.angle_threshold = o.angle;
  s.merge.window_length = o.window;
}

nlohmann::json stroke_options_json(const StrokeOptions& o) {
  return {{"seed", o.seed},
          {"size", o.camera.size},
          {"yaw", o.camera.yaw},
          {"pitch", o.camera.pitch},
          {"r_min", o.r_min},
          {"r_max", o.r_max},
          {"k", o.k},
          {"direction", o.direction},
          {"angle_threshold_degrees", o.angle},
          {"window_length", o.window}};
}

LoadedMesh load_command_model(const std::string& path, const Verbosity& verbosity, StageTimer& timer) {
  timer.begin("load");
  LoadedMesh loaded = load_mesh_warning(path, verbosity);
  timer.end();
  return loaded;
}

PipelineResult run_command_pipeline(const std::string& path, const Mesh& model, const PipelineParams& params,
                                    Stage until, StageTimer& timer) {
  try {
    return run_pipeline(model, params, {.until = until, .timer = &timer});
  } catch (const InputError& e) {
    throw InputError(path, e.what());
  }
}

}  // namespace relievo
