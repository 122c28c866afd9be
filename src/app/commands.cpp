#include "app/commands.h"

#include <cstdio>

namespace relievo {

void add_common_options(CLI::App* command, CommonOptions* options) {
  command->add_flag("-q,--quiet", options->quiet, "No progress line, warnings or summary");
}

void announce(const CommonOptions& options, const std::string& what) {
  if (!options.quiet) std::printf("%s\n", what.c_str());
}

}  // namespace relievo
