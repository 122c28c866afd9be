// SurfaceDomain: the parameter domain (u, v) the pen-and-ink strokes are laid out in, as plain data: a
// (u, v) per triangle corner and a chart per triangle. Hatching lines are straight lines of one chart's
// domain (Winkenbach & Salesin 1996, §3.1).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

struct SurfaceDomain {
  /// #F × 3 per-corner (u, v); each chart scaled so that its uv area equals its 3D area (model units²),
  /// so one uv unit is about one model unit on the surface.
  std::vector<std::array<glm::vec2, 3>> corner_uv;
  std::vector<uint32_t> face_chart;  ///< #F chart index in [0, chart_count)
  uint32_t chart_count = 0;
  bool from_texcoords = false;  ///< the model's TEXCOORD_0 (true) or a computed parameterisation
};

/// The domain of a mesh (parameterize/parameterize.h): its first texture-coordinate set, cut into its uv
/// islands, where it has a usable one — the paper's iso-parametric lines exactly — else (or with
/// use_texcoords false) a computed parameterisation: disk charts mapped by LSCM. Either way each chart is
/// scaled to its 3D area. `warning` (when not null) receives one line when the texture coordinates are
/// missing or unusable and the domain was computed.
/// @throws InputError as compute_parameterization.
SurfaceDomain penink_domain(const Mesh& mesh, std::string* warning, bool use_texcoords = true);

}  // namespace relievo
