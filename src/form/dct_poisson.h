// dct_poisson: the exact solution of the 5-point Poisson equation on a whole rectangle with Neumann
// (reflecting) boundaries, by the discrete cosine transform (FFTW's REDFT10 / REDFT01).
#pragma once

#include <memory>

#include "core/image.h"

namespace relievo {

/// Solves A u = b on the W×H grid, (A u)_p = Σ_{q ~ p} (u_p − u_q) over the 4-neighbours inside the grid.
/// The cosines cos(π k (i + ½) / W) · cos(π l (j + ½) / H) are A's eigenvectors with eigenvalues
/// 4 − 2 cos(π k / W) − 2 cos(π l / H), so one DCT-II, a division and one DCT-III solve it. A is singular
/// (constants); the constant part of b is ignored (b is assumed to sum to 0, as a divergence does) and u
/// has mean 0.
/// @throws Error when FFTW cannot plan the transforms.
Image<float> solve_neumann_dct(const Image<float>& b);

/// The same solve repeated: keeps the FFTW buffer and plans (FFTW_ESTIMATE) of the last size between
/// calls. Not thread-safe; one per thread.
class NeumannDctSolver {
 public:
  NeumannDctSolver();
  ~NeumannDctSolver();
  NeumannDctSolver(NeumannDctSolver&&) noexcept;
  NeumannDctSolver& operator=(NeumannDctSolver&&) noexcept;

  /// As solve_neumann_dct, into `u` (resized and overwritten).
  void solve(const Image<float>& b, Image<float>* u);

 private:
  struct Plans;
  std::unique_ptr<Plans> plans_;
};

}  // namespace relievo
