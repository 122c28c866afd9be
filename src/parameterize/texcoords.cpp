// texcoord_parameterization: the model's own texture coordinates, cut into their uv islands.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <tuple>

#include "mesh/vertex_adjacency.h"
#include "parameterize/chart_graph.h"
#include "parameterize/chart_map.h"
#include "parameterize/distortion.h"
#include "parameterize/parameterize.h"

namespace relievo {

namespace {

using CornerUv = std::vector<std::array<glm::vec2, 3>>;

bool zero_uv_area(const std::array<glm::vec2, 3>& uv) {
  const glm::dvec2 a(uv[0]), b(uv[1]), c(uv[2]);
  const double longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  const double twice_area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  return !(twice_area > 1e-4 * longest);
}

bool degenerate_face(const Mesh& mesh, size_t f) {
  const glm::uvec3 t = mesh.triangles[f];
  return parameterize_detail::degenerate_triangle(glm::dvec3(mesh.positions[t.x]), glm::dvec3(mesh.positions[t.y]),
                                                  glm::dvec3(mesh.positions[t.z]));
}

// Why the set cannot serve as a parameter domain, or empty when it can.
std::string unusable(const Mesh& mesh, const CornerUv& uv, const std::string& name, double max_zero_share) {
  if (uv.size() != mesh.face_count())
    return name + " has " + std::to_string(uv.size()) + " triangles' coordinates for " + std::to_string(mesh.face_count()) +
           " triangles";
  size_t non_finite = 0, zero = 0, faces = 0;
  bool all_equal = true;
  for (size_t f = 0; f < uv.size(); ++f)
    for (const glm::vec2 p : uv[f]) {
      non_finite += !std::isfinite(p.x) + !std::isfinite(p.y);
      all_equal = all_equal && p == uv[0][0];
    }
  if (non_finite) return name + " has " + std::to_string(non_finite) + " non-finite coordinates";
  if (all_equal) return name + " is degenerate (every corner at one point)";
  for (size_t f = 0; f < uv.size(); ++f)
    if (!degenerate_face(mesh, f)) ++faces, zero += zero_uv_area(uv[f]);
  if (faces == 0 || double(zero) > max_zero_share * double(faces)) {
    const int percent = faces ? int(std::lround(100.0 * double(zero) / double(faces))) : 100;
    return name + " is degenerate (" + std::to_string(percent) + "% zero-area triangles)";
  }
  return {};
}

uint32_t find(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Island of every face: a face's corners are joined, and corners of one object at one welded position
// with the same uv.
std::vector<uint32_t> uv_islands(const Mesh& mesh, const CornerUv& uv, uint32_t* count) {
  const std::vector<uint32_t> group = vertex_adjacency(mesh.positions, mesh.triangles).group;
  struct Key {
    uint32_t object, group, u, v, corner;
  };
  const auto bits = [](float x) {
    uint32_t b;
    x = x == 0.0f ? 0.0f : x;  // −0 and +0 are one coordinate
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  std::vector<Key> keys;
  keys.reserve(3 * uv.size());
  for (uint32_t f = 0; f < uv.size(); ++f)
    for (uint32_t k = 0; k < 3; ++k) keys.push_back({mesh.object_of(f), group[mesh.triangles[f][k]], bits(uv[f][k].x), bits(uv[f][k].y), 3 * f + k});
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.object, a.group, a.u, a.v, a.corner) < std::tie(b.object, b.group, b.u, b.v, b.corner);
  });
  std::vector<uint32_t> parent(uv.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t i = 1; i < keys.size(); ++i)
    if (std::tie(keys[i].object, keys[i].group, keys[i].u, keys[i].v) ==
        std::tie(keys[i - 1].object, keys[i - 1].group, keys[i - 1].u, keys[i - 1].v)) {
      const uint32_t a = find(parent, keys[i].corner / 3), b = find(parent, keys[i - 1].corner / 3);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  // Number the islands in order of their first face.
  std::vector<uint32_t> island(uv.size()), label(uv.size(), UINT32_MAX);
  *count = 0;
  for (uint32_t f = 0; f < uv.size(); ++f) {
    const uint32_t root = find(parent, f);
    if (label[root] == UINT32_MAX) label[root] = (*count)++;
    island[f] = label[root];
  }
  return island;
}

}  // namespace

std::optional<Parameterization> texcoord_parameterization(const Mesh& mesh, int set, std::string* why_not,
                                                          const ParameterizeParams& params) {
  const std::string name = "TEXCOORD_" + std::to_string(set);
  std::string reason;
  if (set < 0 || size_t(set) >= mesh.corner_texcoords.size()) reason = "model has no " + name;
  else reason = unusable(mesh, mesh.corner_texcoords[size_t(set)], name, params.max_zero_uv_share);
  if (!reason.empty()) {
    if (why_not) *why_not = reason;
    return std::nullopt;
  }
  const CornerUv& uv = mesh.corner_texcoords[size_t(set)];
  Parameterization param;
  param.face_chart = uv_islands(mesh, uv, &param.chart_count);
  param.report.from_texcoords = true;
  param.report.charts.assign(param.chart_count, ChartReport{0, 0.0, ChartMethod::texcoords, 0, 0.0});

  // Each island's corners, normalised like a computed chart.
  std::vector<std::vector<uint32_t>> faces(param.chart_count);
  std::vector<double> area(param.chart_count, 0.0);
  for (uint32_t f = 0; f < uv.size(); ++f) {
    faces[param.face_chart[f]].push_back(f);
    const glm::uvec3 t = mesh.triangles[f];
    area[param.face_chart[f]] += 0.5 * glm::length(glm::cross(glm::dvec3(mesh.positions[t.y] - mesh.positions[t.x]),
                                                              glm::dvec3(mesh.positions[t.z] - mesh.positions[t.x])));
  }
  param.corner_uv.resize(uv.size());
  for (uint32_t c = 0; c < param.chart_count; ++c) {
    std::vector<std::array<glm::dvec2, 3>> island;
    island.reserve(faces[c].size());
    for (const uint32_t f : faces[c]) island.push_back({glm::dvec2(uv[f][0]), glm::dvec2(uv[f][1]), glm::dvec2(uv[f][2])});
    parameterize_detail::normalize_chart_uv(island, area[c]);
    for (size_t i = 0; i < faces[c].size(); ++i)
      for (int k = 0; k < 3; ++k) param.corner_uv[faces[c][i]][k] = glm::vec2(island[i][k]);
  }
  measure_distortion(mesh, &param);
  return param;
}

}  // namespace relievo
