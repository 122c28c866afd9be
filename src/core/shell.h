// Running other programs: finding them on PATH, quoting words for /bin/sh, running a command line.
#pragma once

#include <filesystem>
#include <string>

namespace relievo {

/// The executable `name` in the first PATH folder holding one (an empty PATH entry is "."), or an empty
/// path when there is none.
std::filesystem::path find_program(const std::string& name);

/// `word` in single quotes for /bin/sh (embedded single quotes escaped), so it reaches the program as is.
std::string shell_quoted(const std::string& word);

/// Runs `command` through /bin/sh (std::system); returns its exit status, or -1 when it did not exit
/// normally (killed by a signal, or the shell could not start).
int run_shell(const std::string& command);

}  // namespace relievo
