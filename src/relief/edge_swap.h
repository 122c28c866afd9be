// swap_edges: improves a spine mesh by edge swaps (after Lee et al., as the core paper's §2.3.2 applies
// them after subdivision). The outline and the spine stay fixed; a swap is made only where it keeps every
// triangle joining a spine and a boundary vertex (the new edge runs spine→boundary), keeps the quad convex,
// and satisfies the Delaunay criterion in the plane — so swaps remove the skinny triangles subdivision
// leaves and make each spine vertex join the boundary vertices nearest to it.
#pragma once

#include <cstddef>

#include "relief/spine.h"

namespace relievo {

/// Swaps edges of `mesh` (triangles and opposite are updated in place) until no allowed swap improves it
/// or max_swaps is reached. Returns the number of swaps.
size_t swap_edges(SpineMesh* mesh, size_t max_swaps);

/// Fills mesh->opposite from mesh->triangles (half-edges of a manifold triangulation).
void link_half_edges(SpineMesh* mesh);

}  // namespace relievo
