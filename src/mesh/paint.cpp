#include "mesh/paint.h"

#include <algorithm>
#include <cmath>

#include "core/report.h"
#include "mesh/curvature.h"
#include "mesh/smooth_colors.h"

namespace relievo {

namespace {

struct Box {
  glm::vec3 lo{0.0f}, hi{0.0f};
};

Box bounding_box(const std::vector<glm::vec3>& positions) {
  Box box;
  if (positions.empty()) return box;
  box.lo = box.hi = positions.front();
  for (const glm::vec3& p : positions) {
    box.lo = glm::min(box.lo, p);
    box.hi = glm::max(box.hi, p);
  }
  return box;
}

// Per-vertex target value and weight of one rule.
struct RuleField {
  std::vector<float> value;
  std::vector<float> weight;
};

RuleField sphere_field(const SphereRule& rule, bool box_units, const Mesh& mesh, const Box& box) {
  const float diagonal = glm::length(box.hi - box.lo);
  const glm::vec3 center = box_units ? box.lo + rule.center * (box.hi - box.lo) : rule.center;
  const float radius = box_units ? rule.radius * diagonal : rule.radius;
  const float falloff = box_units ? rule.falloff * diagonal : rule.falloff;
  RuleField field{std::vector<float>(mesh.vertex_count(), rule.value),
                  std::vector<float>(mesh.vertex_count(), 0.0f)};
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float d = glm::distance(mesh.positions[v], center);
    if (d <= radius) {
      field.weight[v] = 1.0f;
    } else if (falloff > 0.0f && d < radius + falloff) {
      const float t = (d - radius) / falloff;
      field.weight[v] = 1.0f - t * t * (3.0f - 2.0f * t);  // smoothstep down to 0 at radius + falloff
    }
  }
  return field;
}

RuleField gradient_field(const GradientRule& rule, bool box_units, const Mesh& mesh) {
  float from = rule.from, to = rule.to;
  if (box_units && !mesh.positions.empty()) {
    float lo = glm::dot(mesh.positions.front(), rule.axis), hi = lo;
    for (const glm::vec3& p : mesh.positions) {
      lo = std::min(lo, glm::dot(p, rule.axis));
      hi = std::max(hi, glm::dot(p, rule.axis));
    }
    from = lo + rule.from * (hi - lo);
    to = lo + rule.to * (hi - lo);
  }
  RuleField field{std::vector<float>(mesh.vertex_count()), std::vector<float>(mesh.vertex_count(), 1.0f)};
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float s =
        from == to ? 0.0f
                   : std::clamp((glm::dot(mesh.positions[v], rule.axis) - from) / (to - from), 0.0f, 1.0f);
    field.value[v] = rule.from_value + s * (rule.to_value - rule.from_value);
  }
  return field;
}

// The p-th percentile (0 < p <= 100) of the values, by nearest rank.
float percentile(std::vector<float> values, float p) {
  if (values.empty()) return 0.0f;
  const size_t rank =
      std::min(values.size() - 1, size_t(std::ceil(double(p) / 100.0 * double(values.size()))) - 1);
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(rank), values.end());
  return values[rank];
}

RuleField curvature_field(const CurvatureRule& rule, const std::vector<float>& mean) {
  float largest = 0.0f;
  for (float h : mean) largest = std::max(largest, std::abs(h));
  std::vector<float> magnitudes;
  for (float h : mean)
    if (std::abs(h) > 1e-4f * largest)
      magnitudes.push_back(std::abs(h));  // flat regions do not set the scale
  const float scale = percentile(std::move(magnitudes), rule.percentile);
  RuleField field{std::vector<float>(mean.size()), std::vector<float>(mean.size(), 1.0f)};
  for (size_t v = 0; v < mean.size(); ++v) {
    const float h = mean[v];
    const float m = rule.measure == CurvatureRule::Measure::convex    ? std::max(h, 0.0f)
                    : rule.measure == CurvatureRule::Measure::concave ? std::max(-h, 0.0f)
                                                                      : std::abs(h);
    const float k = scale > 0.0f ? std::clamp(m / scale, 0.0f, 1.0f) : 0.0f;
    const float ridge = rule.ridges_high ? k : 1.0f - k;
    field.value[v] = rule.low + ridge * (rule.high - rule.low);
  }
  return field;
}

float blend(PaintRule::Blend mode, float old_value, float value) {
  switch (mode) {
    case PaintRule::Blend::mix:
      return value;
    case PaintRule::Blend::max:
      return std::max(old_value, value);
    case PaintRule::Blend::min:
      return std::min(old_value, value);
    case PaintRule::Blend::add:
      return old_value + value;
    case PaintRule::Blend::multiply:
      return old_value * value;
    case PaintRule::Blend::subtract:
      return old_value - value;
  }
  return value;
}

}  // namespace

PaintResult paint_mesh(const Mesh& mesh, const PaintRules& rules) {
  const Stopwatch clock;
  PaintResult result{mesh, {}};
  Mesh& painted = result.mesh;
  if (painted.colors.size() != painted.vertex_count())
    painted.colors.assign(painted.vertex_count(), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  glm::bvec4 written(false);
  if (rules.albedo)
    for (glm::vec4& c : painted.colors) c = glm::vec4(*rules.albedo, c.a);
  if (rules.base) {
    for (glm::vec4& c : painted.colors) c.r = *rules.base;
    written.x = true;
  }

  const Box box = bounding_box(painted.positions);
  std::vector<float> mean;  // mean curvature, computed once when a rule needs it
  for (const PaintRule& rule : rules.rules) {
    RuleField field;
    if (const auto* sphere = std::get_if<SphereRule>(&rule.shape)) {
      field = sphere_field(*sphere, rule.box_units, painted, box);
    } else if (const auto* gradient = std::get_if<GradientRule>(&rule.shape)) {
      field = gradient_field(*gradient, rule.box_units, painted);
    } else {
      if (mean.empty()) mean = mean_curvature(painted);
      field = curvature_field(std::get<CurvatureRule>(rule.shape), mean);
    }
    size_t affected = 0;
    for (size_t v = 0; v < painted.vertex_count(); ++v) {
      const float weight = field.weight[v] * rule.opacity;
      if (weight <= 0.0f) continue;
      ++affected;
      for (int k = 0; k < 3; ++k) {
        if (!rule.channels[k]) continue;
        const float old_value = painted.colors[v][k];
        painted.colors[v][k] = std::clamp(
            old_value + weight * (blend(rule.blend, old_value, field.value[v]) - old_value), 0.0f, 1.0f);
      }
    }
    for (int k = 0; k < 3; ++k) written[k] = written[k] || rule.channels[k];
    result.report.vertices_affected.push_back(affected);
    ++result.report.rules_applied;
  }

  if (rules.smooth > 0) {
    ColorSmoothingParams smoothing;
    smoothing.iterations = rules.smooth;
    smoothing.lambda = rules.smooth_lambda;
    smoothing.channels = glm::any(written) ? written : glm::bvec4(true, false, false, false);
    painted.colors = smooth_colors(painted, smoothing);
    result.report.smoothing_passes = rules.smooth;
  }

  PaintReport& report = result.report;
  if (!painted.colors.empty()) {
    report.red_min = report.red_max = painted.colors.front().r;
    double sum = 0.0;
    for (const glm::vec4& c : painted.colors) {
      report.red_min = std::min(report.red_min, c.r);
      report.red_max = std::max(report.red_max, c.r);
      sum += c.r;
    }
    report.red_mean = float(sum / double(painted.colors.size()));
  }
  report.milliseconds = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
