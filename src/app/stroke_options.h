// The options `relievo strokes` and `relievo meshes` share (model, canvas size, sampler, direction, merge)
// and the common front of both jobs: load the model, render its canvas, make its strokes.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "canvas/render_canvas.h"
#include "core/progress.h"
#include "mesh/load.h"
#include "strokes/make_strokes.h"

namespace relievo {

struct StrokeOptions {
  std::string model;
  uint64_t seed = 1;
  int size = 1024;                      ///< canvas width and height, pixels
  float r_min = SamplerParams{}.r_min;  ///< pixels, where red = 1
  float r_max = SamplerParams{}.r_max;  ///< pixels, where red = 0
  int k = SamplerParams{}.k;
  std::string direction = "contour";            ///< contour | gradient | curvature
  float angle = MergeParams{}.angle_threshold;  ///< degrees
  float window = MergeParams{}.window_length;   ///< pixels
};

/// Adds MODEL, --seed, --size, --r-min, --r-max, --k, --direction, --angle and --window.
void add_stroke_options(CLI::App* command, StrokeOptions* options);

/// The stroke parameters the options select (defaults elsewhere).
StrokeParams stroke_params(const StrokeOptions& options);

/// The options as the "parameters" object of report.json.
nlohmann::json stroke_options_json(const StrokeOptions& options);

/// The model, its canvas and its strokes, with the time each took.
struct StrokedModel {
  LoadedMesh loaded;
  CanvasResult canvas;
  StrokeSet strokes;
  StrokeParams params;
  double load_ms = 0.0, canvas_ms = 0.0, strokes_ms = 0.0;
};

/// Loads the model (warning when it has no colours), renders its canvas and makes its strokes.
/// @throws UsageError for inconsistent radii; InputError naming the model for a bad model or empty view.
StrokedModel stroke_model(const StrokeOptions& options, const Verbosity& verbosity, Progress* progress);

}  // namespace relievo
