#include "palette/weighted_kmeans.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "core/error.h"
#include "core/rng.h"

namespace relievo {
namespace {

float squared_distance(Lab a, Lab b) {
  const Lab d = a - b;
  return glm::dot(d, d);
}

// A random index with probability proportional to `mass` (whose total is > 0).
size_t draw(const std::vector<double>& mass, double total, Rng& rng) {
  // Two 32-bit draws make a 53-bit uniform, fine enough to reach every bin of a large histogram.
  const double u = (double(rng.next() >> 5) * 67108864.0 + double(rng.next() >> 6)) / 9007199254740992.0;
  double target = u * total, running = 0.0;
  size_t last = 0;
  for (size_t i = 0; i < mass.size(); ++i) {
    if (mass[i] <= 0.0) continue;
    running += mass[i];
    last = i;
    if (running > target) return i;
  }
  return last;  // rounding left the target at the very end
}

// k-means++: the first centre drawn by weight, each next one by weight × squared distance to the nearest
// centre so far. Stops early when every remaining point sits on a centre.
std::vector<Lab> seed_centers(const std::vector<Lab>& points, const std::vector<double>& weights, size_t k,
                              Rng& rng) {
  std::vector<Lab> centers;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  centers.push_back(points[draw(weights, total, rng)]);
  std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
  std::vector<double> mass(points.size());
  while (centers.size() < k) {
    double mass_total = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      nearest[i] = std::min(nearest[i], double(squared_distance(points[i], centers.back())));
      mass[i] = weights[i] * nearest[i];
      mass_total += mass[i];
    }
    if (!(mass_total > 0.0)) break;
    centers.push_back(points[draw(mass, mass_total, rng)]);
  }
  return centers;
}

size_t nearest_center(Lab point, const std::vector<Lab>& centers) {
  size_t best = 0;
  float best_distance = std::numeric_limits<float>::infinity();
  for (size_t c = 0; c < centers.size(); ++c) {
    const float d = squared_distance(point, centers[c]);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace

KmeansResult weighted_kmeans(const std::vector<Lab>& points, const std::vector<double>& weights,
                             const KmeansParams& params, uint64_t seed) {
  if (points.size() != weights.size()) throw InputError("k-means: points and weights differ in length");
  if (params.clusters < 1 || params.clusters > 256)
    throw InputError("k-means: " + std::to_string(params.clusters) + " clusters are outside [1, 256]");
  const bool any = std::any_of(weights.begin(), weights.end(), [](double w) { return w > 0.0; });
  if (!any) throw InputError("k-means: no point has a positive weight (no colour to cluster)");
  Rng rng(seed);
  KmeansResult result;
  std::vector<Lab> centers = seed_centers(points, weights, size_t(params.clusters), rng);
  std::vector<size_t> assignment(points.size(), centers.size());
  std::vector<double> mass(centers.size());
  for (result.iterations = 0; result.iterations < params.max_iterations; ++result.iterations) {
    bool changed = false;
    for (size_t i = 0; i < points.size(); ++i) {
      const size_t c = nearest_center(points[i], centers);
      changed |= c != assignment[i];
      assignment[i] = c;
    }
    if (!changed) {
      result.converged = true;
      break;
    }
    std::vector<glm::dvec3> sums(centers.size(), glm::dvec3(0.0));
    std::fill(mass.begin(), mass.end(), 0.0);
    for (size_t i = 0; i < points.size(); ++i) {
      sums[assignment[i]] += weights[i] * glm::dvec3(points[i]);
      mass[assignment[i]] += weights[i];
    }
    // A centre that lost every point keeps its place (k-means++ seeds sit on points, so this is rare).
    for (size_t c = 0; c < centers.size(); ++c)
      if (mass[c] > 0.0) centers[c] = Lab(sums[c] / mass[c]);
  }
  std::fill(mass.begin(), mass.end(), 0.0);
  for (size_t i = 0; i < points.size(); ++i) mass[nearest_center(points[i], centers)] += weights[i];
  const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
  std::vector<size_t> order(centers.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return mass[a] > mass[b]; });
  for (size_t c : order) {
    if (mass[c] <= 0.0) continue;  // an emptied centre stands for no colour of the images
    result.centers.push_back(centers[c]);
    result.weights.push_back(mass[c] / total);
  }
  return result;
}

}  // namespace relievo
