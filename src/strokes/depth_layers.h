// depth_layers: the depth part of the painter's order (adaptive-stylization §4.1.2.3's stroke *depth*:
// "the depth of the pixel it lies on"). Groups are binned by their canvas depth into layers; farther
// layers are painted first, so strokes of nearer surfaces lie over farther ones, and within a layer the
// weight order (outside in) stands.
#pragma once

#include <vector>

#include "strokes/stroke.h"

namespace relievo {

/// Sets every group's depth (the mean of its members' Stroke::depth) and layer: the groups' depth range
/// cut into `layers` equal bins, 0 = the farthest. layers ≤ 1 puts every group in layer 0.
/// Groups with bad stroke indices keep depth 0 and layer 0.
void assign_depth_layers(const std::vector<Stroke>& strokes, std::vector<Group>* groups, int layers);

}  // namespace relievo
