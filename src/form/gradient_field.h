// gradient_field: the step-free nearness gradients of a canvas, their nonlinear compression and unsharp
// masking — the field the form base (form_base.h) integrates.
//
// Units: a gradient is a *relative slope*, the change of nearness (−view depth) between two neighbouring
// pixels divided by the model's mean view depth d̄, per canvas width:
//     g_x(i, j) = W · (d(i, j) − d(i+1, j)) / d̄,   g_y(i, j) = W · (d(i, j) − d(i, j+1)) / d̄.
// It does not change with the resolution or the camera distance; under a perspective camera with
// horizontal field of view φ it is 2·tan(φ/2) times the true slope of the surface at depth d̄.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/image.h"

namespace relievo {

/// Forward-difference gradients on the edges of a W×H pixel grid. Edge x(i, j) joins pixel (i, j) to
/// (i+1, j), edge y(i, j) joins (i, j) to (i, j+1); edges leaving the grid (last column of x, last row of
/// y) do not exist and hold 0.
struct GradientField {
  Image<float> x;               ///< W×H desired h(i+1, j) − h(i, j), relative slope units
  Image<float> y;               ///< W×H desired h(i, j+1) − h(i, j), relative slope units
  Image<uint8_t> continuous_x;  ///< W×H 1 where edge x joins two covered pixels of one surface (no step)
  Image<uint8_t> continuous_y;  ///< W×H the same for edge y
  size_t step_edges = 0;        ///< edges between covered pixels cut as occlusion steps
};

/// True when the relative jump |a − b| / min(a, b) of two view depths exceeds `threshold`.
inline bool is_depth_step(float a, float b, float threshold) {
  return std::abs(a - b) > threshold * std::min(a, b);
}

/// 1 where object_id >= 0 (covered), 0 elsewhere.
Image<uint8_t> coverage_mask(const Image<int32_t>& object_id);
/// The same into `mask`, reusing its storage.
void coverage_mask(const Image<int32_t>& object_id, Image<uint8_t>* mask);

/// Mean view depth over the covered pixels (the d̄ of the units above).
/// @throws InputError when no pixel is covered.
double mean_covered_depth(const Image<float>& depth, const Image<int32_t>& object_id);

/// The nearness gradients with occlusion steps removed: an edge is continuous when both pixels are
/// covered, carry the same object id and their depths are not a step (is_depth_step with
/// `step_threshold`); every other edge gets gradient 0.
/// Preconditions (form_base checks them): equal sizes, finite positive depth on covered pixels.
GradientField depth_gradients(const Image<float>& depth, const Image<int32_t>& object_id,
                              float step_threshold);
/// The same into `field`, reusing its storage.
void depth_gradients(const Image<float>& depth, const Image<int32_t>& object_id, float step_threshold,
                     GradientField* field);

/// Attenuates every pixel's gradient vector g = (x(i, j), y(i, j)) to g/|g| · (1/α) · log(1 + α|g|)
/// (Weyrich et al. 2007): small slopes keep their value, large ones grow only logarithmically. α <= 0
/// leaves the field unchanged.
void compress_gradients(float alpha, GradientField* field);

/// Unsharp masking of the field (Kerber et al. 2009): g ← g + amount · (g − G_σ * g), where G_σ * g is a
/// Gaussian blur of σ = sigma_pixels taken over the continuous edges only (normalised convolution), so
/// steps and the background do not bleed in. Non-continuous edges stay 0. amount <= 0 does nothing.
void unsharp_gradients(float amount, float sigma_pixels, GradientField* field);

/// Normalised Gaussian blur: Σ w·m·v / Σ w·m over the pixels where mask is non-zero, with w a Gaussian of
/// standard deviation sigma_pixels (truncated at 3σ). 0 where the mask is 0 or no masked pixel lies
/// within reach. sigma_pixels <= 0 returns the masked values. Separable: a horizontal then a vertical pass
/// over the box around the masked pixels, each tap sum in the order −r … r. Runs on up to `threads`
/// threads (0 = default_thread_count()); the result does not depend on their number.
Image<float> masked_gaussian_blur(const Image<float>& values, const Image<uint8_t>& mask, float sigma_pixels,
                                  unsigned threads = 0);

}  // namespace relievo
