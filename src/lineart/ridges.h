// engrave_ridges: the engraved relief of a line drawing — every visible piece of black ink (the pieces of
// vector/plotter.h's visible_black) raised into a ridge through the relief path shared with the painted
// strokes: the piece's outline as a polygon with holes (relief/outline.h's outline_footprints over one
// capsule per centreline segment, so a closed loop of ink keeps its hole), then the constrained Delaunay
// triangulation, the spine, the inflation and the smoothing (relief/build_meshes.h's mesh_polygon). One
// piece is one work item; the pieces run in parallel and the result does not depend on the thread count.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "relief/build_meshes.h"
#include "relief/stroke_mesh.h"
#include "vector/drawing.h"

namespace relievo {

struct RidgeParams {
  /// Crest height of a ridge one hatch spacing wide, canvas widths. A ridge rises in proportion to its
  /// width, as a V-shaped burin cuts deeper where it cuts wider (inflate's height ratio 2·height/spacing).
  float ridge_height = 0.004f;
  float spacing = 0.005f;     ///< the hatch spacing, canvas widths (LineartParams::spacing), > 0
  glm::vec3 color{1.0f};      ///< linear RGB of every ridge vertex
  float min_width_px = 1.0f;  ///< ink narrower than this (pixels) is widened to it
  /// Outline edge length in units of the piece's median width (within [0.75, 8] px): a ridge a few
  /// pixels wide needs no finer outline along its length than across it.
  float edge_widths = 1.5f;
  int profile_samples = 1;   ///< points on each spine→boundary edge (a ridge's flank is short)
  int max_mask_side = 2048;  ///< outline mask cells along a piece's longer side at most
  int smooth_iterations = SmoothParams{}.iterations;  ///< umbrella passes on every ridge
  unsigned threads = 0;                               ///< worker threads; 0 = all cores
};

/// Ranges of the user-facing fields: ridge_height [0.0001, 0.05], spacing (0, 0.1].
/// @throws InputError naming the field and its range.
void validate(const RidgeParams& params);

struct RidgeReport {
  size_t pieces = 0;  ///< ink pieces given
  size_t ridges = 0;  ///< meshes made (a piece whose outline falls apart gives one per part)
  std::map<std::string, size_t> skipped;  ///< reason → count (relief/outline.h, build_meshes.h kSkip*)
  size_t holes = 0;                       ///< holes kept in the outlines
  size_t vertices = 0, triangles = 0;     ///< over all ridges
  float height_ratio = 0.0f;              ///< the inflation's ratio used
  float height_max = 0.0f;                ///< highest ridge vertex, canvas widths
  MeshingTimes ms;  ///< per-stage sums over the pieces (outline, triangulate, …) and the wall time
};

struct Ridges {
  std::vector<StrokeMesh> meshes;  ///< relief space; in piece order (StrokeMesh::group = piece index)
  RidgeReport report;
};

/// Raises every piece of `pieces` (canvas pixels, origin top-left, as visible_black gives them) on a
/// canvas of width × height pixels. Pieces that cannot be meshed (too small, not simple, untriangulable)
/// are skipped and counted, never thrown.
/// @throws InputError for parameters out of range or a canvas that is not positive.
Ridges engrave_ridges(const std::vector<StrokePath>& pieces, int width, int height,
                      const RidgeParams& params = {});

}  // namespace relievo
