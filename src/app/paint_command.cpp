// relievo paint MODEL --rules RULES.json -o OUT.(ply|glb|obj) [--smooth N] [--quiet]: paints a model's vertex
// colours (the red channel: detail / outline weight) by the rules of a JSON file and writes the result.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "core/progress.h"
#include "mesh/load.h"
#include "mesh/paint.h"
#include "mesh/save.h"

namespace relievo {

namespace {

struct PaintOptions {
  std::string model;
  std::string rules;
  std::string output;
  int smooth = 0;
  bool smooth_given = false;
  CommonOptions common;
};

void run_paint(const PaintOptions& options) {
  std::string extension = std::filesystem::path(options.output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension != ".ply" && extension != ".glb" && extension != ".obj")
    throw UsageError("-o " + options.output + ": the output must be a .ply, .glb or .obj file");

  const Verbosity verbosity{options.common.quiet};
  Progress progress("paint", progress_wanted(options.common.quiet));
  progress.stage("rules");
  PaintRules rules = read_paint_rules(options.rules);
  if (options.smooth_given) rules.smooth = options.smooth;

  progress.stage("load");
  const LoadedMesh loaded = load_mesh(options.model);
  if (!loaded.report.had_colors && !rules.base) warn(verbosity, missing_colors_warning(options.model));
  for (const std::string& warning : loaded.report.warnings) warn(verbosity, options.model + ": " + warning);

  progress.stage("paint");
  const PaintResult painted = paint_mesh(loaded.mesh, rules);
  progress.stage("write");
  save_mesh(options.output, painted.mesh);
  progress.finish();

  const PaintReport& r = painted.report;
  char summary[160];
  std::snprintf(summary, sizeof(summary),
                " (%zu vertices, %zu rules, %d smoothing passes; red %.2f to %.2f, mean %.2f)",
                painted.mesh.vertex_count(), r.rules_applied, r.smoothing_passes, double(r.red_min),
                double(r.red_max), double(r.red_mean));
  announce(options.common, "wrote " + options.output + summary);
}

}  // namespace

void add_paint_command(CLI::App& app) {
  auto options = std::make_shared<PaintOptions>();
  CLI::App* cmd =
      app.add_subcommand("paint",
                         "Paint a model's vertex colours (red = detail) by rules from a JSON file "
                         "and write it as PLY or GLB");
  cmd->add_option("MODEL", options->model, "Mesh file (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  cmd->add_option("--rules", options->rules, "Paint rules (JSON; see src/mesh/paint.h or models/README.md)")
      ->required();
  cmd->add_option("-o,--output", options->output, "Painted mesh to write: .ply (binary), .glb or .obj (keeps texture coordinates and materials, with its .mtl)")->required();
  cmd->add_option("--smooth", options->smooth,
                  "Umbrella smoothing passes of the painted colours (overrides the rules "
                  "file's \"smooth\")")
      ->check(CLI::Range(0, 10000));
  add_common_options(cmd, &options->common);
  cmd->callback([options, cmd] {
    options->smooth_given = cmd->count("--smooth") > 0;
    run_paint(*options);
  });
}

}  // namespace relievo
