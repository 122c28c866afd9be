// build_stroke_meshes: the whole relief-mesh stage — every group through outline → triangulate → spine →
// inflate → smooth — in parallel over groups, with a report of what was meshed, what was skipped and why,
// heights and per-stage timings.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "relief/inflate.h"
#include "relief/outline.h"
#include "relief/smooth.h"
#include "relief/spine.h"
#include "relief/stroke_mesh.h"
#include "relief/style.h"
#include "strokes/stroke.h"

namespace relievo {

struct ReliefParams {
  OutlineParams outline;  ///< its footprint shape is also the inflation's colour look-up shape
  SpineParams spine;
  InflateParams inflate;  ///< height_ratio ≤ 0 (the default) = height_ratio of the style given
  SmoothParams smooth;
  BrushMarks marks;  ///< the marks the tool leaves (bristles.h); handed to every mesh, applied by compose
  unsigned threads = 0;  ///< worker threads; 0 = all cores. The result does not depend on it.
};

/// Stage timings in milliseconds, each summed over all groups as the worker threads measured them (so
/// with several threads they can exceed the wall time).
struct MeshingTimes {
  double outline = 0.0, triangulate = 0.0, spine = 0.0, inflate = 0.0, smooth = 0.0;
  double wall = 0.0;  ///< wall time of the whole call
  /// Adds another's stage timings (not its wall time).
  void add_stages(const MeshingTimes& other) {
    outline += other.outline;
    triangulate += other.triangulate;
    spine += other.spine;
    inflate += other.inflate;
    smooth += other.smooth;
  }
};

struct MeshingReport {
  size_t groups = 0;  ///< groups given
  size_t meshed = 0;  ///< groups that produced at least one mesh
  size_t meshes = 0;  ///< meshes produced (a group whose outline has several pieces gives several)
  std::map<std::string, size_t> skipped;  ///< reason → count, over pieces (see kSkip*); a group counts as
                                          ///< skipped under its outline reason, a piece under its own
  size_t vertices = 0, triangles = 0;     ///< over all meshes
  size_t spine_vertices = 0;
  size_t outline_repairs = 0;  ///< OutlineReport::repairs summed
  size_t fan_retreats = 0, swaps = 0, smoothing_held_back = 0;
  float height_mean = 0.0f;   ///< area-weighted mean height over the meshes' footprints, relief units
  float height_max = 0.0f;    ///< relief units
  float height_ratio = 0.0f;  ///< the ratio used
  MeshingTimes ms;
  size_t skipped_total() const {
    size_t n = 0;
    for (const auto& [reason, count] : skipped) n += count;
    return n;
  }
};

struct MeshingResult {
  std::vector<StrokeMesh> meshes;  ///< in group order (pieces of a group in outline order); group = index
  MeshingReport report;
};

/// Skip reason (report key) when a finished mesh fails the cheap sanity check (non-finite or flipped).
inline constexpr const char* kSkipInvalidMesh = "invalid_mesh";

/// Meshes every group. Degenerate groups (bad indices, no valid stroke, too small, not simple,
/// untriangulable) are skipped and counted, never thrown. Identical output for any thread count.
/// @param strokes  the stroke list, pixels (origin top-left)
/// @param groups   groups of stroke indices (Group::weight becomes StrokeMesh::weight)
/// @param style    gives the inflation's height ratio when params.inflate.height_ratio ≤ 0
/// @throws InputError when the canvas size is not positive.
MeshingResult build_stroke_meshes(const std::vector<Stroke>& strokes, const std::vector<Group>& groups,
                                  int canvas_width, int canvas_height, const ReliefParams& params = {},
                                  Style style = Style::oil);

/// One polygon (relief space) through triangulate → spine → inflate → smooth → normals; colours from the
/// relief-space footprints (or fallback_color); params.inflate.height_ratio ≤ 0 inflates at oil's ratio. Returns false with `skip_reason` set when it cannot be
/// meshed. `times` (may be null) accumulates the stage timings.
bool mesh_polygon(const Polygon& polygon, std::span<const Footprint> relief_footprints,
                  glm::vec3 fallback_color, const ReliefParams& params, StrokeMesh* out,
                  std::string* skip_reason, MeshingTimes* times = nullptr, MeshingReport* counts = nullptr);

}  // namespace relievo
