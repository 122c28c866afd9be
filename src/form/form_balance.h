// form_balance: evens out, on the form base, the strokes' own low-frequency thickness, so that the
// finished relief (base + strokes) rises where the model comes nearer and not where the strokes are
// larger.
//
// Why: a stroke's height grows with its width (Teddy inflation), and strokes are finer where the detail
// paint is red, so the paint is thinner on the detailed parts — often the nearest ones (a face, a head).
// Seen past single strokes, that thickness variation competes with the form and can invert it. A sculptor
// models the strokes onto the form; here the base under thick paint is lowered and the base under thin
// paint raised by the local thickness's departure from its mean, so the sum keeps the form's shape while
// every stroke keeps its own height above the base (Table 3's statistics are the strokes', unchanged).
//
// Method:
//   1. Paint thickness T: every stroke triangle's volume above the canvas (xy area × mean own height) is
//      added to the cell of a grid `coarsening` times coarser than the canvas under its centroid; divided
//      by the cell's covered area it is the mean thickness of the paint there. T is that, Gaussian
//      averaged (σ = radius canvas widths, past single strokes) over the covered cells only (normalised
//      convolution), and T̄ its mean over the covered pixels.
//   2. Balanced base b' = max(0, b + amount · w · (T̄ − T)), T bilinear at the pixel centre, with w =
//      min(1, b / (ramp · max b)) fading the correction out towards the rim so the silhouette stays at 0
//      (no cliff where the base meets the background).
//   3. b' is rescaled so its maximum is the form's depth again.
#pragma once

#include <cstdint>
#include <span>

#include "core/image.h"
#include "relief/stroke_mesh.h"

namespace relievo {

struct FormBalanceParams {
  float amount = 1.0f;    ///< share of the thickness departure the base takes out, [0, 1]; 0 = off
  float radius = 0.02f;   ///< σ of the thickness average, canvas widths, > 0 (a few stroke widths)
  float ramp = 0.2f;      ///< share of the base's maximum over which the correction fades in from the
                          ///< rim, (0, 1]
  int coarsening = 4;     ///< canvas pixels per thickness-grid cell side, >= 1
  float depth = 0.0f;     ///< the base's maximum after balancing, relief units; <= 0 keeps the
                          ///< balanced field's own maximum
};

struct FormBalanceReport {
  float mean_thickness = 0.0f;  ///< T̄, relief units
  float min_thickness = 0.0f;   ///< the smallest T over the covered pixels, relief units
  float max_thickness = 0.0f;   ///< the largest T over the covered pixels, relief units
  double ms = 0.0;              ///< wall time
};

/// Balances the form base `base` (W×H, relief units, the canvas-sized form_base height) under `meshes`
/// (relief space: x right, y up, canvas width = 1; z the stroke's own height above the canvas) in place.
/// Nothing changes when amount is 0, no mesh has volume, or the base is zero everywhere.
/// @param covered  W×H, non-zero where the model covers the canvas pixel
/// @throws InputError when the sizes differ or are zero, or a parameter is outside its range.
FormBalanceReport balance_form(std::span<const StrokeMesh> meshes, const Image<uint8_t>& covered,
                               const FormBalanceParams& params, Image<float>* base);

}  // namespace relievo
