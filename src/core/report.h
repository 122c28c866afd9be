// JSON reports (report.json) and a stopwatch for the per-stage timings they carry.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>

namespace relievo {

/// A vector as the JSON array [x, y, z].
inline nlohmann::json vec3_json(glm::vec3 v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

/// Writes pretty-printed JSON atomically. Throws IoError.
void write_json(const std::filesystem::path& path, const nlohmann::json& value);

/// Reads a JSON file. Throws InputError naming the file and the parse error.
nlohmann::json read_json(const std::filesystem::path& path);

/// Wall-clock stopwatch in milliseconds.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }
  /// Milliseconds since the last lap (or construction), then restarts.
  double lap_ms() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
    start_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Peak resident set size of this process in MiB (from /proc/self/status), 0 when unknown.
double peak_memory_mib();

}  // namespace relievo
