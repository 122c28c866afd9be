// group_shape: how elongated the stroke groups are — each group's extent along its principal axis
// (length) and across it (width), measured on points spread over its strokes' footprints.
#pragma once

#include <cstddef>
#include <vector>

#include "strokes/stroke.h"

namespace relievo {

struct GroupShape {
  float length = 0.0f;  ///< pixels: extent along the principal axis of the group's footprint points
  float width = 0.0f;   ///< pixels: extent across it
  float aspect() const { return width > 0.0f ? length / width : 0.0f; }
};

struct GroupShapeStats {
  size_t groups = 0;
  float median_length = 0.0f;  ///< canvas widths
  float median_width = 0.0f;   ///< canvas widths
  float median_aspect = 0.0f;
};

/// The shape of one group: the centre lines of its strokes (Stroke::path, or the straight segment) offset
/// by ± half the width across them, the principal axis of those points, and their extents along and
/// across it. Bad stroke indices are ignored; an empty group has length and width 0.
GroupShape group_shape(const std::vector<Stroke>& strokes, const Group& group);

/// The medians of group_shape over the groups, lengths in canvas widths (pixels / canvas_width).
GroupShapeStats group_shape_stats(const std::vector<Stroke>& strokes, const std::vector<Group>& groups,
                                  int canvas_width);

}  // namespace relievo
