#include "form/form_agreement.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "form/gradient_field.h"

namespace relievo {
namespace {

void check_inputs(const Image<float>& height, const Image<float>& depth, const Image<int32_t>& object_id,
                  const AgreementParams& params) {
  if (!std::isfinite(params.blur_sigma) || params.blur_sigma < 0.0f)
    throw InputError("agreement: blur sigma must be finite and >= 0, got " +
                     std::to_string(params.blur_sigma));
  if (!std::isfinite(params.step_threshold) || !(params.step_threshold > 0.0f))
    throw InputError("agreement: step threshold must be finite and > 0, got " +
                     std::to_string(params.step_threshold));
  if (height.empty() || height.width != depth.width || height.height != depth.height ||
      height.width != object_id.width || height.height != object_id.height)
    throw InputError("agreement: height (" + std::to_string(height.width) + "x" +
                     std::to_string(height.height) + "), depth (" + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height) + ") and object ids (" + std::to_string(object_id.width) +
                     "x" + std::to_string(object_id.height) + ") must have one non-zero size");
  for (size_t p = 0; p < height.pixels.size(); ++p) {
    if (object_id.pixels[p] < 0) continue;
    if (!std::isfinite(depth.pixels[p]) || !(depth.pixels[p] > 0.0f) || !std::isfinite(height.pixels[p]))
      throw InputError("agreement: a covered pixel has a depth or height that is not a finite number");
  }
}

// A key whose unsigned order is the order of the float values (−0 and +0 get one key, as they compare
// equal).
uint32_t order_key(float value) {
  if (value == 0.0f) value = 0.0f;
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

// The indices of the values in ascending order: a least-significant-digit radix sort of the keys, three
// passes of 11 bits (stable, so the order does not matter for ties, which get one mean rank below).
std::vector<uint32_t> sorted_order(const std::vector<float>& values) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  const size_t n = values.size();
  std::vector<uint32_t> keys(n), order(n), next_keys(n), next_order(n);
  for (size_t k = 0; k < n; ++k) {
    keys[k] = order_key(values[k]);
    order[k] = uint32_t(k);
  }
  for (int shift = 0; shift < 32; shift += kBits) {
    std::vector<size_t> start(kBuckets + 1, 0);
    for (uint32_t key : keys) ++start[((key >> shift) & (kBuckets - 1)) + 1];
    for (int b = 0; b < kBuckets; ++b) start[size_t(b) + 1] += start[size_t(b)];
    for (size_t k = 0; k < n; ++k) {
      const size_t to = start[(keys[k] >> shift) & (kBuckets - 1)]++;
      next_keys[to] = keys[k];
      next_order[to] = order[k];
    }
    keys.swap(next_keys);
    order.swap(next_order);
  }
  return order;
}

// Mean ranks (1-based, ties averaged) of the values.
std::vector<double> ranks(const std::vector<float>& values) {
  const std::vector<uint32_t> order = sorted_order(values);
  std::vector<double> rank(values.size());
  for (size_t first = 0; first < order.size();) {
    size_t last = first;
    while (last + 1 < order.size() && values[order[last + 1]] == values[order[first]]) ++last;
    const double mean = 0.5 * double(first + last) + 1.0;
    for (size_t k = first; k <= last; ++k) rank[order[k]] = mean;
    first = last + 1;
  }
  return rank;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  const double mean_a = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mean_b = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t k = 0; k < a.size(); ++k) {
    ab += (a[k] - mean_a) * (b[k] - mean_b);
    aa += (a[k] - mean_a) * (a[k] - mean_a);
    bb += (b[k] - mean_b) * (b[k] - mean_b);
  }
  return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
}

double spearman(const Image<float>& height, const Image<float>& depth, const Image<int32_t>& object_id,
                size_t* count) {
  std::vector<float> h, n;
  for (size_t p = 0; p < height.pixels.size(); ++p) {
    if (object_id.pixels[p] < 0) continue;
    h.push_back(height.pixels[p]);
    n.push_back(-depth.pixels[p]);
  }
  *count = h.size();
  return h.size() < 2 ? 0.0 : pearson(ranks(h), ranks(n));
}

// The |∇N|-weighted mean cosine between the gradients of the blurred height and of the nearness.
double gradient_cosine(const Image<float>& height, const Image<float>& depth, const Image<int32_t>& object_id,
                       const AgreementParams& params, size_t* count) {
  const Image<float> blurred = masked_gaussian_blur(height, coverage_mask(object_id), params.blur_sigma, 1);
  const int w = depth.width, h = depth.height;
  const auto continuous = [&](int i, int j, int k, int l) {
    return object_id(k, l) >= 0 && object_id(k, l) == object_id(i, j) &&
           !is_depth_step(depth(i, j), depth(k, l), params.step_threshold);
  };
  double weighted = 0.0, weight = 0.0;
  size_t pixels = 0;
  for (int j = 1; j + 1 < h; ++j) {
    for (int i = 1; i + 1 < w; ++i) {
      if (object_id(i, j) < 0 || !continuous(i, j, i - 1, j) || !continuous(i, j, i + 1, j) ||
          !continuous(i, j, i, j - 1) || !continuous(i, j, i, j + 1))
        continue;
      // Nearness is −depth: its gradient points where the depth falls.
      const double nx = 0.5 * double(depth(i - 1, j) - depth(i + 1, j));
      const double ny = 0.5 * double(depth(i, j - 1) - depth(i, j + 1));
      const double hx = 0.5 * double(blurred(i + 1, j) - blurred(i - 1, j));
      const double hy = 0.5 * double(blurred(i, j + 1) - blurred(i, j - 1));
      const double n_norm = std::sqrt(nx * nx + ny * ny), h_norm = std::sqrt(hx * hx + hy * hy);
      ++pixels;
      if (n_norm == 0.0) continue;
      weight += n_norm;
      if (h_norm > 0.0) weighted += (nx * hx + ny * hy) / h_norm;  // |∇N| · cos
    }
  }
  *count = pixels;
  return weight > 0.0 ? weighted / weight : 0.0;
}

}  // namespace

Agreement form_agreement(const Image<float>& height, const Image<float>& depth,
                         const Image<int32_t>& object_id, const AgreementParams& params) {
  check_inputs(height, depth, object_id, params);
  Agreement agreement;
  // The two scores share nothing but the inputs: one thread each.
  parallel_for(2, 0, [&](size_t part) {
    if (part == 0)
      agreement.gradient_cosine =
          gradient_cosine(height, depth, object_id, params, &agreement.gradient_pixels);
    else
      agreement.spearman = spearman(height, depth, object_id, &agreement.covered_pixels);
  });
  return agreement;
}

}  // namespace relievo
