// Rng: the one random generator type of Relievo. Every random choice flows from a seed through it, so the
// same input and seed give the same bytes on every platform (no std:: distributions, whose output the
// standard leaves to the implementation).
#pragma once

#include <cstdint>

namespace relievo {

/// PCG32 (XSH-RR output on a 64-bit LCG state): small, fast, statistically sound, reproducible.
class Rng {
 public:
  /// @param seed    the user's --seed
  /// @param stream  selects one of 2^63 independent sequences for the same seed (e.g. a group index)
  explicit Rng(uint64_t seed = 0, uint64_t stream = 0);

  /// The next 32 uniformly random bits.
  uint32_t next();
  /// A uniform float in [0, 1).
  float uniform();
  /// A uniform float in [lo, hi).
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  /// A uniform integer in [0, n), without modulo bias. n must be > 0.
  uint32_t below(uint32_t n);
  /// An independent generator derived from this one's seed and a stream number (for parallel work whose
  /// result must not depend on the thread count).
  Rng split(uint64_t stream) const;

 private:
  uint64_t state_ = 0;
  uint64_t increment_ = 1;
  uint64_t seed_ = 0;
};

}  // namespace relievo
