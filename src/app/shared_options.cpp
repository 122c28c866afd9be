#include "app/shared_options.h"

#include <cmath>
#include <cstdio>

#include "export/generate_params.h"
#include "pipeline/style_family.h"

namespace relievo {

namespace {

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

CLI::Validator finite_range(double lo, double hi) {
  std::string range = "[";
  range += number_text(lo);
  range += ", ";
  range += number_text(hi);
  range += "]";
  return CLI::Validator(
      [lo, hi, range](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v) || !std::isfinite(v))
          return "'" + input + "' is not a finite number (range " + range + ")";
        if (v < lo || v > hi) return input + " is outside " + range;
        return {};
      },
      "in " + range);
}

CLI::Option* add_output_option(CLI::App& command, std::string& folder, bool required) {
  CLI::Option* option = command.add_option("-o,--output", folder, "Output folder (created when missing)")
                            ->check(CLI::Validator(
                                [](std::string& input) {
                                  return input.empty() ? std::string("the folder must not be empty") : "";
                                },
                                "FOLDER"));
  if (required) option->required();
  return option;
}

void CameraOptions::apply(CanvasParams& canvas) const {
  if (size_option && size_option->count()) canvas.width = size;
  if (yaw_option && yaw_option->count()) canvas.framing.yaw_degrees = yaw;
  if (pitch_option && pitch_option->count()) canvas.framing.pitch_degrees = pitch;
}

void add_camera_options(CLI::App& command, CameraOptions& camera, bool with_size) {
  if (with_size)
    camera.size_option = command.add_option("--size", camera.size, "Canvas width (and height) in pixels")
                             ->check(finite_range(16, 8192))
                             ->capture_default_str();
  camera.yaw_option =
      command.add_option("--yaw", camera.yaw, "Camera rotation about the model's +y axis, degrees")
          ->check(finite_range(-3600, 3600))
          ->capture_default_str();
  camera.pitch_option = command.add_option("--pitch", camera.pitch, "Camera elevation, degrees")
                            ->check(finite_range(-89, 89))
                            ->capture_default_str();
}

namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  for (size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    items.push_back(text.substr(start, comma - start));
  items.push_back(text.substr(start));
  return items;
}

// Accepts one token "x,y[,z]" of min_values to 3 finite numbers in [lo, hi].
CLI::Validator light_validator(double lo, double hi, size_t min_values) {
  const CLI::Validator number = finite_range(lo, hi);
  const std::string counts = min_values == 3 ? "x,y,z" : "x,y or x,y,z";
  return CLI::Validator(
      [number, counts, min_values](std::string& input) -> std::string {
        const std::vector<std::string> items = split_commas(input);
        if (items.size() < min_values || items.size() > 3) return "'" + input + "' is not " + counts;
        for (std::string item : items)
          if (const std::string why = number(item); !why.empty()) return why;
        return {};
      },
      counts + " " + number.get_description());
}

}  // namespace

CLI::Option* add_light_option(CLI::App& command, const std::string& name, std::vector<float>& light,
                              const std::string& help, double lo, double hi, size_t min_values) {
  // One token "x,y[,z]": a list option would take a following positional argument as its next value.
  return command
      .add_option_function<std::string>(
          name,
          [&light](const std::string& text) {
            light.clear();
            for (const std::string& item : split_commas(text)) light.push_back(std::stof(item));
          },
          help)
      ->check(light_validator(lo, hi, min_values));
}

CLI::Option* add_lights_option(CLI::App& command, const std::string& name,
                               std::vector<std::vector<float>>& lights, const std::string& help, double lo,
                               double hi) {
  return command
      .add_option_function<std::vector<std::string>>(
          name,
          [&lights](const std::vector<std::string>& texts) {
            lights.clear();
            for (const std::string& text : texts) {
              std::vector<float>& light = lights.emplace_back();
              for (const std::string& item : split_commas(text)) light.push_back(std::stof(item));
            }
          },
          help)
      ->check(light_validator(lo, hi, 3))
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void FormOptions::apply(FormParams& form) const {
  if (mode_option && mode_option->count())
    for (const auto& [name, value] : form_mode_choices())
      if (name == mode) form.mode = value;
  if (depth_option && depth_option->count()) form.depth = depth;
  if (compression_option && compression_option->count()) form.compression = compression;
  if (balance_option && balance_option->count()) form.balance = balance;
}

void add_form_options(CLI::App& command, FormOptions& form) {
  std::vector<std::string> modes;
  for (const auto& [name, value] : form_mode_choices()) modes.push_back(name);
  CLI::Option_group* group = command.add_option_group("Form", "The bas-relief base under the strokes");
  form.mode_option = group
                         ->add_option("--form", form.mode,
                                      "Form base: none (strokes on a flat plaque) or depth (a bas-relief of "
                                      "the model from the canvas depth; default for clay, bronze, stone)")
                         ->check(CLI::IsMember(modes));
  form.depth_option = group
                          ->add_option("--form-depth", form.depth,
                                       "Height of the form's highest point, canvas widths (clay 0.12, "
                                       "bronze 0.11, stone 0.10)")
                          ->check(finite_range(kFormDepthRange[0], kFormDepthRange[1]));
  form.compression_option =
      group
          ->add_option("--form-compression", form.compression,
                       "Gradient compression alpha of the form: larger flattens steep parts more, 0 = none "
                       "(default 1)")
          ->check(finite_range(kFormCompressionRange[0], kFormCompressionRange[1]));
  form.balance_option =
      group
          ->add_option("--form-balance", form.balance,
                       "Share of the strokes' low-frequency thickness the base evens out, so thick and thin "
                       "paint both follow the form: 0 = off, 1 = all (default 1)")
          ->check(finite_range(0.0, 1.0));
}

void AlbedoOptions::apply(CanvasParams& canvas) const {
  if (source_option && source_option->count())
    for (const auto& [name, value] : albedo_choices())
      if (name == source) canvas.albedo_source = value;
  if (base_color_option && base_color_option->count())
    canvas.base_color = {base_color[0], base_color[1], base_color[2]};
}

void add_albedo_options(CLI::App& command, AlbedoOptions& albedo, const std::string& what) {
  std::vector<std::string> names;
  for (const auto& [name, value] : albedo_choices()) names.push_back(name);
  albedo.source_option =
      command
          .add_option("--albedo", albedo.source,
                      "Colours of " + what +
                          ": auto (default: the base-colour texture, else the material's colour, else "
                          "--base-color), texture (the texture, else --base-color), vertex (the vertex "
                          "colours) or base (--base-color only)")
          ->check(CLI::IsMember(names));
  albedo.base_color_option = command
                                 .add_option("--base-color", albedo.base_color,
                                             "Linear RGB colour r,g,b in [0, 1] where no material gives one")
                                 ->expected(3)
                                 ->delimiter(',')
                                 ->check(finite_range(0, 1));
}

CLI::Option* add_style_option(CLI::App& command, std::string& style, const std::string& help,
                              const std::string& name) {
  return command.add_option(name, style, help + ": " + style_list())->check(CLI::IsMember(style_names()));
}

nlohmann::json plotter_report_json(const PenPlan& plan, float pen_mm, float mm_per_px) {
  if (!(pen_mm > 0.0f)) return nullptr;
  return {{"pen_mm", pen_mm},
          {"paths", plan.paths.size()},
          {"pen_down_mm", plan.pen_down * mm_per_px},
          {"pen_up_mm_before", plan.pen_up_before * mm_per_px},
          {"pen_up_mm_after", plan.pen_up_after * mm_per_px}};
}

}  // namespace relievo
