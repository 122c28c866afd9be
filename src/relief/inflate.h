// inflate: lifts a spine mesh into a volumetric stroke (volumetric-strokes.txt §2.3.3, Fig. 8; Teddy's
// elevation). Each spine vertex rises to ratio × its mean distance to the boundary vertices joined to it;
// spine dips are raised (Figs. 9–10); every spine→boundary edge is split into `profile_samples` points on
// a quarter-ellipse (or, optionally, the surface follows a Poisson profile); the outline stays at z = 0;
// each vertex takes the colour of the stroke under it; normals are angle-weighted.
#pragma once

#include <span>

#include "relief/footprint.h"
#include "relief/spine.h"
#include "relief/stroke_mesh.h"

namespace relievo {

enum class Profile {
  ellipse,  ///< z = h·√(1 − t²) along each spine→boundary edge, t = 0 at the spine, 1 at the outline
  poisson,  ///< z = ratio·√f with ∇²f = −4 inside the outline, f = 0 on it (smooth crests, Monster Mash
            ///< style; a disc of radius R peaks at ratio·R as with the ellipse)
};

struct InflateParams {
  float height_ratio = 0.0f;  ///< z per unit of spine-to-boundary distance; ≤ 0 = height_ratio(Style::oil)
  int profile_samples = 5;    ///< points inserted on each spine→boundary edge (≥ 0)
  Profile profile = Profile::ellipse;
  bool fix_jags = true;  ///< raise spine vertices lower than all their spine neighbours
  bool normals = true;  ///< compute normals (false leaves them empty, for callers that smooth next)
};

struct InflateReport {
  size_t spine_vertices = 0;
  size_t jags_fixed = 0;          ///< spine heights raised by the jag fix
  size_t poisson_iterations = 0;  ///< conjugate-gradient iterations (poisson profile)
  float height_max = 0.0f;        ///< relief units
};

struct InflateResult {
  StrokeMesh
      mesh;  ///< vertices: outline first (same indices as the spine mesh), then spine, then profile points
  InflateReport report;
};

/// @param spine       the subdivided mesh with its spine, relief space
/// @param footprints  the group's stroke footprints in relief space (see footprint_in_relief); empty →
///                    every vertex takes `fallback_color`. Otherwise mesh.footprint_of records the
///                    footprint under each vertex (the one its colour comes from).
/// @param shape       the footprints' shape, for the colour look-up
InflateResult inflate(const SpineMesh& spine, std::span<const Footprint> footprints, glm::vec3 fallback_color,
                      const InflateParams& params = {}, FootprintShape shape = FootprintShape::capsule);

/// A pixel-space footprint moved to relief space (x / W, (H − y) / W; lengths / W).
Footprint footprint_in_relief(const Footprint& pixels, int canvas_width, int canvas_height);

}  // namespace relievo
