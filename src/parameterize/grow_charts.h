// grow_charts: cuts a chart graph into charts that are topological disks by region growing; is_disk
// checks one.
#pragma once

#include <cstdint>
#include <vector>

#include "parameterize/chart_graph.h"

namespace relievo::parameterize_detail {

struct GrowthLimits {
  double max_normal_angle = 60.0;  ///< degrees from the chart's area-weighted mean normal
  uint32_t max_faces = 20000;      ///< face budget of a chart
  uint32_t min_faces = 1;          ///< charts smaller than this are dissolved into their neighbours
};

/// Partitions the graph's faces into charts. Each chart starts at the lowest-numbered face not yet taken
/// and grows breadth first across the graph's edges while (a) the face's normal lies within
/// max_normal_angle of the chart's area-weighted mean normal, (b) the chart holds fewer than max_faces
/// faces, and (c) the face joins the chart along one edge with a new vertex or along two consecutive
/// boundary edges — the two gluings that keep a disk a disk — so a chart never touches itself at a vertex
/// and never closes around a hole. Then the faces of charts smaller than min_faces join a neighbouring
/// chart under the same rules with the cone and the face budget widened by half (the cone to at most
/// 90°), the most coplanar chart first; what is left grows into charts of its own.
/// @return the charts' local face indices (each ascending, charts in the order grown); every face in
///         exactly one chart
std::vector<std::vector<uint32_t>> grow_charts(const ChartGraph& graph, const GrowthLimits& limits);

/// Whether the graph's triangles form a topological disk: an oriented 2-manifold (mesh/manifold.h) with
/// one boundary loop and Euler characteristic V − E + F = 1 (every vertex used).
bool is_disk(const ChartGraph& chart);

}  // namespace relievo::parameterize_detail
