// parameterize: the (u, v) parameter domain of a triangle mesh, the grid that pen-and-ink hatching runs
// along (Winkenbach & Salesin: strokes follow iso-parametric lines). Either the model's own texture
// coordinates, cut into their uv islands, or a computed atlas: the mesh cut into disk-like charts, each
// mapped by a free-boundary least-squares conformal map (LSCM).
//
// Units: every chart's uv is scaled so that its uv area equals its 3D area, so one uv unit is one model
// unit on average and a hatching spacing in model units means the same on every chart. Each chart's uv
// bounding box starts at (0, 0); charts overlap in uv (they are not packed), so a uv position means
// something only together with its chart. Charts are oriented counter-clockwise in uv (u right, v up,
// viewed from the side the face normals point to); a source chart that runs clockwise is mirrored in u.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// How a chart's uv was made.
enum class ChartMethod : uint8_t {
  texcoords,  ///< a uv island of the model's texture coordinates
  lscm,       ///< CGAL's least-squares conformal map (free boundary, two pinned boundary vertices)
  planar,     ///< projection onto the chart's area-weighted mean plane (a single face, or a failed solve)
  degenerate  ///< one zero-area triangle (or one that repeats a vertex): its projection, no area to match
};

/// One chart's figures.
struct ChartReport {
  uint32_t faces = 0;
  double area = 0.0;                  ///< 3D area (model units²) = its uv area after scaling
  ChartMethod method = ChartMethod::lscm;
  uint32_t flipped = 0;               ///< triangles with negative uv orientation (degenerate ones not counted)
  double mean_angle_distortion = 0.0; ///< degrees, mean |angle_uv − angle_3d| over its corners
  double mean_area_distortion = 1.0;  ///< area-weighted mean of max(r, 1/r) over its triangles
};

/// Diagnostics of a parameterisation. Angle distortion: |angle_uv − angle_3d| per triangle corner, in
/// degrees. Area distortion per triangle: max(r, 1/r) with r = uv area / 3D area (1 = none); the mean is
/// weighted by 3D area. Zero-area triangles are left out of every measure.
struct ParameterizationReport {
  bool from_texcoords = false;          ///< true: the model's texture coordinates; false: computed
  uint32_t lscm_charts = 0;             ///< charts mapped by LSCM
  uint32_t planar_charts = 0;           ///< charts that fell back to a planar projection
  uint32_t charts_split = 0;            ///< cuts of charts that were no disk, folded or distorted areas too much
  uint32_t faces_left_out = 0;          ///< zero-area triangles, each a one-face `degenerate` chart
  uint32_t flipped_faces = 0;           ///< sum of the charts' flips
  double mean_angle_distortion = 0.0;   ///< degrees, over every corner
  double max_angle_distortion = 0.0;    ///< degrees
  double mean_area_distortion = 1.0;    ///< area-weighted mean of max(r, 1/r)
  double max_area_distortion = 1.0;
  std::vector<ChartReport> charts;      ///< per chart, indexed like face_chart
};

/// A parameter domain: a (u, v) per triangle corner, grouped into charts.
struct Parameterization {
  std::vector<std::array<glm::vec2, 3>> corner_uv;  ///< #F × 3: face f's corner k at [f][k] (model units)
  std::vector<uint32_t> face_chart;                 ///< #F chart index of each face, < chart_count
  uint32_t chart_count = 0;
  ParameterizationReport report;
};

/// Chart growing and acceptance limits for the computed parameterisation.
struct ParameterizeParams {
  /// A chart grows while each face's normal stays within this angle (degrees, (0, 90]) of the chart's
  /// area-weighted mean normal: the flatter the charts, the lower the distortion and the more seams.
  double max_normal_angle = 60.0;
  uint32_t max_chart_faces = 20000;  ///< face budget of one chart (≥ 1)
  /// Charts smaller than this are dissolved into their neighbours where the disk rule and a cone half as
  /// wide again allow (the leftovers of growing, often single faces, would each hatch their own way).
  uint32_t min_chart_faces = 16;
  /// Edges whose dihedral angle exceeds this (degrees) are seams, so creases bound charts (180 = none).
  double feature_angle = 60.0;
  /// A chart's map is accepted when at most this share of its triangles is flipped; else it is split (or
  /// projected when it is down to one face).
  double max_flipped_share = 0.0;
  /// A chart's map is accepted when its area distortion (area-weighted mean of max(r, 1/r), r = uv area /
  /// 3D area after scaling) is at most this (≥ 1); else it is split: conformal maps of large curved charts
  /// shrink their far ends, which would crowd the hatching there.
  double max_area_distortion = 1.5;
  /// Texture coordinates are refused when more than this share of the (3D non-degenerate) triangles has
  /// zero uv area (a uv height below 1e-4 of the triangle's longest uv side).
  double max_zero_uv_share = 0.05;
  /// Computed charts are turned in uv so that this model direction (its part along the surface) runs
  /// along +v on average over the chart: iso-v lines then run across it (horizontal for the default
  /// +y up) and iso-u lines along it, alike on neighbouring charts. Zero: as the map leaves them.
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  int texcoord_set = 0;              ///< parameterize: which Mesh::corner_texcoords set to try first
  bool use_texcoords = true;         ///< parameterize: false = always compute
  unsigned threads = 0;              ///< chart solves in parallel (0 = core/parallel.h's default)
};

/// The model's own texture coordinates of set `set` as a parameterisation: charts are the uv islands
/// (corners of one object at the same welded position with bit-identical uv are joined, as are a
/// triangle's corners), each scaled to its 3D area, mirrored in u when clockwise and moved to start at
/// (0, 0), but not turned: their iso-lines are the model's own. The report's distortions compare them
/// with the surface.
/// @param set      index into mesh.corner_texcoords (TEXCOORD_<set>)
/// @param why_not  when not null and the result is empty: one line why, e.g. "model has no TEXCOORD_0",
///                 "TEXCOORD_0 has 12 non-finite coordinates", "TEXCOORD_0 is degenerate (37% zero-area
///                 triangles)"
/// @return nullopt when the set is missing, of the wrong size, non-finite, or degenerate (more than
///         params.max_zero_uv_share zero-area uv triangles, all corners equal included)
std::optional<Parameterization> texcoord_parameterization(const Mesh& mesh, int set, std::string* why_not,
                                                          const ParameterizeParams& params = {});

/// A computed parameterisation. The mesh is cut into charts that are topological disks: grown from seeds
/// over manifold, consistently oriented edges (vertices welded by bit-identical position, objects apart)
/// while the normal cone and the face budget allow, never across a feature edge and never touching
/// themselves, each checked (manifold, Euler characteristic 1, one boundary loop) and split when it is no
/// disk. Each chart is mapped by CGAL's LSCM (in parallel; the result does not depend on the thread
/// count). A chart whose solve fails is projected onto its mean plane instead; a map that folds (beyond
/// max_flipped_share) or distorts areas beyond max_area_distortion is split and its parts mapped again;
/// a single face is its own projection. Computed charts are then turned by `up`.
/// Postconditions: every face has a chart and finite uvs; same input and params give the same bytes.
/// @pre  triangle indices < #V, positions finite
/// @throws InputError when params are out of range (max_normal_angle outside (0, 90], max_chart_faces 0,
///         a share outside [0, 1], feature_angle outside [0, 180], max_area_distortion below 1 or NaN,
///         a non-finite `up`)
Parameterization compute_parameterization(const Mesh& mesh, const ParameterizeParams& params = {});

/// The one entry point: texcoord_parameterization(mesh, params.texcoord_set) when usable (and
/// params.use_texcoords), else compute_parameterization. When it computes and `warning` is not null,
/// *warning gets one line why, e.g. "model has no TEXCOORD_0; computing a parameterisation" (left empty
/// when use_texcoords is false or the texcoords were used).
/// @throws InputError as compute_parameterization
Parameterization parameterize(const Mesh& mesh, const ParameterizeParams& params = {},
                              std::string* warning = nullptr);

}  // namespace relievo
