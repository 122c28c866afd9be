#include "penink/passes.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace relievo {

namespace {

glm::vec2 perpendicular(glm::vec2 d) { return {-d.y, d.x}; }

std::vector<glm::vec2> normals_of(const std::vector<glm::vec2>& along) {
  std::vector<glm::vec2> normals;
  for (glm::vec2 d : along) normals.push_back(perpendicular(d));
  return normals;
}

}  // namespace

std::vector<glm::vec2> stroke_directions(HatchDirections directions, const Canvas& canvas, const Mesh& mesh,
                                         const SurfaceDomain& domain, const std::vector<FaceFrame>& frames,
                                         const PixelProjection& projection) {
  const glm::vec2 u(1.0f, 0.0f), v(0.0f, 1.0f);
  std::vector<glm::vec2> along(domain.chart_count, directions == HatchDirections::v ? v : u);
  if (directions != HatchDirections::principal) return along;
  if (canvas.principal_direction.empty())
    throw InputError("principal hatching directions need the canvas principal_direction layer");
  std::vector<glm::dvec2> doubled(domain.chart_count, glm::dvec2(0.0));
  for (size_t i = 0; i < canvas.face.pixels.size(); ++i) {
    const int32_t f = canvas.face.pixels[i];
    const glm::vec2 d = canvas.principal_direction.pixels[i];
    if (f < 0 || d == glm::vec2(0.0f)) continue;
    const glm::vec3 b = canvas.barycentric.pixels[i];
    const glm::uvec3 t = mesh.triangles[size_t(f)];
    const glm::vec3 p = b.x * mesh.positions[t.x] + b.y * mesh.positions[t.y] + b.z * mesh.positions[t.z];
    const glm::mat2 j = image_jacobian(projection, p, frames[size_t(f)]);
    if (!(std::abs(glm::determinant(j)) > 1e-12f)) continue;
    const glm::vec2 w = glm::inverse(j) * d;
    const float length = glm::length(w);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    const double angle = std::atan2(double(w.y), double(w.x));
    doubled[domain.face_chart[size_t(f)]] += glm::dvec2(std::cos(2.0 * angle), std::sin(2.0 * angle));
  }
  for (uint32_t c = 0; c < domain.chart_count; ++c)
    if (glm::length(doubled[c]) > 0.0) {
      const double angle = 0.5 * std::atan2(doubled[c].y, doubled[c].x);
      along[c] = glm::vec2(float(std::cos(angle)), float(std::sin(angle)));
    }
  return along;
}

std::vector<HatchPass> hatch_passes(const PeninkParams& params, const std::vector<glm::vec2>& along,
                                    bool shadow_mask) {
  std::vector<glm::vec2> across;
  for (glm::vec2 d : along) across.push_back(perpendicular(d));
  std::vector<HatchPass> passes;
  HatchPass first;
  first.normals = normals_of(along);
  first.thickness_max = params.thickness_max;
  first.indicated = params.indication;
  switch (params.texture) {
    case PeninkTexture::hatch:
      if (params.directions == HatchDirections::uv) {
        first.tone = PassTone::crossed_share;
        HatchPass second = first;
        second.normals = normals_of(across);
        passes = {first, second};
      } else {
        passes = {first};
      }
      break;
    case PeninkTexture::crosshatch: {
      first.tone = PassTone::cross_first;
      HatchPass second = first;
      second.tone = PassTone::cross_second;
      second.normals = normals_of(across);
      passes = {first, second};
      break;
    }
    case PeninkTexture::stipple:
      first.stipple = true;
      passes = {first};
      break;
    case PeninkTexture::planks:
      first.grain = true;
      first.tone = PassTone::grain;
      first.thickness_max = 0.5f * params.thickness_max;
      passes = {first};
      break;
  }
  if (shadow_mask) {
    HatchPass shadow;
    shadow.normals = normals_of(across);
    shadow.tone = PassTone::shadow;
    shadow.thickness_max = params.thickness_max;
    shadow.shadow = true;
    passes.push_back(shadow);
  }
  return passes;
}

float pass_tone(const HatchPass& pass, const PeninkParams& params, float tone) {
  const float t = std::clamp(tone, 0.0f, 1.0f);
  switch (pass.tone) {
    case PassTone::full:
    case PassTone::grain:
      return t;
    case PassTone::crossed_share:
      return 1.0f - std::sqrt(1.0f - t);
    case PassTone::cross_first:
      return std::min(t, params.crosshatch_from);
    case PassTone::cross_second: {
      const float first = std::min(t, params.crosshatch_from);
      return std::max(0.0f, 1.0f - (1.0f - t) / (1.0f - first));
    }
    case PassTone::shadow:
      return params.shadow_tone;
  }
  return t;
}

}  // namespace relievo
