// prune_branches: the pruning half of the spine construction — which CDT triangles are merged into fan
// regions (Teddy's semicircle test from every T triangle) and where each fan is centred. Internal to
// spine(); exposed for its tests.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "relief/flat_mesh.h"
#include "relief/spine.h"

namespace relievo {

enum class FanCentre : uint8_t {
  edge_midpoint,      ///< the midpoint of the region's open edge (face, edge), shared with the neighbour
  junction_centroid,  ///< the centroid of the J triangle `face`, which the region contains
  interior_point,     ///< a point strictly inside the region, `centre`: the region is a whole polygon
};

struct FanRegion {
  FanCentre kind = FanCentre::edge_midpoint;
  uint32_t face = 0;  ///< see FanCentre
  int edge = 0;       ///< edge_midpoint: the open edge of `face` the fan is centred on
  glm::vec2 centre{0.0f};
  std::vector<uint32_t> faces;  ///< the region's CDT triangles
};

struct Pruning {
  std::vector<int32_t> region_of;  ///< per CDT triangle: its region, or -1 when it is subdivided on its own
  std::vector<FanRegion> regions;
};

/// Grows a region from every T triangle (in index order) by the semicircle test and fans it; every fan
/// is checked to be star-shaped from its centre (each triangle counter-clockwise with sin(angle) above
/// params.min_fan_sine, angles summing to π or 2π) and shrunk until it is. Counts go to `report`.
Pruning prune_branches(const FlatMesh& mesh, const SpineParams& params, SpineReport* report);

/// The edge of triangle g that is edge k of its neighbour f (g = mesh.neighbors[f][k]).
int twin_edge(const FlatMesh& mesh, uint32_t f, int k);

}  // namespace relievo
