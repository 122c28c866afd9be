// Progress: a single self-overwriting progress line on stderr, shown only when stderr is a terminal and
// the user did not pass --quiet, so batch logs stay clean.
#pragma once

#include <string>

namespace relievo {

class Progress {
 public:
  /// @param enabled  usually progress_wanted(quiet)
  Progress(std::string label, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Sets the stage shown on the line ("rasterize", "inflate", ...).
  void stage(const std::string& name);
  /// Reports progress within the current stage, fraction in [0, 1]. Cheap: redraws at most every 1%.
  void update(double fraction);
  /// Clears the line.
  void finish();

 private:
  void draw();
  std::string label_;
  std::string stage_;
  bool enabled_ = false;
  int shown_percent_ = -1;
  int percent_ = 0;
};

/// True when a progress line should be drawn: stderr is a terminal and not quiet.
bool progress_wanted(bool quiet);

/// True unless quiet: whether informational lines (warnings, "wrote ...") go to stderr/stdout.
struct Verbosity {
  bool quiet = false;
};

/// Prints "relievo: warning: <message>" on stderr unless quiet.
void warn(const Verbosity& verbosity, const std::string& message);

}  // namespace relievo
