#include "parameterize/chart_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/geometry.h"
#include "parameterize/grow_charts.h"
#include "parameterize/lscm_chart.h"

namespace relievo::parameterize_detail {

namespace {

double chart_area(const ChartGraph& chart) { return std::accumulate(chart.areas.begin(), chart.areas.end(), 0.0); }

ChartMap corner_map(const ChartGraph& chart, const std::vector<glm::dvec2>& uv, ChartMethod method) {
  ChartMap map{chart.faces, {}, method};
  map.corner_uv.reserve(chart.face_count());
  for (const glm::uvec3& t : chart.triangles) map.corner_uv.push_back({uv[t.x], uv[t.y], uv[t.z]});
  normalize_chart_uv(map.corner_uv, chart_area(chart));
  return map;
}

// The projection onto the plane through the origin perpendicular to the area-weighted mean normal, in a
// right-handed frame (t1, t2, n), so faces that face the normal stay counter-clockwise.
std::vector<glm::dvec2> planar_projection(const ChartGraph& chart) {
  glm::dvec3 n(0.0);
  for (size_t f = 0; f < chart.face_count(); ++f) n += chart.areas[f] * chart.normals[f];
  n = glm::length(n) > 0.0 ? glm::normalize(n) : chart.normals.front();
  const glm::dvec3 axis = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 t1 = glm::normalize(glm::cross(axis, n)), t2 = glm::cross(n, t1);
  std::vector<glm::dvec2> uv;
  uv.reserve(chart.positions.size());
  for (const glm::dvec3& p : chart.positions) uv.push_back({glm::dot(p, t1), glm::dot(p, t2)});
  return uv;
}

bool finite(const std::vector<glm::dvec2>& uv) {
  return std::all_of(uv.begin(), uv.end(), [](glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}

// Area-weighted mean of max(r, 1/r), r = uv area / 3D area, over a normalised chart.
double area_distortion(const ChartGraph& chart, const ChartMap& map) {
  double sum = 0.0, area = 0.0;
  for (size_t f = 0; f < chart.face_count(); ++f) {
    const double r = 0.5 * std::abs(uv_orientation(map.corner_uv[f])) / chart.areas[f];
    sum += chart.areas[f] * (r > 0.0 ? std::max(r, 1.0 / r) : 1e30);
    area += chart.areas[f];
  }
  return area > 0.0 ? sum / area : 1.0;
}

bool acceptable(const ChartGraph& chart, const ChartMap& map, const ParameterizeParams& params) {
  return double(flipped_triangles(map.corner_uv)) <= params.max_flipped_share * double(map.faces.size()) &&
         area_distortion(chart, map) <= params.max_area_distortion;
}

void map_into(const ChartGraph& chart, const ParameterizeParams& params, uint32_t* splits, std::vector<ChartMap>* out) {
  if (chart.face_count() == 1) {
    out->push_back(corner_map(chart, planar_projection(chart), ChartMethod::planar));
    return;
  }
  if (is_disk(chart)) {
    std::string error;
    const auto uv = lscm_chart(chart.positions, chart.triangles, &error);
    if (uv && finite(*uv)) {
      ChartMap map = corner_map(chart, *uv, ChartMethod::lscm);
      if (acceptable(chart, map, params)) return out->push_back(std::move(map));
    } else {
      ChartMap map = corner_map(chart, planar_projection(chart), ChartMethod::planar);
      if (acceptable(chart, map, params)) return out->push_back(std::move(map));
    }
  }
  ++*splits;
  const uint32_t budget = uint32_t((chart.face_count() + 1) / 2);
  const auto parts = grow_charts(chart, params.max_normal_angle, budget);
  for (const ChartGraph& part : subgraphs(chart, parts)) map_into(part, params, splits, out);
}

}  // namespace

double uv_orientation(const std::array<glm::dvec2, 3>& uv) { return orient(uv[0], uv[1], uv[2]); }

uint32_t flipped_triangles(std::span<const std::array<glm::dvec2, 3>> corner_uv) {
  return uint32_t(std::count_if(corner_uv.begin(), corner_uv.end(),
                                [](const std::array<glm::dvec2, 3>& uv) { return uv_orientation(uv) < 0.0; }));
}

void normalize_chart_uv(std::span<std::array<glm::dvec2, 3>> corner_uv, double area_3d) {
  double signed_sum = 0.0, abs_sum = 0.0;
  for (const auto& uv : corner_uv) {
    const double o = 0.5 * uv_orientation(uv);
    signed_sum += o, abs_sum += std::abs(o);
  }
  const double mirror = signed_sum < 0.0 ? -1.0 : 1.0;
  const double scale = abs_sum > 0.0 && area_3d > 0.0 ? std::sqrt(area_3d / abs_sum) : 1.0;
  glm::dvec2 low(std::numeric_limits<double>::infinity());
  for (auto& uv : corner_uv)
    for (glm::dvec2& p : uv) {
      p = {mirror * scale * p.x, scale * p.y};
      low = glm::min(low, p);
    }
  for (auto& uv : corner_uv)
    for (glm::dvec2& p : uv) p -= low;
}

std::vector<ChartMap> map_chart(const ChartGraph& chart, const ParameterizeParams& params, uint32_t* splits) {
  std::vector<ChartMap> out;
  map_into(chart, params, splits, &out);
  return out;
}

}  // namespace relievo::parameterize_detail
