// The subcommands of `relievo`. Each add_*_command registers one CLI11 subcommand whose callback runs the
// job; errors are relievo::Error exceptions, turned into exit codes once, in main.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace relievo {

/// Options every subcommand takes.
struct CommonOptions {
  bool quiet = false;  ///< no progress line, no warnings, no "wrote" lines
};

/// Adds --quiet to a subcommand.
void add_common_options(CLI::App* command, CommonOptions* options);

/// Prints "wrote <path>" on stdout unless quiet.
void announce(const CommonOptions& options, const std::string& what);

// One registration function per subcommand (in <name>_command.cpp).
void add_generate_command(CLI::App& app);
void add_styles_command(CLI::App& app);
void add_canvas_command(CLI::App& app);
void add_paint_command(CLI::App& app);
void add_strokes_command(CLI::App& app);
void add_meshes_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_palette_command(CLI::App& app);
void add_lineart_command(CLI::App& app);
void add_penink_command(CLI::App& app);
void add_animate_command(CLI::App& app);
void add_sketch_command(CLI::App& app);

}  // namespace relievo
