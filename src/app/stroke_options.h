// The options `relievo strokes` and `relievo meshes` share (model, seed, camera, sampler, direction,
// merge) and the common front of the commands that run the pipeline: load the model, run the stages.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "app/shared_options.h"
#include "core/progress.h"
#include "mesh/load.h"
#include "pipeline/pipeline.h"
#include "pipeline/stage_timer.h"
#include "strokes/make_strokes.h"

namespace relievo {

struct StrokeOptions {
  std::string model;
  uint64_t seed = 1;
  CameraOptions camera;
  float r_min = SamplerParams{}.r_min;  ///< pixels, where red = 1
  float r_max = SamplerParams{}.r_max;  ///< pixels, where red = 0
  int k = SamplerParams{}.k;
  std::string direction = "contour";            ///< a name of direction_choices()
  float angle = MergeParams{}.angle_threshold;  ///< degrees
  float window = MergeParams{}.window_length;   ///< pixels
};

/// Adds MODEL, --seed, --size, --yaw, --pitch, --r-min, --r-max, --k, --direction, --angle and --window.
void add_stroke_options(CLI::App* command, StrokeOptions* options);

/// Writes the options into the pipeline's parameters (seed, canvas camera, sampler, direction, merge).
/// @throws UsageError when --r-max is below --r-min or above 64 times it.
void apply_stroke_options(const StrokeOptions& options, PipelineParams* params);

/// The options as the "parameters" object of report.json.
nlohmann::json stroke_options_json(const StrokeOptions& options);

/// Loads a command's model (stage "load" of `timer`), warning when it has no colours and about what
/// loading repaired. @throws InputError for a bad model.
LoadedMesh load_command_model(const std::string& path, const Verbosity& verbosity, StageTimer& timer);

/// run_pipeline up to `until`, with an empty view reported against the model's path.
/// @throws InputError naming the model when it covers no canvas pixel; the stages' errors.
PipelineResult run_command_pipeline(const std::string& path, const Mesh& model, const PipelineParams& params,
                                    Stage until, StageTimer& timer);

}  // namespace relievo
