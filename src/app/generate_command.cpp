// relievo generate MODEL [-o DIR] [--style oil|clay|bronze|stone] [--size N] [--seed N] [--config FILE]
//   [--yaw D --pitch D] [--light x,y,z] [--albedo auto|texture|vertex|base] [--base-color r,g,b] [--turntable N] [--split-groups] [--maps] [--solid [--width-mm W]]
//   [--quiet]
// The main job: the whole pipeline into one folder (see export/generate.h for the files and report.json).
// Parameters come from the style's built-in preset, then the --config file, then the flags given.
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "core/report.h"
#include "export/generate.h"
#include "relief/style.h"

namespace relievo {
namespace {

struct GenerateCommandOptions {
  std::string model;
  std::string output = "out";
  std::string style;
  std::string config;
  int size = 0;
  uint64_t seed = 0;
  float yaw = 0.0f, pitch = 0.0f;
  std::vector<float> light;
  std::string albedo;
  std::vector<float> base_color;
  int turntable = 0;
  bool split_groups = false, maps = false, solid = false;
  float width_mm = 0.0f;
  CommonOptions common;
};

struct Flags {
  CLI::Option *style, *size, *seed, *config, *yaw, *pitch, *light, *albedo, *base_color, *turntable, *width_mm;
};

AlbedoSource parse_albedo_source(const std::string& name) {
  if (name == "texture") return AlbedoSource::texture;
  if (name == "vertex") return AlbedoSource::vertex;
  if (name == "base") return AlbedoSource::base;
  return AlbedoSource::automatic;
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
  if (f.size->count()) params.canvas.width = o.size;
  if (f.seed->count()) params.seed = o.seed;
  if (f.yaw->count()) params.canvas.framing.yaw_degrees = o.yaw;
  if (f.pitch->count()) params.canvas.framing.pitch_degrees = o.pitch;
  if (f.light->count()) params.light_offset = {o.light[0], o.light[1], o.light[2]};
  if (f.albedo->count()) params.canvas.albedo_source = parse_albedo_source(o.albedo);
  if (f.base_color->count()) params.canvas.base_color = {o.base_color[0], o.base_color[1], o.base_color[2]};
  if (f.turntable->count()) params.turntable = o.turntable;
  if (o.split_groups) params.relief_glb.split_groups = true;
  if (o.maps) params.maps = true;
  if (o.solid) params.solid = true;
  if (f.width_mm->count()) params.solid_params.width_mm = o.width_mm;
  return params;
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto options = std::make_shared<GenerateCommandOptions>();
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand("generate",
                                     "Run the whole pipeline: relief meshes, relief maps, relit previews, "
                                     "outline and planar-stroke renders, glTF files and report.json");
  cmd->add_option("MODEL", options->model, "Vertex-painted model (OBJ, PLY, OFF, STL, glTF/GLB)")->required();
  cmd->add_option("-o,--output", options->output, "Output folder (created when missing)")
      ->capture_default_str();
  flags->style = cmd->add_option("--style", options->style, "oil (impasto), clay, bronze or stone (relief)")
                     ->check(CLI::IsMember({"oil", "clay", "bronze", "stone"}));
  flags->size = cmd->add_option("--size", options->size, "Canvas width in pixels (default 1024)")
                    ->check(CLI::Range(16, 8192));
  flags->seed = cmd->add_option("--seed", options->seed, "Seed of every random choice (default 1)");
  flags->config = cmd->add_option("--config", options->config,
                                  "JSON file overriding preset parameters "
                                  "(see `relievo styles`)");
  flags->yaw = cmd->add_option("--yaw", options->yaw, "Camera yaw about the model's +y axis, degrees");
  flags->pitch = cmd->add_option("--pitch", options->pitch, "Camera elevation, degrees, in (-90, 90)");
  flags->light = cmd->add_option("--light", options->light,
                                 "Preview light x,y,z from the canvas centre, in canvas widths (z above it)")
                     ->expected(3)
                     ->delimiter(',');
  flags->albedo = cmd->add_option("--albedo", options->albedo,
                                  "Colours of the painting: auto (default: the base-colour texture, else the "
                                  "material's colour, else --base-color), texture (the texture, else "
                                  "--base-color), vertex (the vertex colours) or base (--base-color only)")
                      ->check(CLI::IsMember({"auto", "texture", "vertex", "base"}));
  flags->base_color = cmd->add_option("--base-color", options->base_color,
                                      "Linear RGB colour r,g,b in [0, 1] where no material gives one")
                          ->expected(3)
                          ->delimiter(',')
                          ->check(CLI::Range(0.0f, 1.0f));
  flags->turntable = cmd->add_option("--turntable", options->turntable,
                                     "Also write N previews preview_000.png... with the light circling")
                         ->check(CLI::Range(0, 3600));
  cmd->add_flag("--split-groups", options->split_groups, "relief.glb: one node per stroke group");
  cmd->add_flag("--maps", options->maps, "relief.glb: add a plane carrying the baked maps as textures");
  CLI::Option* solid = cmd->add_flag("--solid", options->solid,
                                     "Also write relief_solid.glb: a closed, watertight solid for printing");
  flags->width_mm =
      cmd->add_option("--width-mm", options->width_mm, "Physical width of the solid, mm (default 150)")
          ->check(CLI::PositiveNumber)
          ->needs(solid);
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
