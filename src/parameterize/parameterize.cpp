#include "parameterize/parameterize.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "parameterize/chart_graph.h"
#include "parameterize/chart_map.h"
#include "parameterize/distortion.h"
#include "parameterize/grow_charts.h"

namespace relievo {

namespace {

using namespace parameterize_detail;

void check_params(const ParameterizeParams& params) {
  const auto in = [](double x, double low, double high) { return std::isfinite(x) && x >= low && x <= high; };
  if (!in(params.max_normal_angle, 0.0, 90.0) || params.max_normal_angle == 0.0)
    throw InputError("parameterize: max_normal_angle " + std::to_string(params.max_normal_angle) + " is outside (0, 90]");
  if (params.max_chart_faces == 0) throw InputError("parameterize: max_chart_faces must be at least 1");
  if (!in(params.feature_angle, 0.0, 180.0))
    throw InputError("parameterize: feature_angle " + std::to_string(params.feature_angle) + " is outside [0, 180]");
  if (!in(params.max_flipped_share, 0.0, 1.0) || !in(params.max_zero_uv_share, 0.0, 1.0))
    throw InputError("parameterize: max_flipped_share and max_zero_uv_share must lie in [0, 1]");
  if (!in(params.max_area_distortion, 1.0, std::numeric_limits<double>::max()))
    throw InputError("parameterize: max_area_distortion " + std::to_string(params.max_area_distortion) + " is below 1");
  if (!std::isfinite(params.up.x) || !std::isfinite(params.up.y) || !std::isfinite(params.up.z))
    throw InputError("parameterize: the up direction must be finite");
}

// A zero-area triangle's uv: its corners along its longest side, so it keeps its length (no area to match).
std::array<glm::vec2, 3> degenerate_uv(const Mesh& mesh, uint32_t f) {
  const glm::uvec3 t = mesh.triangles[f];
  const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[t.x]), glm::dvec3(mesh.positions[t.y]), glm::dvec3(mesh.positions[t.z])};
  int longest = 0;
  for (int k = 1; k < 3; ++k)
    if (glm::length(p[(k + 1) % 3] - p[k]) > glm::length(p[(longest + 1) % 3] - p[longest])) longest = k;
  const glm::dvec3 side = p[(longest + 1) % 3] - p[longest];
  const glm::dvec3 axis = glm::length(side) > 0.0 ? glm::normalize(side) : glm::dvec3(0.0);
  double low = 0.0, u[3];
  for (int k = 0; k < 3; ++k) u[k] = glm::dot(p[k] - p[0], axis), low = std::min(low, u[k]);
  return {glm::vec2(float(u[0] - low), 0.0f), glm::vec2(float(u[1] - low), 0.0f), glm::vec2(float(u[2] - low), 0.0f)};
}

void add_chart(Parameterization* param, const ChartMap& map) {
  const uint32_t chart = param->chart_count++;
  for (size_t i = 0; i < map.faces.size(); ++i) {
    const uint32_t f = map.faces[i];
    param->face_chart[f] = chart;
    for (int k = 0; k < 3; ++k) param->corner_uv[f][k] = glm::vec2(map.corner_uv[i][k]);
  }
  ChartReport report;
  report.method = map.method;
  param->report.charts.push_back(report);
  if (map.method == ChartMethod::lscm) ++param->report.lscm_charts;
  if (map.method == ChartMethod::planar) ++param->report.planar_charts;
}

}  // namespace

Parameterization compute_parameterization(const Mesh& mesh, const ParameterizeParams& params) {
  check_params(params);
  std::vector<uint32_t> degenerate;
  const ChartGraph graph = mesh_chart_graph(mesh, params.feature_angle, &degenerate);
  const std::vector<ChartGraph> charts =
      subgraphs(graph, grow_charts(graph, {params.max_normal_angle, params.max_chart_faces, params.min_chart_faces}));
  std::vector<std::vector<ChartMap>> maps(charts.size());
  std::vector<uint32_t> splits(charts.size(), 0);
  parallel_for(charts.size(), params.threads, [&](size_t c) { maps[c] = map_chart(charts[c], params, &splits[c]); });

  Parameterization param;
  param.corner_uv.resize(mesh.face_count());
  param.face_chart.resize(mesh.face_count());
  for (size_t c = 0; c < charts.size(); ++c) {
    for (const ChartMap& map : maps[c]) add_chart(&param, map);
    param.report.charts_split += splits[c];
  }
  for (const uint32_t f : degenerate) {
    param.face_chart[f] = param.chart_count++;
    param.corner_uv[f] = degenerate_uv(mesh, f);
    ChartReport report;
    report.method = ChartMethod::degenerate;
    param.report.charts.push_back(report);
  }
  param.report.faces_left_out = uint32_t(degenerate.size());
  measure_distortion(mesh, &param);
  return param;
}

Parameterization parameterize(const Mesh& mesh, const ParameterizeParams& params, std::string* warning) {
  check_params(params);
  if (warning) warning->clear();
  if (params.use_texcoords) {
    std::string why_not;
    if (auto param = texcoord_parameterization(mesh, params.texcoord_set, &why_not, params)) return std::move(*param);
    if (warning) *warning = why_not + "; computing a parameterisation";
  }
  return compute_parameterization(mesh, params);
}

}  // namespace relievo
