// form_base: the bas-relief "form" of a model, computed from its canvas — a smooth height field over the
// covered pixels that follows the model's shape, on which the strokes of a relief style are laid.
//
// Method (gradient-domain bas-relief, Weyrich et al. 2007 "Digital bas-relief from 3D scenes"):
//   1. Depth gradients (gradient_field.h): forward differences of the nearness between 4-neighbouring
//      covered pixels, as relative slopes. Occlusion steps — a relative depth jump above
//      step_threshold, a change of object id, the edge between a covered pixel and the background —
//      get gradient zero, so the form has no cliffs: a box in front of a wall meets the wall.
//   2. Compression of the gradient magnitudes: g' = g / |g| · (1/α) · log(1 + α |g|); α = 0: none.
//   3. Optional unsharp masking of the compressed field (Kerber et al. 2009), to keep small features
//      that the compression flattens: g'' = g' + amount · (g' − G_σ * g').
//   4. Least-squares integration: the height h minimising Σ over edges (h_q − h_p − g_pq)², with h = 0 on
//      the background, i.e. the Poisson equation ∇²h = div g with Dirichlet zero on the uncovered
//      pixels (poisson_solver.h: DCT initial guess, multigrid-preconditioned conjugate gradients).
//   5. Negative heights (a surface farther than its own rim, e.g. the floor of a bowl) are clamped to 0,
//      and the field is scaled so that its maximum is `depth`.
// A canvas wider than max_solve_width is first reduced by f×f blocks (each block covered when any of its
// pixels is; its object id and depth those of its nearest pixel's surface: the mean depth of the block's
// pixels of that id within the step threshold of the nearest), steps 1–5 run on the reduced grid, and the
// height is interpolated back bilinearly onto the canvas's covered pixels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "canvas/canvas.h"
#include "core/image.h"
#include "form/gradient_field.h"
#include "form/poisson_solver.h"

namespace relievo {

/// Whether a relief stands on a form base.
enum class FormMode {
  none,   ///< no form: the base is zero everywhere (a flat plaque, as oil paint on a canvas)
  depth,  ///< the form integrated from the compressed depth gradients
};

struct FormParams {
  FormMode mode = FormMode::depth;  ///< none: zero base, nothing is computed
  float depth = 0.12f;              ///< height of the form's highest point, in relief units (fraction of the
                                    ///< canvas width, as every relief height; × canvas width = pixels), >= 0
  float compression = 1.0f;       ///< α of g' = g/|g| · log(1 + α|g|) / α, applied to the pixel gradient
                                  ///< g in relative slope units (gradient_field.h: depth change relative
                                  ///< to the model's mean depth, per canvas width). Larger α flattens steep
                                  ///< parts more; 0 = no compression (the form is then proportional to the
                                  ///< nearness above the rim). >= 0
  float step_threshold = 0.05f;   ///< relative depth jump |d_a − d_b| / min(d_a, d_b) between 4-neighbours
                                  ///< that is an occlusion step (as the canvas's depth_discontinuity), > 0
  float unsharp_amount = 0.0f;    ///< unsharp-masking gain on the compressed gradients; 0 = off, >= 0
  float unsharp_radius = 0.004f;  ///< σ of the unsharp mask's Gaussian, fraction of the canvas width, > 0
  float tolerance = 1e-3f;        ///< solver stop: residual norm relative to the right-hand side's, > 0;
                                  ///< the heights then typically lie within ~10⁻⁴ · depth of a fully
                                  ///< converged solve
  int max_iterations = 60;        ///< solver stop: conjugate-gradient iterations, >= 1
  int max_solve_width = 512;      ///< the widest grid the base is solved on: a wider canvas is reduced by
                                  ///< f×f blocks (f the smallest power of two that brings it within this
                                  ///< width), solved there and interpolated back bilinearly — the form is
                                  ///< smooth by construction, so this costs no visible detail and keeps the
                                  ///< form the same at every canvas size. >= 16
  float balance = 1.0f;           ///< once the strokes are made, the share of their low-frequency thickness
                                  ///< departure the base takes out (form_balance.h), [0, 1]; 0 = off
  float balance_radius = 0.02f;   ///< σ of that thickness average, fraction of the canvas width, > 0
};

/// Diagnostics of one form computation.
struct FormReport {
  size_t covered_pixels = 0;  ///< pixels showing the model
  size_t step_edges = 0;      ///< edges between covered pixels cut as occlusion steps
  size_t clamped_pixels = 0;  ///< covered pixels whose integrated height was below 0 (by more than 10⁻⁴
                              ///< of the maximum, i.e. beyond solver noise), set to 0
  int iterations = 0;         ///< conjugate-gradient iterations
  double residual = 0.0;      ///< final residual norm relative to the right-hand side's
  bool converged = false;     ///< residual <= tolerance (also true when there was nothing to solve)
  float raw_max = 0.0f;       ///< maximum of the integrated height before scaling, in relative depth units
                              ///< (fraction of the mean view depth)
  float max_height = 0.0f;    ///< maximum of the result, relief units (= depth unless the form is flat)
  int solve_factor = 1;       ///< canvas pixels per solve-grid pixel side (see max_solve_width)
  double gradient_ms = 0.0;   ///< gradients, compression and unsharp masking
  double dct_ms = 0.0;        ///< DCT initial guess
  double solve_ms = 0.0;      ///< preconditioned conjugate gradients
  double total_ms = 0.0;      ///< the whole call
};

struct FormResult {
  Image<float> height;  ///< W×H form height, relief units; 0 on the background
  FormReport report;
};

/// The form base of a canvas.
/// @param depth      W×H view depth (camera units, > 0 and finite on covered pixels; ignored elsewhere)
/// @param object_id  W×H object index; negative (kBackground) = not covered
/// @throws InputError when the sizes differ or are zero, when a covered pixel's depth is NaN, infinite or
///         not positive, or when a parameter is outside the range given in FormParams.
FormResult form_base(const Image<float>& depth, const Image<int32_t>& object_id,
                     const FormParams& params = {});

/// The same from a canvas's depth and object_id layers.
inline FormResult form_base(const Canvas& canvas, const FormParams& params = {}) {
  return form_base(canvas.depth, canvas.object_id, params);
}

/// Computes form bases one after another, keeping its working memory (gradient field, coverage, solver)
/// between calls: re-computing at the same size (a viewer following the camera) allocates nothing after
/// the first call. Not thread-safe; one per thread.
class FormBuilder {
 public:
  /// As form_base, into `result` (its height is resized and overwritten).
  void build(const Image<float>& depth, const Image<int32_t>& object_id, const FormParams& params,
             FormResult* result);

 private:
  GradientField field_;
  Image<uint8_t> covered_;
  Image<float> small_depth_, small_height_;  // the reduced grid when the canvas is wider than the solve
  Image<int32_t> small_id_;
  PoissonSolver solver_;
};

/// The default form of a style (named as relief/style.h spells it): clay 0.12, bronze 0.11, stone 0.10
/// (depth in relief units), oil: mode none. Other fields keep FormParams' defaults.
/// @throws UsageError for an unknown name.
FormParams form_defaults(std::string_view style);

}  // namespace relievo
