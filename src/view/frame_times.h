// FrameTimes: wall-clock milliseconds per frame, and their median (what relievo-view --frames reports).
#pragma once

#include <algorithm>
#include <vector>

namespace relievo::view {

struct FrameTimes {
  std::vector<double> ms;  ///< one entry per frame, in order

  void add(double frame_ms) { ms.push_back(frame_ms); }
  /// The median (mean of the middle two for an even count); 0 when empty.
  double median_ms() const {
    if (ms.empty()) return 0.0;
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  }
};

}  // namespace relievo::view
