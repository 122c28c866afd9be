#include "core/rng.h"

namespace relievo {

namespace {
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

float Rng::uniform() {
  // 24 random bits fill a float's mantissa exactly, so the result is < 1.
  return float(next() >> 8) * (1.0f / 16777216.0f);
}

Rng Rng::split(uint64_t stream) const { return Rng(seed_, mix(increment_) ^ stream); }

}  // namespace relievo
