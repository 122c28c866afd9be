// Test-side helper: runs a program of the build (relievo, relievo-view) through the shell and captures its
// exit code, standard output and standard error, for the command-line tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace relievo::test {

struct ProgramRun {
  int code = -1;    ///< exit status; -1 when the program did not exit normally
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// The text in single quotes for /bin/sh.
inline std::string shell_quoted(const std::string& text) {
  std::string quoted(1, '\'');
  for (const char c : text) {
    if (c == '\'')
      quoted.append("'\\''");
    else
      quoted.push_back(c);
  }
  quoted.push_back('\'');
  return quoted;
}

/// Runs `program` followed by `arguments` as written (a shell word list the caller builds), capturing
/// both streams through files in a private temporary folder that is removed afterwards.
inline ProgramRun run_program_line(const std::string& program, const std::string& arguments) {
  static std::atomic<unsigned> counter{0};
  namespace fs = std::filesystem;
  const fs::path scratch = fs::temp_directory_path() / ("relievo-test-run-" + std::to_string(::getpid()) +
                                                        "-" + std::to_string(counter++));
  fs::create_directories(scratch);
  const fs::path out = scratch / "stdout", err = scratch / "stderr";
  const std::string command = shell_quoted(program) + " " + arguments + " > " + shell_quoted(out.string()) +
                              " 2> " + shell_quoted(err.string());
  const int status = std::system(command.c_str());
  const auto text = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  ProgramRun run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = text(out);
  run.err = text(err);
  fs::remove_all(scratch);
  return run;
}

/// Runs `program` with each argument quoted.
inline ProgramRun run_program(const std::string& program, const std::vector<std::string>& arguments) {
  std::string line;
  for (const std::string& a : arguments) line.append(line.empty() ? "" : " ").append(shell_quoted(a));
  return run_program_line(program, line);
}

}  // namespace relievo::test
