#include "form/gradient_field.h"

#include <vector>

#include "core/error.h"
#include "core/parallel.h"

namespace relievo {

void coverage_mask(const Image<int32_t>& object_id, Image<uint8_t>* mask) {
  mask->reset(object_id.width, object_id.height, 0);
  for (size_t i = 0; i < mask->pixels.size(); ++i) mask->pixels[i] = object_id.pixels[i] >= 0 ? 1 : 0;
}

Image<uint8_t> coverage_mask(const Image<int32_t>& object_id) {
  Image<uint8_t> mask;
  coverage_mask(object_id, &mask);
  return mask;
}

double mean_covered_depth(const Image<float>& depth, const Image<int32_t>& object_id) {
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < depth.pixels.size(); ++i) {
    if (object_id.pixels[i] < 0) continue;
    sum += depth.pixels[i];
    ++count;
  }
  if (count == 0) throw InputError("form: no pixel of the canvas is covered");
  return sum / double(count);
}

void depth_gradients(const Image<float>& depth, const Image<int32_t>& object_id, float step_threshold,
                     GradientField* result) {
  const int w = depth.width, h = depth.height;
  GradientField& field = *result;
  field.x.reset(w, h, 0.0f);
  field.y.reset(w, h, 0.0f);
  field.continuous_x.reset(w, h, 0);
  field.continuous_y.reset(w, h, 0);
  const float scale = float(double(w) / mean_covered_depth(depth, object_id));
  size_t steps = 0;
  // One edge: continuous (same object, no step) gets the nearness difference; a cut between two covered
  // pixels counts as a step; edges touching the background are simply absent from the field.
  const auto edge = [&](size_t a, size_t b, float* gradient, uint8_t* continuous) {
    const int32_t ida = object_id.pixels[a], idb = object_id.pixels[b];
    if (ida < 0 || idb < 0) return;
    const float da = depth.pixels[a], db = depth.pixels[b];
    if (ida != idb || is_depth_step(da, db, step_threshold)) {
      ++steps;
      return;
    }
    *gradient = (da - db) * scale;
    *continuous = 1;
  };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const size_t p = depth.index(i, j);
      if (i + 1 < w) edge(p, p + 1, &field.x.pixels[p], &field.continuous_x.pixels[p]);
      if (j + 1 < h) edge(p, p + size_t(w), &field.y.pixels[p], &field.continuous_y.pixels[p]);
    }
  }
  field.step_edges = steps;
}

GradientField depth_gradients(const Image<float>& depth, const Image<int32_t>& object_id,
                              float step_threshold) {
  GradientField field;
  depth_gradients(depth, object_id, step_threshold, &field);
  return field;
}

void compress_gradients(float alpha, GradientField* field) {
  if (!(alpha > 0.0f)) return;
  for (size_t p = 0; p < field->x.pixels.size(); ++p) {
    float& gx = field->x.pixels[p];
    float& gy = field->y.pixels[p];
    const float magnitude = std::sqrt(gx * gx + gy * gy);
    if (magnitude == 0.0f) continue;
    // log1p keeps the factor accurate for the small slopes that make up most of a surface.
    const float factor = std::log1p(alpha * magnitude) / (alpha * magnitude);
    gx *= factor;
    gy *= factor;
  }
}

namespace {

// Gaussian weights w[0..r], w[k] = exp(−k² / 2σ²), r = ⌈3σ⌉.
std::vector<float> gaussian_weights(float sigma) {
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> weights(size_t(radius) + 1);
  for (int k = 0; k <= radius; ++k) weights[size_t(k)] = std::exp(-float(k * k) / (2.0f * sigma * sigma));
  return weights;
}

// The rows and columns [i0, i1) × [j0, j1) that hold the non-zero pixels of a mask; i0 = i1 when none.
struct Box {
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
};

Box mask_box(const Image<uint8_t>& mask) {
  Box box{mask.width, 0, mask.height, 0};
  for (int j = 0; j < mask.height; ++j) {
    const uint8_t* row = &mask.pixels[mask.index(0, j)];
    int first = 0, last = mask.width - 1;
    while (first < mask.width && !row[first]) ++first;
    if (first == mask.width) continue;
    while (!row[last]) --last;
    box = {std::min(box.i0, first), std::max(box.i1, last + 1), std::min(box.j0, j), j + 1};
  }
  if (box.i1 <= box.i0) box = Box{};
  return box;
}

// Rows per work item of the blur's passes.
constexpr int kBlurRows = 32;

// The horizontal pass over the box: rows[r + j − j0] (width i1 − i0) takes Σ_t w_|t| · m·v at column i + t
// for values (sums) and masks (weights). Each sum adds its taps in the order t = −r … r; the zero taps
// beyond the box or the image add exact zeros, so every sum equals the one over the image's own pixels.
void horizontal_pass(const Image<float>& values, const Image<uint8_t>& mask, const std::vector<float>& weights,
                     const Box& box, unsigned threads, Image<float>* sums, Image<float>* counts) {
  const int r = int(weights.size()) - 1, n = box.i1 - box.i0;
  const int rows = box.j1 - box.j0, items = (rows + kBlurRows - 1) / kBlurRows;
  parallel_for(size_t(items), threads, [&](size_t item) {
    std::vector<float> line_v(size_t(n + 2 * r), 0.0f), line_m(size_t(n + 2 * r), 0.0f);
    const int last = std::min(rows, (int(item) + 1) * kBlurRows);
    for (int row = int(item) * kBlurRows; row < last; ++row) {
      const int j = box.j0 + row;
      for (int k = 0; k < n; ++k) {
        const size_t p = values.index(box.i0 + k, j);
        const bool in = mask.pixels[p] != 0;
        line_v[size_t(r + k)] = in ? values.pixels[p] : 0.0f;
        line_m[size_t(r + k)] = in ? 1.0f : 0.0f;
      }
      float* out_v = &sums->pixels[sums->index(0, r + row)];
      float* out_m = &counts->pixels[counts->index(0, r + row)];
      for (int t = -r; t <= r; ++t) {
        const float w = weights[size_t(std::abs(t))];
        const float* in_v = line_v.data() + r + t;
        const float* in_m = line_m.data() + r + t;
        for (int k = 0; k < n; ++k) {
          out_v[k] += w * in_v[k];
          out_m[k] += w * in_m[k];
        }
      }
    }
  });
}

// The vertical pass over the horizontal sums (r zero rows above and below the box) and the division, into
// the box of `result`: Σ w·m·v / Σ w·m where the mask is set and the weight is positive, 0 elsewhere.
void vertical_pass(const Image<float>& sums, const Image<float>& counts, const Image<uint8_t>& mask,
                   const std::vector<float>& weights, const Box& box, unsigned threads, Image<float>* result) {
  const int r = int(weights.size()) - 1, n = box.i1 - box.i0;
  const int rows = box.j1 - box.j0, items = (rows + kBlurRows - 1) / kBlurRows;
  parallel_for(size_t(items), threads, [&](size_t item) {
    std::vector<float> acc_v(static_cast<size_t>(n)), acc_m(static_cast<size_t>(n));
    const int last = std::min(rows, (int(item) + 1) * kBlurRows);
    for (int row = int(item) * kBlurRows; row < last; ++row) {
      std::fill(acc_v.begin(), acc_v.end(), 0.0f);
      std::fill(acc_m.begin(), acc_m.end(), 0.0f);
      for (int t = -r; t <= r; ++t) {
        const float w = weights[size_t(std::abs(t))];
        const float* in_v = &sums.pixels[sums.index(0, r + row + t)];
        const float* in_m = &counts.pixels[counts.index(0, r + row + t)];
        for (int k = 0; k < n; ++k) {
          acc_v[size_t(k)] += w * in_v[k];
          acc_m[size_t(k)] += w * in_m[k];
        }
      }
      const int j = box.j0 + row;
      for (int k = 0; k < n; ++k) {
        const size_t p = mask.index(box.i0 + k, j);
        result->pixels[p] = mask.pixels[p] && acc_m[size_t(k)] > 0.0f ? acc_v[size_t(k)] / acc_m[size_t(k)] : 0.0f;
      }
    }
  });
}

}  // namespace

Image<float> masked_gaussian_blur(const Image<float>& values, const Image<uint8_t>& mask, float sigma_pixels,
                                  unsigned threads) {
  Image<float> result(values.width, values.height, 0.0f);
  if (!(sigma_pixels > 0.0f)) {
    for (size_t p = 0; p < values.pixels.size(); ++p)
      if (mask.pixels[p]) result.pixels[p] = values.pixels[p];
    return result;
  }
  // Only the box around the masked pixels can hold a non-zero result; outside it the input is zero, so
  // the passes run over the box alone (the horizontal sums with r rows of zeros above and below it).
  const Box box = mask_box(mask);
  if (box.i1 == box.i0) return result;
  const std::vector<float> weights = gaussian_weights(sigma_pixels);
  const int r = int(weights.size()) - 1;
  Image<float> sums(box.i1 - box.i0, box.j1 - box.j0 + 2 * r, 0.0f), counts(sums.width, sums.height, 0.0f);
  horizontal_pass(values, mask, weights, box, threads, &sums, &counts);
  vertical_pass(sums, counts, mask, weights, box, threads, &result);
  return result;
}

void unsharp_gradients(float amount, float sigma_pixels, GradientField* field) {
  if (!(amount > 0.0f)) return;
  const auto sharpen = [&](Image<float>* component, const Image<uint8_t>& continuous) {
    const Image<float> smooth = masked_gaussian_blur(*component, continuous, sigma_pixels);
    for (size_t p = 0; p < component->pixels.size(); ++p)
      if (continuous.pixels[p]) component->pixels[p] += amount * (component->pixels[p] - smooth.pixels[p]);
  };
  sharpen(&field->x, field->continuous_x);
  sharpen(&field->y, field->continuous_y);
}

}  // namespace relievo
