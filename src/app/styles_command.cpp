// relievo styles [--style NAME] [--ranges] [--quiet]: prints the built-in style presets as JSON — every
// parameter of `relievo generate`, in the layout `--config FILE` accepts (any subset of it) — or, with
// --ranges, the range [lo, hi] every numeric parameter must lie in (a config outside them exits 2).
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/shared_options.h"
#include "export/generate_params.h"
#include "relief/style.h"

namespace relievo {

void add_styles_command(CLI::App& app) {
  struct Options {
    std::string style;
    bool ranges = false;
    CommonOptions common;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("styles", "Print the built-in style presets (JSON; the layout --config reads)");
  add_style_option(*cmd, options->style, "Print only this style's preset");
  cmd->add_flag("--ranges", options->ranges, "Print the range of every numeric parameter instead")
      ->excludes("--style");
  add_common_options(cmd, &options->common);
  cmd->callback([options] {
    if (options->ranges) {
      std::printf("%s\n", parameter_ranges().dump(2).c_str());
      return;
    }
    const nlohmann::json presets = builtin_presets();
    const nlohmann::json& shown = options->style.empty() ? presets : presets.at(options->style);
    std::printf("%s\n", shown.dump(2).c_str());
  });
}

}  // namespace relievo
