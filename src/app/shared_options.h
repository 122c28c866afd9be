// The option groups the commands share, parsed and range-checked by CLI11 before any work starts: the
// output folder, the canvas camera (size, yaw, pitch), a light vector, the style (its choices from the
// style-family table). A value outside its documented range is a usage error (exit 1) with one line
// naming the option and the range.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "canvas/render_canvas.h"
#include "form/form_base.h"
#include "relief/style.h"
#include "vector/plotter.h"

namespace relievo {

/// Accepts a finite number in [lo, hi] (CLI::Range lets NaN through); for a list option, each item.
CLI::Validator finite_range(double lo, double hi);

/// Adds -o,--output FOLDER (never empty).
CLI::Option* add_output_option(CLI::App& command, std::string& folder, bool required);

/// The canvas camera options: --size N (pixels, [16, 8192]), --yaw D ([-3600, 3600] degrees about the
/// model's +y axis), --pitch D ([-89, 89] degrees of elevation). Their defaults are CanvasParams'.
struct CameraOptions {
  int size = CanvasParams{}.width;
  float yaw = FramingParams{}.yaw_degrees;
  float pitch = FramingParams{}.pitch_degrees;
  CLI::Option* size_option = nullptr;  ///< null when the command has no --size
  CLI::Option* yaw_option = nullptr;
  CLI::Option* pitch_option = nullptr;

  /// Writes the options given on the command line into `canvas` (the others keep its values).
  void apply(CanvasParams& canvas) const;
};

/// Adds --yaw and --pitch, and --size unless `with_size` is false (a command whose --size means another
/// thing).
void add_camera_options(CLI::App& command, CameraOptions& camera, bool with_size = true);

/// Adds a light option `name` taking `min_values` to 3 comma-separated finite numbers in [lo, hi].
CLI::Option* add_light_option(CLI::App& command, const std::string& name, std::vector<float>& light,
                              const std::string& help, double lo, double hi, size_t min_values = 3);

/// Adds a repeatable light option `name`: each occurrence one token x,y,z of finite numbers in [lo, hi],
/// collected in order into `lights`.
CLI::Option* add_lights_option(CLI::App& command, const std::string& name,
                               std::vector<std::vector<float>>& lights, const std::string& help, double lo,
                               double hi);

/// The form-base options: --form none|depth, --form-depth F (relief units: canvas widths, kFormDepthRange),
/// --form-compression A (α, kFormCompressionRange), --form-balance B ([0, 1]). Those not given keep the
/// style preset's values.
struct FormOptions {
  std::string mode;
  float depth = 0.0f;
  float compression = 0.0f;
  float balance = 0.0f;
  CLI::Option* mode_option = nullptr;
  CLI::Option* depth_option = nullptr;
  CLI::Option* compression_option = nullptr;
  CLI::Option* balance_option = nullptr;

  /// Writes the options given on the command line into `form`.
  void apply(FormParams& form) const;
};

/// Adds --form, --form-depth, --form-compression and --form-balance (in an option group "Form").
void add_form_options(CLI::App& command, FormOptions& form);

/// The appearance options: --albedo auto|texture|vertex|base (where the canvas colours come from) and
/// --base-color r,g,b (linear, [0, 1]: the colour where no material gives one).
struct AlbedoOptions {
  std::string source;
  std::vector<float> base_color;
  CLI::Option* source_option = nullptr;
  CLI::Option* base_color_option = nullptr;

  /// Writes the options given on the command line into `canvas`.
  void apply(CanvasParams& canvas) const;
};

/// Adds --albedo and --base-color; `what` names what takes the colours ("the painting", "the canvas").
void add_albedo_options(CLI::App& command, AlbedoOptions& albedo, const std::string& what);

/// Adds --style NAME (or another option name), one of the registered styles (style_family.h).
CLI::Option* add_style_option(CLI::App& command, std::string& style, const std::string& help,
                              const std::string& name = "--style");

/// report.json's "plotter" of a line command: the pen, the paths and the pen-down / pen-up travel before
/// and after ordering, in mm; null without a plotter output (pen_mm 0).
nlohmann::json plotter_report_json(const PenPlan& plan, float pen_mm, float mm_per_px);

}  // namespace relievo
