#include "penink/domain.h"

#include "parameterize/parameterize.h"

namespace relievo {

SurfaceDomain penink_domain(const Mesh& mesh, std::string* warning, bool use_texcoords) {
  ParameterizeParams params;
  params.use_texcoords = use_texcoords;
  Parameterization p = parameterize(mesh, params, warning);
  SurfaceDomain domain;
  domain.corner_uv = std::move(p.corner_uv);
  domain.face_chart = std::move(p.face_chart);
  domain.chart_count = p.chart_count;
  domain.from_texcoords = p.report.from_texcoords;
  return domain;
}

}  // namespace relievo
