// refine_contour: an active contour (Kass, Witkin & Terzopoulos, "Snakes: Active contour models", 1988)
// that moves a closed polygon onto the edges of a luminance image, as the paper's §4 finds the border of
// each portrait region from its template frame.
//
// Energy of the contour v_0 … v_{n−1} (closed, resampled to about `spacing` px between points):
//   E = Σ_i  α |d_i − d⁰_i|² + β |c_i − c⁰_i|²  −  P(v_i),
//   d_i = v_{i+1} − v_i (elasticity), c_i = v_{i+1} − 2 v_i + v_{i−1} (rigidity),
//   P = |∇(G_σ ∗ L)| / m, the gradient magnitude of the Gaussian-smoothed luminance, m the largest |∇P|
//   within reach of the contour (its bounding box grown by max_displacement and 6σ), so the image force
//   ∇P has length ≤ 1 there and κ reads in px per iteration. For σ ≥ 4 px the smoothing runs on a grid
//   of ⌊σ/2⌋-px block means with σ scaled alike, so a wide σ on a large picture stays cheap.
// d⁰, c⁰ are the starting contour's (rest_shape) or zero (KWT's original energy, whose elasticity shrinks
// a closed contour even where the image has no edge). The internal term is A(v − v⁰) with A the cyclic
// pentadiagonal matrix (β, −α − 4β, 2α + 6β, −α − 4β, β); each iteration solves the semi-implicit step
//   (A + γ I) v^{t+1} = γ v^t + κ ∇P(v^t) + A v⁰
// (A + γ I is symmetric positive definite: factored once per stage by Cholesky, keeping its envelope —
// two sub-diagonals and the two last rows the cyclic corners fill — so the factor and the two triangular
// solves per iteration and coordinate take O(n)). The luminance is smoothed at each σ of `sigmas` in turn,
// coarse to fine (KWT's scale-space continuation: a wide σ draws the contour in from afar, a narrow one
// settles it on the edge); between stages the points are re-spaced evenly where the image force has
// bunched them (steps unequal by more than 1.5 : 1).
#pragma once

#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "core/image.h"

namespace relievo {

struct SnakeParams {
  float alpha = 0.05f;  ///< elasticity α (≥ 0): weight of the change of the point-to-point steps
  float beta = 0.2f;    ///< rigidity β (≥ 0): weight of the change of the second differences
  float gamma = 1.0f;   ///< viscosity γ (> 0): inverse time step; larger moves less per iteration
  float kappa = 1.0f;   ///< image force weight κ (≥ 0): px per iteration at the strongest edge near
  std::vector<float> sigmas = {6.0f, 3.0f, 1.5f};  ///< smoothing σ per stage, px, each > 0
  int iterations = 150;                            ///< iterations per stage (≥ 0)
  float spacing = 3.0f;                            ///< px between contour points after resampling (> 0)
  int min_points = 12;     ///< the resampled contour has at least this many points (≥ 4)
  int max_points = 512;    ///< and at most this many (≥ min_points)
  bool rest_shape = true;  ///< measure the internal energy from the starting contour (see above)
  /// px: each point stays within this distance of its starting place (∞ = free).
  float max_displacement = std::numeric_limits<float>::infinity();
};

/// The contour after the snake settles: the polygon resampled (closed, evenly spaced along its length:
/// relief/polygon.h's resample_closed with spacing, min_points, max_points) and moved by
/// SnakeParams::iterations semi-implicit steps per σ. Points stay inside the image rectangle [0, width] × [0,
/// height]. On a flat image with rest_shape the result is the resampled start.
/// @param luminance  values in [0, 1], not empty
/// @param contour    closed polygon in image pixels (x right, y down), ≥ 3 finite points, not all equal
/// @throws InputError for an empty image, a degenerate contour or parameters outside their ranges.
std::vector<glm::vec2> refine_contour(const Image<float>& luminance, std::vector<glm::vec2> contour,
                                      const SnakeParams& params = {});

/// |∇(G_σ ∗ L)| by central differences (one-sided at the border), σ in px (0: no smoothing).
Image<float> smoothed_gradient_magnitude(const Image<float>& luminance, float sigma);

}  // namespace relievo
