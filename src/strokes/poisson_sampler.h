// sample_poisson: variable-radius Poisson disk sampling of a canvas (Bridson 2007, with the radius read
// from a detail image as in the adaptive-stylization dissertation §4.1.2.2).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "strokes/stroke.h"

namespace relievo {

struct SamplerParams {
  float r_min = 2.0f;  ///< pixels: disk radius where detail = 1 (dense); > 0
  float r_max = 8.0f;  ///< pixels: disk radius where detail = 0 (sparse); in [r_min, 64 r_min]
  int k = 30;          ///< candidates each active sample throws into its annulus [r', 2r']; >= 1
  /// Pixels, 0 = off. When > 0, pixels with mask 0 may be sampled too, with this fixed radius (sparse
  /// background strokes); it must be in [r_min, 64 r_min].
  float background_radius = 0.0f;
  /// Whether to run the gap-filling pass after the Bridson front stops (see sample_poisson).
  bool fill_gaps = true;
};

struct SampleReport {
  size_t samples = 0;     ///< seeds returned
  size_t candidates = 0;  ///< annulus candidates tested
  size_t restarts = 0;    ///< Bridson fronts started (the first one included)
  double ms = 0.0;        ///< wall time of the whole call
};

struct SampleResult {
  std::vector<Seed> seeds;  ///< in insertion order
  SampleReport report;
};

/// Detail clamped to [0, 1]; NaN counts as 0.
inline float clamp_detail(float detail) {
  return detail > 0.0f ? (detail < 1.0f ? detail : 1.0f) : 0.0f;
}

/// The radius r(x) at a pixel: lerp(r_max, r_min, clamp_detail(detail)); high detail = small radius.
inline float sample_radius(float detail, const SamplerParams& params) {
  return params.r_max + (params.r_min - params.r_max) * clamp_detail(detail);
}

/// Variable-radius Poisson disk samples on the pixels where `mask` is nonzero (Bridson's active list
/// with per-candidate radii and a gap-filling scan; poisson_sampler.cpp describes the algorithm and the
/// order in which it draws from Rng(seed, 0x5eed)).
///
/// Definitions: a position x (continuous, pixels, origin top-left) lies in pixel (⌊x⌋, ⌊y⌋); its radius
/// r(x) is sample_radius(detail at that pixel) on mask pixels, params.background_radius on the others
/// when that is > 0; other pixels are not samplable.
///
/// Guarantees (up to float rounding, 1e-4 px):
///  - spacing: every pair of seeds p ≠ q has |p − q| ≥ min(r(p), r(q)); in fact each seed is at least its
///    own radius away from every seed inserted before it;
///  - every seed lies on a samplable pixel; Seed::radius = r(position), Seed::detail = clamp_detail(detail);
///  - coverage (fill_gaps): every samplable pixel centre x has a seed q with
///    |x − q| < max(r(q), r(x) + 0.36), so no pixel is farther than 2·r(x) from a seed unless the radius
///    halves within r_max of it;
///  - determinism: the same images and params give the same seeds in the same order, on every x86-64
///    machine (the vectorised loops round alike on every instruction set).
///
/// The scratch memory stays with the calling thread for its next call (release_sampler_scratch frees it).
///
/// @param detail  W×H detail in [0, 1] (values outside are clamped)
/// @param mask    W×H, nonzero = may be sampled (canvas coverage)
/// @param seed    the random stream; the same images, params and seed give the same samples
/// @throws InputError when the images differ in size, or r_min ≤ 0, r_max ∉ [r_min, 64 r_min], k < 1, or
///         a background_radius ∉ {0} ∪ [r_min, 64 r_min].
SampleResult sample_poisson(const Image<float>& detail, const Image<uint8_t>& mask,
                            const SamplerParams& params = {}, uint64_t seed = 1);

/// Frees the scratch memory that sample_poisson keeps for the calling thread's next call (see
/// sample_poisson): for jobs that sample once and need the memory after.
void release_sampler_scratch();

}  // namespace relievo
