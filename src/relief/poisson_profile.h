// poisson_profile: a smooth inflation profile beyond the paper (as Monster Mash does) — solve ∇²f = −4
// inside the outline with f = 0 on it (linear finite elements, cotangent stiffness, lumped mass,
// Jacobi-preconditioned conjugate gradients) and take √f, so a disc of radius R becomes a hemisphere of
// height R.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

struct PoissonProfile {
  std::vector<float> height;  ///< #V √f, 0 on the boundary
  size_t iterations = 0;      ///< conjugate-gradient iterations
  bool converged = false;     ///< relative residual below the tolerance
};

/// @param positions  #V, only x and y are used
/// @param triangles  #F counter-clockwise
/// @param fixed      #V, non-zero = boundary (f = 0)
PoissonProfile poisson_profile(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                               std::span<const uint8_t> fixed, double tolerance = 1e-7,
                               size_t max_iterations = 2000);

}  // namespace relievo
