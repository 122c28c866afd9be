// relievo generate MODEL [-o DIR] [--style NAME] [--size N] [--seed N] [--config FILE] [--yaw D --pitch D]
//   [--light x,y,z] [--albedo auto|texture|vertex|base] [--base-color r,g,b] [--turntable N] [--split-groups]
//   [--maps] [--form none|depth] [--form-depth F] [--form-compression A] [--solid [--width-mm W]]
//   [--palette CHART] [--mood POLE:AMOUNT]... [--palette-blend B] [--quiet]
// The main job: the whole pipeline into one folder (see export/generate.h for the files and report.json).
// Parameters come from the style's built-in preset, then the --config file, then the flags given. Every
// flag is range-checked as it is parsed (exit 1); the config's fields when it is read (exit 2).
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/shared_options.h"
#include "core/error.h"
#include "core/report.h"
#include "export/generate.h"
#include "palette/apply_palette.h"
#include "palette/builtin_charts.h"
#include "relief/style.h"

namespace relievo {
namespace {

struct GenerateCommandOptions {
  std::string model;
  std::string output = "out";
  std::string style;
  std::string config;
  CameraOptions camera;
  FormOptions form;
  uint64_t seed = 0;
  std::vector<float> light;
  AlbedoOptions albedo;
  int turntable = 0;
  bool split_groups = false, maps = false, solid = false;
  float width_mm = 0.0f;
  std::string palette;
  std::vector<std::string> moods;
  float palette_blend = 0.0f;
  CommonOptions common;
};

struct Flags {
  CLI::Option *style, *seed, *config, *light, *turntable, *width_mm, *palette, *mood, *palette_blend;
};

// --palette, --mood and --palette-blend over the config's "palette"; --mood names axes, and those it does
// not name keep the config's amounts.
void apply_palette_options(const GenerateCommandOptions& o, const Flags& f, PaletteParams* palette) {
  if (f.palette->count() && o.palette != palette->chart) {
    palette->chart = o.palette;
    palette->colors = {};
  }
  if (f.mood->count()) {
    const Mood given = parse_moods(o.moods);
    for (const std::string& value : o.moods) {
      const std::string pole = value.substr(0, value.find(':'));
      if (pole == "energetic" || pole == "depressed") palette->mood.energetic = given.energetic;
      if (pole == "warm" || pole == "cool") palette->mood.warm = given.warm;
      if (pole == "soft" || pole == "hard") palette->mood.soft = given.soft;
    }
  }
  if (f.palette_blend->count()) palette->blend = o.palette_blend;
  // Read the chart now: a missing or malformed one exits 2 before the model is loaded.
  resolve_palette(palette);
}

GenerateParams resolve_params(const GenerateCommandOptions& o, const Flags& f) {
  nlohmann::json config;
  if (f.config->count()) config = read_json(o.config);
  Style style = Style::oil;
  if (f.style->count()) {
    style = parse_style(o.style);
  } else {
    config_style(config, o.config, &style);
  }
  GenerateParams params = style_preset(style);
  if (f.config->count()) apply_params_json(config, o.config, &params);
  o.camera.apply(params.canvas);
  o.form.apply(params.form);
  if (f.seed->count()) params.seed = o.seed;
  if (f.light->count()) params.light_offset = {o.light[0], o.light[1], o.light[2]};
  o.albedo.apply(params.canvas);
  if (f.turntable->count()) params.turntable = o.turntable;
  if (o.split_groups) params.relief_glb.split_groups = true;
  if (o.maps) params.maps = true;
  if (o.solid) params.solid = true;
  if (f.width_mm->count()) params.solid_params.width_mm = o.width_mm;
  apply_palette_options(o, f, &params.palette);
  return params;
}

void add_look_options(CLI::App* cmd, GenerateCommandOptions& o, Flags& f) {
  f.light = add_light_option(*cmd, "--light", o.light,
                             "Preview light x,y,z from the canvas centre, in canvas widths (z above it)",
                             -100, 100);
  add_albedo_options(*cmd, o.albedo, "the painting");
  f.turntable = cmd->add_option("--turntable", o.turntable,
                                "Also write N previews preview_000.png... with the light circling")
                    ->check(finite_range(0, 3600));
}

void add_palette_options(CLI::App* cmd, GenerateCommandOptions& o, Flags& f) {
  f.palette = cmd->add_option("--palette", o.palette,
                              "Colour chart the stroke colours are mapped onto (nearest by CIEDE2000): a "
                              "built-in keyword (`relievo palette --list`) or a chart JSON file");
  f.mood = cmd->add_option(
                  "--mood", o.moods,
                  "Shift the chart (or, without one, the colours) toward a mood, POLE:AMOUNT with POLE "
                  "energetic|depressed|warm|cool|soft|hard and AMOUNT in [-1, 1]; repeatable, once per axis")
               ->expected(1)
               ->allow_extra_args(false)
               ->take_all();
  f.palette_blend =
      cmd->add_option("--palette-blend", o.palette_blend,
                      "Share of the sampled colour kept in each stroke, [0, 1] (default 0: chart "
                      "colours only)")
          ->check(finite_range(kPaletteBlendRange[0], kPaletteBlendRange[1]));
}

void add_export_options(CLI::App* cmd, GenerateCommandOptions& o, Flags& f) {
  cmd->add_flag("--split-groups", o.split_groups, "relief.glb: one node per stroke group");
  cmd->add_flag("--maps", o.maps, "relief.glb: add a plane carrying the baked maps as textures");
  CLI::Option* solid = cmd->add_flag("--solid", o.solid,
                                     "Also write relief_solid.glb: a closed, watertight solid for printing");
  f.width_mm = cmd->add_option("--width-mm", o.width_mm, "Physical width of the solid, mm (default 150)")
                   ->check(finite_range(1, 10000))
                   ->needs(solid);
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto options = std::make_shared<GenerateCommandOptions>();
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand("generate",
                                     "Run the whole pipeline: relief meshes, relief maps, relit previews, "
                                     "outline and planar-stroke renders, glTF files and report.json");
  cmd->add_option("MODEL", options->model, "Vertex-painted model (OBJ, PLY, OFF, STL, glTF/GLB)")->required();
  add_output_option(*cmd, options->output, false)->capture_default_str();
  flags->style = add_style_option(*cmd, options->style, "Style preset");
  add_camera_options(*cmd, options->camera);
  add_form_options(*cmd, options->form);
  flags->seed = cmd->add_option("--seed", options->seed, "Seed of every random choice (default 1)");
  flags->config = cmd->add_option("--config", options->config,
                                  "JSON file overriding preset parameters (layout: `relievo styles`; "
                                  "ranges: `relievo styles --ranges`)");
  add_look_options(cmd, *options, *flags);
  add_export_options(cmd, *options, *flags);
  add_palette_options(cmd, *options, *flags);
  add_common_options(cmd, &options->common);

  cmd->callback([options, flags] {
    const GenerateParams params = resolve_params(*options, *flags);
    relievo::GenerateOptions run;
    run.quiet = options->common.quiet;
    const GenerateResult result = generate(options->model, options->output, params, run);
    for (const std::filesystem::path& file : result.files)
      announce(options->common, "wrote " + file.string());
  });
}

}  // namespace relievo
