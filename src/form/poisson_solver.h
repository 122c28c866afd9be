// poisson_solver: the least-squares integral of a gradient field over the covered pixels of a grid, with
// height 0 on the background — the integration step of the form base.
//
// Problem: minimise Σ over the grid's edges (h_q − h_p − g_pq)² with h = 0 on uncovered pixels; edges
// leaving the grid do not exist (the canvas frame is a free, Neumann boundary: a model cut off by the
// frame is not pulled down there). Its normal equations are the 5-point Poisson equation
//     A h = b,  (A h)_p = Σ_{q ~ p} (h_p − h_q),  b_p = Σ_{q ~ p} g_{q→p}  (= −div g),
// over the covered pixels p, where uncovered neighbours q count with h_q = 0 (Dirichlet zero at the
// silhouette: the rim of the relief meets the background at 0). A is symmetric positive definite as soon
// as one pixel is uncovered.
//
// Solver:
//   1. Initial guess (dct_poisson.h): the same least-squares problem on the whole rectangle — the masked
//      field is zero off the model, so its divergence is too — solved by one DCT-II / DCT-III pair
//      (FFTW) on the grid two times coarser per side (b summed over 2×2 blocks, the solution bilinearly
//      interpolated back), a quarter of the transform's cost; the fine detail it lacks is what the
//      multigrid smoother removes first. That solution is right up to a harmonic correction fixed by the
//      background; shifting it so the mean over the ring of background pixels around the model is 0
//      takes out the largest part, the constant one. Grids with a side under 64 pixels take the guess on
//      the pixel grid itself.
//   2. Conjugate gradients on the Dirichlet system, preconditioned by one symmetric geometric multigrid
//      V-cycle (red-black Gauss-Seidel, 2×2 cell-centred coarsening where a coarse cell is active when
//      all of its pixels are covered, piecewise-constant transfers, rediscretised coarse operators).
//      The V-cycle removes the smooth error that the boundary correction is made of in a few iterations,
//      whatever the shape of the covered region; the DCT guess leaves little for it to remove.
//   When no pixel is uncovered the system is singular (pure Neumann): the DCT solution on the pixel grid is
//   then exact and is returned shifted so its minimum is 0.
#pragma once

#include <cstdint>
#include <memory>

#include "core/image.h"

namespace relievo {

struct PoissonParams {
  float tolerance = 1e-3f;  ///< stop when ‖b − A h‖ <= tolerance · ‖b‖, > 0
  int max_iterations = 60;  ///< conjugate-gradient iterations at most, >= 1
};

struct PoissonReport {
  int iterations = 0;      ///< conjugate-gradient iterations run
  double residual = 0.0;   ///< final ‖b − A h‖ / ‖b‖ (0 for b = 0)
  bool converged = false;  ///< residual <= tolerance
  double dct_ms = 0.0;     ///< initial guess
  double solve_ms = 0.0;   ///< hierarchy set-up and conjugate gradients
};

/// Integrates gradient fields one after another, keeping its working memory (DCT buffer and plans,
/// multigrid levels, conjugate-gradient vectors) between calls: re-solving at the same size (a viewer
/// following the camera) allocates nothing after the first solve. Not thread-safe; one per thread.
class PoissonSolver {
 public:
  PoissonSolver();
  ~PoissonSolver();
  PoissonSolver(PoissonSolver&&) noexcept;
  PoissonSolver& operator=(PoissonSolver&&) noexcept;

  /// As integrate_gradients, into `height` (resized and overwritten).
  void integrate(const Image<float>& gx, const Image<float>& gy, const Image<uint8_t>& covered,
                 const PoissonParams& params, Image<float>* height, PoissonReport* report = nullptr);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

/// Integrates the edge gradients gx, gy (W×H, gx(i, j) = desired h(i+1, j) − h(i, j), gy(i, j) = desired
/// h(i, j+1) − h(i, j); values on edges touching an uncovered pixel and on edges leaving the grid are
/// ignored) over the covered pixels. Returns W×H heights, exactly 0 on uncovered pixels.
/// @param covered  W×H, non-zero = unknown height; zero = background (h = 0)
/// @throws InputError when the sizes differ or are zero; Error when FFTW cannot plan the transforms.
Image<float> integrate_gradients(const Image<float>& gx, const Image<float>& gy,
                                 const Image<uint8_t>& covered, const PoissonParams& params = {},
                                 PoissonReport* report = nullptr);

}  // namespace relievo
