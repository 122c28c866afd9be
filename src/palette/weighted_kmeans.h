// weighted_kmeans: k-means clustering of weighted points in CIELAB (Lloyd's iterations, Euclidean = CIE76
// distance), seeded by k-means++ (Arthur & Vassilvitskii 2007) with the weights folded into the seeding
// probabilities. The palette stage clusters a histogram's occupied bins, each weighted by its pixel count,
// instead of every pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "palette/color_space.h"

namespace relievo {

struct KmeansParams {
  int clusters = 8;          ///< k, [1, 256]
  int max_iterations = 100;  ///< Lloyd iterations at most; they stop earlier once no point changes cluster
};

struct KmeansResult {
  std::vector<Lab> centers;     ///< min(k, points with weight > 0) centres, heaviest first
  std::vector<double> weights;  ///< each centre's share of the total weight (sum 1)
  int iterations = 0;           ///< Lloyd iterations run
  bool converged = false;       ///< the assignments stopped changing within max_iterations
};

/// Clusters `points` with `weights` (same length, weights ≥ 0). Deterministic for a given seed: every
/// random choice comes from Rng(seed). Ties in the final order (equal weights) keep the seeding order.
/// @throws InputError when the lengths differ, params.clusters is outside [1, 256] or no weight is > 0
KmeansResult weighted_kmeans(const std::vector<Lab>& points, const std::vector<double>& weights,
                             const KmeansParams& params, uint64_t seed);

}  // namespace relievo
