// FrameTimes: milliseconds per frame and their median (what relievo-view --frames reports): wall-clock
// time, and the CPU time of the whole process (every llvmpipe thread included), which on a busy shared
// machine says more about the cost of a frame than the wall clock.
#pragma once

#include <time.h>

#include <algorithm>
#include <vector>

namespace relievo::view {

/// The median (mean of the middle two for an even count); 0 when empty.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// CPU time of this process so far, all threads, milliseconds.
inline double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct FrameTimes {
  std::vector<double> ms;      ///< wall time, one entry per frame, in order
  std::vector<double> cpu_ms;  ///< process CPU time, one entry per frame (may be empty)

  void add(double frame_ms) { ms.push_back(frame_ms); }
  void add(double frame_ms, double frame_cpu_ms) {
    ms.push_back(frame_ms);
    cpu_ms.push_back(frame_cpu_ms);
  }
  double median_ms() const { return median(ms); }
  double median_cpu_ms() const { return median(cpu_ms); }
};

}  // namespace relievo::view
