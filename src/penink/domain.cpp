#include "penink/domain.h"

#include <cmath>

#include "core/error.h"

namespace relievo {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace

SurfaceDomain penink_domain(const Mesh& mesh, std::string* warning) {
  if (mesh.corner_texcoords.empty())
    throw InputError("the model has no texture coordinates: the pen-and-ink hatching needs a (u, v) "
                     "parameterisation of the surface");
  const std::vector<std::array<glm::vec2, 3>>& uv = mesh.corner_texcoords[0];
  if (uv.size() != mesh.triangles.size())
    throw InputError("texture coordinates for " + std::to_string(uv.size()) + " of " +
                     std::to_string(mesh.triangles.size()) + " triangles");
  SurfaceDomain domain;
  domain.chart_count = mesh.object_count();
  domain.face_chart.resize(mesh.triangles.size());
  std::vector<double> area_3d(domain.chart_count, 0.0), area_uv(domain.chart_count, 0.0);
  size_t degenerate = 0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint32_t chart = mesh.object_of(f);
    domain.face_chart[f] = chart;
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 p0 = mesh.positions[t.x], p1 = mesh.positions[t.y], p2 = mesh.positions[t.z];
    for (const glm::vec2& c : uv[f])
      if (!std::isfinite(c.x) || !std::isfinite(c.y))
        throw InputError("texture coordinates of triangle " + std::to_string(f) + " are not finite");
    const double a_uv = 0.5 * std::abs(cross2(uv[f][1] - uv[f][0], uv[f][2] - uv[f][0]));
    if (a_uv <= 0.0) ++degenerate;
    area_uv[chart] += a_uv;
    area_3d[chart] += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
  }
  std::vector<float> scale(domain.chart_count, 1.0f);
  for (uint32_t c = 0; c < domain.chart_count; ++c) {
    if (area_3d[c] <= 0.0) continue;  // an object without area draws nothing
    if (area_uv[c] <= 0.0)
      throw InputError("object " + std::to_string(c) + " has texture coordinates of zero area");
    scale[c] = float(std::sqrt(area_3d[c] / area_uv[c]));
  }
  domain.corner_uv.resize(uv.size());
  for (size_t f = 0; f < uv.size(); ++f)
    for (int k = 0; k < 3; ++k) domain.corner_uv[f][k] = uv[f][k] * scale[domain.face_chart[f]];
  if (degenerate > 0 && warning)
    *warning = std::to_string(degenerate) + " triangles have degenerate texture coordinates (no hatching "
               "line crosses them)";
  return domain;
}

}  // namespace relievo
