// merge_strokes: clusters strokes into groups (volumetric strokes) by the weight-ordered golden-ratio
// window walk of volumetric-strokes.txt §2.2, Fig. 4.
#pragma once

#include <cstddef>
#include <vector>

#include "strokes/stroke.h"

namespace relievo {

struct MergeParams {
  float window_length = 24.0f;    ///< px: long side of the search window, along the centre stroke's direction; > 0
  float ratio = 1.618f;           ///< long side : short side of the window (the golden ratio); >= 1
  float angle_threshold = 20.0f;  ///< degrees in [0, 90]: largest angle between a member and the next one
  size_t max_group_size = 16;     ///< members per group at most; 0 = unlimited
  /// ≥ 1: how much more an offset across the centre's direction counts than one along it when the
  /// nearest candidate is chosen (1 = plain Euclidean nearest, the paper's rule); larger values grow
  /// groups along the strokes rather than sideways.
  float across_weight = 1.0f;
};

struct MergeReport {
  size_t groups = 0;
  size_t singletons = 0;      ///< groups of one stroke
  size_t largest = 0;         ///< members of the largest group
  double mean_size = 0.0;     ///< strokes per group
  double ms = 0.0;
};

struct MergeResult {
  std::vector<Group> groups;  ///< in creation order: by their first (heaviest) member's weight, descending
  MergeReport report;
};

/// The window of a centre stroke c: the rectangle centred on c.position with its long side
/// (window_length) along c.direction and its short side window_length / ratio.
///
/// Algorithm: strokes are taken in order of weight, descending (ties: lower index first). The heaviest
/// unchecked stroke starts a group; its window is the group's first window. At each step, among the
/// unchecked strokes of the same object whose position lies inside the current centre's window and whose
/// direction is within angle_threshold of the centre's (undirected), the nearest (ties: lower index)
/// is the candidate, distance measured as along² + (across_weight · across)² in the centre's frame. It joins the group and becomes the next centre if its own window overlaps the
/// first window; otherwise, or when there is no candidate, or the group has max_group_size members, the
/// group is closed. A uniform grid of cells window_length / 4 wide finds the strokes in a window, so the
/// cost is about linear in the number of strokes.
///
/// Properties: every stroke is in exactly one group; members share one object; consecutive members are
/// within the angle threshold and within the window of their predecessor; every member's window
/// overlaps the first member's window (so every member lies within window_length·√(1 + 1/ratio²) of the
/// first member). Deterministic.
///
/// Group fields: strokes in merge order; mean_color the members' mean colour; direction their
/// sign-blind mean direction (canonical sign, see canonical_axis); object; weight the first member's.
/// @throws InputError when the params are out of range or a stroke has a non-finite position or a NaN weight.
MergeResult merge_strokes(const std::vector<Stroke>& strokes, const MergeParams& params = {});

}  // namespace relievo
