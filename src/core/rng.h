// Rng: the one random generator type of Relievo. Every random choice flows from a seed through it, so the
// same input and seed give the same bytes on every platform (no std:: distributions, whose output the
// standard leaves to the implementation).
#pragma once

#include <cstdint>

namespace relievo {

/// PCG32 (XSH-RR output on a 64-bit LCG state): small, fast, statistically sound, reproducible.
class Rng {
 public:
  static constexpr uint64_t kMultiplier = 6364136223846793005ull;  ///< the LCG's (PCG's default)

  /// @param seed    the user's --seed
  /// @param stream  selects one of 2^63 independent sequences for the same seed (e.g. a group index)
  explicit Rng(uint64_t seed = 0, uint64_t stream = 0);

  /// The next 32 uniformly random bits.
  uint32_t next() {
    const uint64_t old = state_;
    state_ = old * kMultiplier + increment_;
    const auto xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    const auto rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  /// A uniform float in [0, 1).
  float uniform();
  /// A uniform float in [lo, hi).
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  /// A uniform integer in [0, n), without modulo bias. n must be > 0.
  uint32_t below(uint32_t n) {
    // Lemire's rejection: unbiased, one multiply in the common case.
    uint64_t m = uint64_t(next()) * n;
    if (uint32_t(m) < n) {
      const uint32_t threshold = (0u - n) % n;
      while (uint32_t(m) < threshold) m = uint64_t(next()) * n;
    }
    return uint32_t(m >> 32);
  }
  /// An independent generator derived from this one's seed and a stream number (for parallel work whose
  /// result must not depend on the thread count).
  Rng split(uint64_t stream) const;

 private:
  uint64_t state_ = 0;
  uint64_t increment_ = 1;
  uint64_t seed_ = 0;
};

}  // namespace relievo
