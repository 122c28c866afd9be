// map_chart: one chart's uv (LSCM, with splitting and a planar fallback), and the normalisation every
// chart's uv gets (counter-clockwise, uv area = 3D area, bounding box from (0, 0)).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "parameterize/chart_graph.h"
#include "parameterize/parameterize.h"

namespace relievo::parameterize_detail {

struct ChartMap {
  std::vector<uint32_t> faces;                        ///< mesh face indices
  std::vector<std::array<glm::dvec2, 3>> corner_uv;   ///< per face, normalised (normalize_chart_uv)
  ChartMethod method = ChartMethod::lscm;
};

/// Maps a chart. A disk goes through LSCM; a chart that is no disk, or whose LSCM folds (more than
/// params.max_flipped_share flipped triangles), is cut by grow_charts with half its faces as the budget
/// and each part mapped again; a failed solve first tries the projection onto the chart's mean plane;
/// a single face is its own projection. `splits` counts the cuts.
/// @return one or more charts covering exactly chart.faces
std::vector<ChartMap> map_chart(const ChartGraph& chart, const ParameterizeParams& params, uint32_t* splits);

/// Twice the signed area of a uv triangle (> 0 counter-clockwise).
double uv_orientation(const std::array<glm::dvec2, 3>& uv);

/// Makes a chart's uv counter-clockwise (mirrors u when the triangles' signed areas sum below zero),
/// scales it uniformly so that the sum of |uv areas| equals area_3d, and moves its bounding box to start
/// at (0, 0). A chart without uv area is only moved.
void normalize_chart_uv(std::span<std::array<glm::dvec2, 3>> corner_uv, double area_3d);

/// Triangles of a chart with negative uv orientation.
uint32_t flipped_triangles(std::span<const std::array<glm::dvec2, 3>> corner_uv);

}  // namespace relievo::parameterize_detail
