// Filler ribs: where two neighbouring ribs of a fishbone diverge (the maximum-curvature lines fan out
// from a singularity of the field), the gap between them grows beyond what one stroke's tone can cover.
// An engraver starts a new line in the middle of such a gap; here the gap between ribs i and i + 1 gets,
// where their vertices k lie more than two rib spacings apart, a filler rib through the midpoints of
// vertex k, and the two halves are filled again in turn (up to `depth` levels), so the local line
// distance stays between one and two spacings however far the ribs spread.
#pragma once

#include <vector>

#include "lineart/fishbone.h"

namespace relievo {

struct FillerParams {
  float spacing = 5.0f;  ///< rib distance, pixels; a filler starts where a gap exceeds twice this
  int depth = 3;         ///< filler levels (1: one filler per wide gap; 0: none)
  int min_vertices = 4;  ///< shorter runs of wide gap get no filler
};

/// The filler ribs of a fishbone's ribs (in backbone order), each as an origin plus forward vertices
/// (a polyline; the side it came from does not matter), cut where it leaves `domain`. Deterministic.
std::vector<Rib> filler_ribs(const std::vector<Rib>& ribs, const TraceDomain& domain, const FillerParams& params);

}  // namespace relievo
