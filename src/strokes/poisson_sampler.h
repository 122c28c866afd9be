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
  uint64_t seed = 1;   ///< the random stream; same inputs + seed give the same samples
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

/// Variable-radius Poisson disk samples on the pixels where `mask` is nonzero.
///
/// Definitions: a position x (continuous, pixels, origin top-left) lies in pixel (⌊x⌋, ⌊y⌋); its radius
/// r(x) is sample_radius(detail at that pixel) on mask pixels, params.background_radius on the others
/// when that is > 0; other pixels are not samplable.
///
/// Algorithm: Bridson's active list over a background grid of cell s = r_min/√2 (so a cell holds at most
/// one sample). The list is kept per tile of 2^t × 2^t grid cells, t = sampler_detail::tile_shift(s)
/// (about 96 px; a sample belongs to the tile of its cell (⌊x/s⌋, ⌊y/s⌋)): parents are drawn from one
/// tile's list until it is empty, then from the first tile in raster order with active samples, so that
/// the front works in cache. A uniformly random active sample p of that tile, with radius r' = r(p),
/// throws k candidates c, uniform in angle and in distance over the annulus [r', 2r'], then leaves the
/// list. A candidate is accepted when it lies on a samplable pixel and no sample q has |c − q| < r(c)
/// (and, against float rounding, its fine cell (⌊x/s⌋, ⌊y/s⌋) is free). The samples searched are those
/// of the grid cells a disk of radius 2r' + max r(c) around p overlaps (the dissertation's
/// ⌈r'/(r_min/√2)⌉ + 1 cells, tightened to the exact set); the check uses the candidate's own radius, not
/// r', which is what makes the spacing guarantee hold where the radius varies. When the front dies out,
/// a raster scan looks for samplable pixels that no seed's disk (radius r(q)) covers and starts a new
/// front from a point jittered inside each one whose own disk is empty: every connected region gets
/// samples, whatever its shape.
///
/// Random stream (all from Rng(seed, 0x5eed)): the first sample tries up to 64 points (uniform() · W,
/// uniform() · H); each throw takes below(n), n the size of the tile's list, for the parent (whose slot
/// the list's last sample then takes), then next() as its key, and candidate t (t = 0..k−1) is at angle
/// 2π(⌊h / 2^20⌋ + ½)/4096 and distance r'(1 + (h mod 2^20)/2^20) with h =
/// sampler_detail::candidate_bits(key, t); the gap scan jitters x, then y, by uniform(0.25, 0.75).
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
/// Cost: per parent, one pass over the grid cells near it (on the fine grid or one of two coarser levels,
/// whichever suits the radius) and k candidate tests vectorised over the candidates (AVX-512, AVX2 or
/// SSE2, chosen at run time); no allocation inside the loops. The scratch memory (about 23 MiB for a
/// 1024² canvas at r_min = 2 px, more for smaller r_min) stays with the calling thread for its next call:
/// page faults of a fresh 1024² grid otherwise rival the sampling.
///
/// @param detail  W×H detail in [0, 1] (values outside are clamped)
/// @param mask    W×H, nonzero = may be sampled (canvas coverage)
/// @throws InputError when the images differ in size, or r_min ≤ 0, r_max ∉ [r_min, 64 r_min], k < 1, or
///         a background_radius ∉ {0} ∪ [r_min, 64 r_min].
SampleResult sample_poisson(const Image<float>& detail, const Image<uint8_t>& mask,
                            const SamplerParams& params = {});

/// Frees the scratch memory that sample_poisson keeps for the calling thread's next call (see
/// sample_poisson): for jobs that sample once and need the memory after.
void release_sampler_scratch();

}  // namespace relievo
