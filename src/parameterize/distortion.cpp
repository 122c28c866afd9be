#include "parameterize/distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "parameterize/chart_graph.h"

namespace relievo {

namespace {

template <class V>
double corner_angle(const V& at, const V& a, const V& b) {
  const V u = a - at, w = b - at;
  const double lengths = std::sqrt(double(glm::dot(u, u)) * double(glm::dot(w, w)));
  if (!(lengths > 0.0)) return 0.0;
  return std::acos(std::clamp(double(glm::dot(u, w)) / lengths, -1.0, 1.0));
}

}  // namespace

void measure_distortion(const Mesh& mesh, Parameterization* param) {
  ParameterizationReport& report = param->report;
  for (ChartReport& chart : report.charts) chart.faces = 0, chart.area = 0.0, chart.flipped = 0, chart.mean_angle_distortion = 0.0, chart.mean_area_distortion = 0.0;
  std::vector<size_t> chart_corners(report.charts.size(), 0);
  double angle_sum = 0.0, angle_max = 0.0, area_sum = 0.0, weighted_area_distortion = 0.0, area_max = 1.0;
  size_t corners = 0;
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    ChartReport& chart = report.charts[param->face_chart[f]];
    ++chart.faces;
    const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[mesh.triangles[f].x]), glm::dvec3(mesh.positions[mesh.triangles[f].y]),
                             glm::dvec3(mesh.positions[mesh.triangles[f].z])};
    if (parameterize_detail::degenerate_triangle(p[0], p[1], p[2])) continue;
    const glm::dvec2 q[3] = {glm::dvec2(param->corner_uv[f][0]), glm::dvec2(param->corner_uv[f][1]),
                             glm::dvec2(param->corner_uv[f][2])};
    const double area_3d = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    const double signed_uv = 0.5 * ((q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[1].y - q[0].y) * (q[2].x - q[0].x));
    chart.area += area_3d;
    if (signed_uv < 0.0) ++chart.flipped;
    const double ratio = std::abs(signed_uv) / area_3d;
    const double area_distortion = ratio > 0.0 ? std::max(ratio, 1.0 / ratio) : std::numeric_limits<double>::infinity();
    if (std::isfinite(area_distortion)) {
      weighted_area_distortion += area_3d * area_distortion, area_sum += area_3d;
      chart.mean_area_distortion += area_3d * area_distortion;
    }
    area_max = std::max(area_max, area_distortion);
    for (int k = 0; k < 3; ++k) {
      const double d = std::abs(corner_angle(q[k], q[(k + 1) % 3], q[(k + 2) % 3]) -
                                corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3])) * 180.0 / std::numbers::pi;
      chart.mean_angle_distortion += d;
      angle_sum += d, angle_max = std::max(angle_max, d);
    }
    chart_corners[param->face_chart[f]] += 3;
    corners += 3;
  }
  report.flipped_faces = 0;
  for (size_t c = 0; c < report.charts.size(); ++c) {
    ChartReport& chart = report.charts[c];
    if (chart_corners[c]) chart.mean_angle_distortion /= double(chart_corners[c]);
    chart.mean_area_distortion = chart.area > 0.0 ? chart.mean_area_distortion / chart.area : 1.0;
    report.flipped_faces += chart.flipped;
  }
  report.mean_angle_distortion = corners ? angle_sum / double(corners) : 0.0;
  report.max_angle_distortion = angle_max;
  report.mean_area_distortion = area_sum > 0.0 ? weighted_area_distortion / area_sum : 1.0;
  report.max_area_distortion = area_max;
}

}  // namespace relievo
