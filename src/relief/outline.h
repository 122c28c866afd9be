// outline_group: the outline of one stroke group (volumetric-strokes.txt §2.3.1, Fig. 5) — the union of
// its strokes' footprints, closed by a disc, traced with sub-pixel marching squares, simplified
// (Douglas–Peucker) and resampled to an even edge length — as polygons with holes in relief space.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "relief/footprint.h"
#include "relief/polygon.h"
#include "strokes/stroke.h"

namespace relievo {

struct OutlineParams {
  FootprintShape shape = FootprintShape::capsule;  ///< stroke footprint shape
  float min_width_px = 1.0f;       ///< footprints narrower than this (pixels) are widened to it
  float closing_radius_px = 2.0f;  ///< disc radius of the morphological closing, pixels; 0 = none
  float cell_px = 0.0f;            ///< mask cell size, pixels; 0 = auto: mean footprint width / 4,
                                   ///< within [1/8, 1] px (the field is an exact signed distance, so
                                   ///< the traced outline is accurate well below a cell)
  int max_mask_side = 512;         ///< the cell grows so the mask's longer side has at most this many cells
  float simplify_px = 0.15f;       ///< Douglas–Peucker tolerance, pixels
  float edge_length_px = 0.0f;     ///< target outline edge length, pixels; 0 = auto: 0.35 × the median
                                   ///< footprint width, within [0.75, 4] px
  int min_loop_points = 8;         ///< every resampled loop keeps at least this many points
  int max_polygon_points = 2000;   ///< the edge length grows so a polygon has at most this many points
  float min_area_px = 2.0f;        ///< pieces of outline enclosing less (pixels²) are dropped
  float min_hole_area_px = 2.0f;   ///< holes enclosing less (pixels²) are filled
};

struct OutlineReport {
  size_t footprints = 0;                ///< strokes rasterised
  size_t invalid_strokes = 0;           ///< strokes ignored (non-finite or zero size)
  size_t pieces = 0;                    ///< outer loops traced
  size_t dropped_pieces = 0;            ///< outer loops below min_area_px
  size_t holes = 0;                     ///< holes kept
  size_t filled_holes = 0;              ///< holes below min_hole_area_px
  size_t repairs = 0;                   ///< resamplings retried at a finer edge length (or replaced by the
                                        ///< simplified loop) to keep a polygon simple
  size_t unrepairable = 0;              ///< pieces dropped because no repair made them simple
  int mask_width = 0, mask_height = 0;  ///< cells
  float cell_px = 0.0f;                 ///< the cell size used
  float edge_length_px = 0.0f;          ///< the target edge length used
};

/// The outline of a group.
struct Outline {
  std::vector<Polygon> polygons;      ///< one per connected piece (usually one), relief space
  std::vector<Footprint> footprints;  ///< the group's footprints, pixels (for colour look-ups)
  std::string skip_reason;            ///< empty when polygons is not empty; else why (see kSkip*)
  OutlineReport report;
};

/// Skip reasons of outline_group (also used as report keys).
inline constexpr const char* kSkipBadStrokeIndex = "bad_stroke_index";  ///< an index past the stroke list
inline constexpr const char* kSkipEmptyGroup = "empty_group";           ///< no stroke with a footprint
inline constexpr const char* kSkipTooSmall = "too_small";               ///< every piece below min_area_px
inline constexpr const char* kSkipNotSimple = "not_simple";             ///< no repair made it simple

/// Converts a canvas pixel position (origin top-left, y down) to relief space (x / W, (H − y) / W).
inline glm::vec2 pixel_to_relief(glm::vec2 p, int canvas_width, int canvas_height) {
  return {p.x / float(canvas_width), (float(canvas_height) - p.y) / float(canvas_width)};
}
inline glm::vec2 relief_to_pixel(glm::vec2 r, int canvas_width, int canvas_height) {
  return {r.x * float(canvas_width), float(canvas_height) - r.y * float(canvas_width)};
}

/// Outlines the union of `footprints` (pixels) as outline_group does for a group's strokes: the closing,
/// the trace, the simplification and resampling, the repairs. Lines of ink enter here (one capsule per
/// centreline segment). Empty footprints give kSkipEmptyGroup; the footprints come back in the result.
/// @throws InputError when the canvas size is not positive.
Outline outline_footprints(std::vector<Footprint> footprints, int canvas_width, int canvas_height,
                           const OutlineParams& params = {});

/// Outlines one group. Never throws for degenerate groups: they come back with a skip_reason.
/// @param strokes  the whole stroke list (group.strokes index into it), pixels
/// @param canvas_width, canvas_height  canvas size in pixels (> 0)
/// @throws InputError when the canvas size is not positive.
Outline outline_group(std::span<const Stroke> strokes, const Group& group, int canvas_width,
                      int canvas_height, const OutlineParams& params = {});

}  // namespace relievo
