// StageTimer: the one clock of a job's stages. begin(name) ends the stage running and starts the next,
// telling a listener (the progress line, the viewer's progress bar); the wall time of every stage is
// kept under its name (a name begun twice adds up), with times measured elsewhere (side lanes) added by
// name. Its JSON form is report.json's "timings_ms" object.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "core/report.h"

namespace relievo {

class StageTimer {
 public:
  /// Told the name of every stage as it begins.
  using Listener = std::function<void(const std::string& stage)>;

  explicit StageTimer(Listener listener = {});

  /// Ends the running stage, if any, and starts `name`.
  void begin(const std::string& name);
  /// Ends the running stage (nothing when none runs).
  void end();
  /// Adds `ms` milliseconds to stage `name` (work timed on another thread).
  void add(const std::string& name, double ms);

  /// Milliseconds per stage name.
  const std::map<std::string, double>& stages() const { return ms_; }
  /// Milliseconds since construction.
  double total_ms() const { return total_.elapsed_ms(); }
  /// {"<stage>": ms, ..., "total": total_ms()}.
  nlohmann::json json() const;

 private:
  Listener listener_;
  Stopwatch total_, clock_;
  std::string running_;
  std::map<std::string, double> ms_;
};

}  // namespace relievo
