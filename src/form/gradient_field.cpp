#include "form/gradient_field.h"

#include <vector>

#include "core/error.h"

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

// One separable pass of the weights over rows (horizontal) or columns, of two images at once; taps beyond
// the ends of a line have zero weight.
void blur_pass(const std::vector<float>& weights, bool horizontal, Image<float>* a, Image<float>* b) {
  const int w = a->width, h = a->height, radius = int(weights.size()) - 1;
  const int n = horizontal ? w : h, lines = horizontal ? h : w;
  std::vector<float> line_a(static_cast<size_t>(n)), line_b(static_cast<size_t>(n));
  for (int line = 0; line < lines; ++line) {
    const auto at = [&](int k) { return horizontal ? a->index(k, line) : a->index(line, k); };
    for (int k = 0; k < n; ++k) {
      line_a[size_t(k)] = a->pixels[at(k)];
      line_b[size_t(k)] = b->pixels[at(k)];
    }
    for (int k = 0; k < n; ++k) {
      float sum_a = 0.0f, sum_b = 0.0f;
      for (int t = std::max(-radius, -k); t <= std::min(radius, n - 1 - k); ++t) {
        const float weight = weights[size_t(std::abs(t))];
        sum_a += weight * line_a[size_t(k + t)];
        sum_b += weight * line_b[size_t(k + t)];
      }
      a->pixels[at(k)] = sum_a;
      b->pixels[at(k)] = sum_b;
    }
  }
}

}  // namespace

Image<float> masked_gaussian_blur(const Image<float>& values, const Image<uint8_t>& mask,
                                  float sigma_pixels) {
  Image<float> weighted(values.width, values.height, 0.0f), weight(values.width, values.height, 0.0f);
  for (size_t p = 0; p < values.pixels.size(); ++p) {
    if (!mask.pixels[p]) continue;
    weighted.pixels[p] = values.pixels[p];
    weight.pixels[p] = 1.0f;
  }
  if (!(sigma_pixels > 0.0f)) return weighted;
  const std::vector<float> weights = gaussian_weights(sigma_pixels);
  blur_pass(weights, true, &weighted, &weight);
  blur_pass(weights, false, &weighted, &weight);
  for (size_t p = 0; p < values.pixels.size(); ++p)
    weighted.pixels[p] =
        mask.pixels[p] && weight.pixels[p] > 0.0f ? weighted.pixels[p] / weight.pixels[p] : 0.0f;
  return weighted;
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
