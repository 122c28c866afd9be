#include "core/rng.h"

namespace relievo {

namespace {
constexpr uint64_t kMultiplier = 6364136223846793005ull;

// SplitMix64 finaliser: spreads nearby seeds (0, 1, 2...) over the whole state space.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
}  // namespace

Rng::Rng(uint64_t seed, uint64_t stream) : increment_((mix(stream) << 1u) | 1u), seed_(seed) {
  state_ = 0;
  next();
  state_ += mix(seed);
  next();
}

uint32_t Rng::next() {
  const uint64_t old = state_;
  state_ = old * kMultiplier + increment_;
  const auto xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
  const auto rot = uint32_t(old >> 59u);
  return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

float Rng::uniform() {
  // 24 random bits fill a float's mantissa exactly, so the result is < 1.
  return float(next() >> 8) * (1.0f / 16777216.0f);
}

uint32_t Rng::below(uint32_t n) {
  // Lemire's rejection: unbiased, one multiply in the common case.
  uint64_t m = uint64_t(next()) * n;
  auto low = uint32_t(m);
  if (low < n) {
    const uint32_t threshold = (0u - n) % n;
    while (low < threshold) {
      m = uint64_t(next()) * n;
      low = uint32_t(m);
    }
  }
  return uint32_t(m >> 32);
}

Rng Rng::split(uint64_t stream) const { return Rng(seed_, mix(increment_) ^ stream); }

}  // namespace relievo
