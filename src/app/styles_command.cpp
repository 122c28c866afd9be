// relievo styles [--style NAME] [--quiet]: prints the built-in style presets as JSON — every parameter of
// `relievo generate`, in the layout `--config FILE` accepts (any subset of it).
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "export/generate_params.h"
#include "relief/style.h"

namespace relievo {

void add_styles_command(CLI::App& app) {
  struct Options {
    std::string style;
    CommonOptions common;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("styles", "Print the built-in style presets (JSON; the layout --config reads)");
  cmd->add_option("--style", options->style, "Print only this style's preset")
      ->check(CLI::IsMember({"oil", "clay", "bronze", "stone"}));
  add_common_options(cmd, &options->common);
  cmd->callback([options] {
    const nlohmann::json presets = builtin_presets();
    const nlohmann::json& shown = options->style.empty() ? presets : presets.at(options->style);
    std::printf("%s\n", shown.dump(2).c_str());
  });
}

}  // namespace relievo
