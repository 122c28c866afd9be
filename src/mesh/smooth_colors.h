// smooth_colors: umbrella (uniform Laplacian) smoothing of the vertex colour field over the one-ring.
// The papers' artists blocked areas with a broad brush, then softened the edges; this is that softening.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

struct ColorSmoothingParams {
  int iterations = 1;                              ///< passes; 0 leaves the colours as they are
  float lambda = 0.5f;                             ///< step toward the neighbour mean per pass, in (0, 1]
  glm::bvec4 channels{true, false, false, false};  ///< which of R, G, B, A are smoothed (default: red only)
};

/// One pass: c ← c + λ (mean of the one-ring's colours − c), for all vertices at once (Jacobi), over
/// vertices welded by position, so copies of a vertex along a seam stay equal. With λ in (0, 1] each new
/// value lies between the old ones, so values stay in [0, 1].
/// @param mesh  positions, triangles and colours (#V)
/// @return #V colours
std::vector<glm::vec4> smooth_colors(const Mesh& mesh, const ColorSmoothingParams& params = {});

}  // namespace relievo
