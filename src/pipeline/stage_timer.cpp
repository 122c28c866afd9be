#include "pipeline/stage_timer.h"

#include <utility>

namespace relievo {

StageTimer::StageTimer(Listener listener) : listener_(std::move(listener)) {}

void StageTimer::begin(const std::string& name) {
  end();
  running_ = name;
  if (listener_) listener_(name);
  clock_.lap_ms();
}

void StageTimer::end() {
  if (running_.empty()) return;
  ms_[running_] += clock_.lap_ms();
  running_.clear();
}

void StageTimer::add(const std::string& name, double ms) {
  ms_[name] += ms;
}

nlohmann::json StageTimer::json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, ms] : ms_) j[name] = ms;
  j["total"] = total_ms();
  return j;
}

}  // namespace relievo
