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

void move_to_origin(std::span<std::array<glm::dvec2, 3>> corner_uv) {
  glm::dvec2 low(std::numeric_limits<double>::infinity());
  for (const auto& uv : corner_uv)
    for (const glm::dvec2& p : uv) low = glm::min(low, p);
  for (auto& uv : corner_uv)
    for (glm::dvec2& p : uv) p -= low;
}

// Turns the chart's uv so that `up`, projected into each face and carried into uv by the face's linear
// map, points along +v on (area-weighted) average. Left as is where that average vanishes (a chart
// facing `up`, or `up` zero).
void align_chart_uv(const ChartGraph& chart, std::span<std::array<glm::dvec2, 3>> corner_uv, const glm::dvec3& up) {
  glm::dvec2 sum(0.0);
  for (size_t f = 0; f < chart.face_count(); ++f) {
    const glm::uvec3 t = chart.triangles[f];
    const glm::dvec3 e1 = chart.positions[t.y] - chart.positions[t.x], e2 = chart.positions[t.z] - chart.positions[t.x];
    // up's tangential part as a e1 + b e2 (normal equations of the face's 2 × 2 Gram matrix).
    const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 0.0)) continue;
    const double r1 = glm::dot(up, e1), r2 = glm::dot(up, e2);
    const double a = (g22 * r1 - g12 * r2) / det, b = (g11 * r2 - g12 * r1) / det;
    const auto& q = corner_uv[f];
    sum += chart.areas[f] * (a * (q[1] - q[0]) + b * (q[2] - q[0]));
  }
  const double length = glm::length(sum);
  if (!(length > 1e-9 * chart_area(chart) * glm::length(up))) return;
  // The rotation taking sum's direction to +v: (x, y) → (s_y x − s_x y, s_x x + s_y y) / |s|.
  const glm::dvec2 d = sum / length;
  for (auto& uv : corner_uv)
    for (glm::dvec2& p : uv) p = {d.y * p.x - d.x * p.y, d.x * p.x + d.y * p.y};
  move_to_origin(corner_uv);
}

ChartMap corner_map(const ChartGraph& chart, const std::vector<glm::dvec2>& uv, ChartMethod method,
                    const ParameterizeParams& params) {
  ChartMap map{chart.faces, {}, method};
  map.corner_uv.reserve(chart.face_count());
  for (const glm::uvec3& t : chart.triangles) map.corner_uv.push_back({uv[t.x], uv[t.y], uv[t.z]});
  normalize_chart_uv(map.corner_uv, chart_area(chart));
  align_chart_uv(chart, map.corner_uv, glm::dvec3(params.up));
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
    out->push_back(corner_map(chart, planar_projection(chart), ChartMethod::planar, params));
    return;
  }
  if (is_disk(chart)) {
    std::string error;
    const auto uv = lscm_chart(chart.positions, chart.triangles, &error);
    if (uv && finite(*uv)) {
      ChartMap map = corner_map(chart, *uv, ChartMethod::lscm, params);
      if (acceptable(chart, map, params)) return out->push_back(std::move(map));
    } else {
      ChartMap map = corner_map(chart, planar_projection(chart), ChartMethod::planar, params);
      if (acceptable(chart, map, params)) return out->push_back(std::move(map));
    }
  }
  ++*splits;
  const uint32_t budget = uint32_t((chart.face_count() + 1) / 2);
  const auto parts = grow_charts(chart, {params.max_normal_angle, budget, std::min(budget, params.min_chart_faces)});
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
  for (auto& uv : corner_uv)
    for (glm::dvec2& p : uv) p = {mirror * scale * p.x, scale * p.y};
  move_to_origin(corner_uv);
}

std::vector<ChartMap> map_chart(const ChartGraph& chart, const ParameterizeParams& params, uint32_t* splits) {
  std::vector<ChartMap> out;
  map_into(chart, params, splits, &out);
  return out;
}

}  // namespace relievo::parameterize_detail
