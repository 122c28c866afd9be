#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace relievo {

Progress::Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}

Progress::~Progress() { finish(); }

void Progress::stage(const std::string& name) {
  stage_ = name;
  percent_ = 0;
  shown_percent_ = -1;
  draw();
}

void Progress::update(double fraction) {
  percent_ = int(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (percent_ != shown_percent_) draw();
}

void Progress::draw() {
  if (!enabled_) return;
  shown_percent_ = percent_;
  std::fprintf(stderr, "\r\033[K%s: %s %3d%%", label_.c_str(), stage_.c_str(), percent_);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  enabled_ = false;
}

bool progress_wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO) == 1; }

void warn(const Verbosity& verbosity, const std::string& message) {
  if (!verbosity.quiet) std::fprintf(stderr, "relievo: warning: %s\n", message.c_str());
}

}  // namespace relievo
