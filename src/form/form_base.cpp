#include "form/form_base.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/report.h"
#include "form/gradient_field.h"
#include "form/poisson_solver.h"

namespace relievo {
namespace {

void check_params(const FormParams& params) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("form: " + what);
  };
  require(std::isfinite(params.depth) && params.depth >= 0.0f,
          "depth must be finite and >= 0, got " + std::to_string(params.depth));
  require(std::isfinite(params.compression) && params.compression >= 0.0f,
          "compression must be finite and >= 0, got " + std::to_string(params.compression));
  require(std::isfinite(params.step_threshold) && params.step_threshold > 0.0f,
          "step threshold must be finite and > 0, got " + std::to_string(params.step_threshold));
  require(std::isfinite(params.unsharp_amount) && params.unsharp_amount >= 0.0f,
          "unsharp amount must be finite and >= 0, got " + std::to_string(params.unsharp_amount));
  require(std::isfinite(params.unsharp_radius) && params.unsharp_radius > 0.0f,
          "unsharp radius must be finite and > 0, got " + std::to_string(params.unsharp_radius));
  require(std::isfinite(params.tolerance) && params.tolerance > 0.0f,
          "solver tolerance must be finite and > 0, got " + std::to_string(params.tolerance));
  require(params.max_iterations >= 1,
          "solver iterations must be >= 1, got " + std::to_string(params.max_iterations));
  require(params.balance >= 0.0f && params.balance <= 1.0f,
          "balance must lie in [0, 1], got " + std::to_string(params.balance));
  require(std::isfinite(params.balance_radius) && params.balance_radius > 0.0f,
          "balance radius must be finite and > 0, got " + std::to_string(params.balance_radius));
}

// Sizes agree and every covered pixel has a usable depth; returns the number of covered pixels.
size_t check_inputs(const Image<float>& depth, const Image<int32_t>& object_id) {
  if (depth.empty() || depth.width != object_id.width || depth.height != object_id.height)
    throw InputError("form: depth (" + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                     ") and object ids (" + std::to_string(object_id.width) + "x" +
                     std::to_string(object_id.height) + ") must have one non-zero size");
  size_t covered = 0;
  for (int j = 0; j < depth.height; ++j)
    for (int i = 0; i < depth.width; ++i) {
      if (object_id(i, j) < 0) continue;
      const float d = depth(i, j);
      if (!std::isfinite(d) || !(d > 0.0f))
        throw InputError("form: depth " + std::to_string(d) + " at covered pixel (" + std::to_string(i) +
                         ", " + std::to_string(j) + ") is not a positive finite number");
      ++covered;
    }
  return covered;
}

}  // namespace

void FormBuilder::build(const Image<float>& depth, const Image<int32_t>& object_id, const FormParams& params,
                        FormResult* out) {
  Stopwatch total;
  check_params(params);
  FormResult& result = *out;
  FormReport& report = result.report;
  report = FormReport{};
  report.covered_pixels = check_inputs(depth, object_id);
  if (params.mode == FormMode::none || params.depth == 0.0f || report.covered_pixels == 0) {
    result.height.reset(depth.width, depth.height, 0.0f);
    report.converged = true;
    report.total_ms = total.elapsed_ms();
    return;
  }

  Stopwatch clock;
  depth_gradients(depth, object_id, params.step_threshold, &field_);
  compress_gradients(params.compression, &field_);
  unsharp_gradients(params.unsharp_amount, params.unsharp_radius * float(depth.width), &field_);
  report.step_edges = field_.step_edges;
  report.gradient_ms = clock.lap_ms();

  PoissonParams solver;
  solver.tolerance = params.tolerance;
  solver.max_iterations = params.max_iterations;
  PoissonReport solved;
  coverage_mask(object_id, &covered_);
  solver_.integrate(field_.x, field_.y, covered_, solver, &result.height, &solved);
  report.iterations = solved.iterations;
  report.residual = solved.residual;
  report.converged = solved.converged;
  report.dct_ms = solved.dct_ms;
  report.solve_ms = solved.solve_ms;

  // Negative heights below a ten-thousandth of the range are solver noise around a rim at 0: clamped too,
  // but not counted.
  const float raw_max =
      std::max(0.0f, *std::max_element(result.height.pixels.begin(), result.height.pixels.end()));
  for (float& h : result.height.pixels) {
    if (h >= 0.0f) continue;
    if (h < -1e-4f * raw_max) ++report.clamped_pixels;
    h = 0.0f;
  }
  // The field was integrated in relative slope units over pixel steps: W of them make one relative unit.
  report.raw_max = raw_max / float(depth.width);
  if (raw_max > 0.0f) {
    const float scale = params.depth / raw_max;
    for (float& h : result.height.pixels) h *= scale;
    report.max_height = params.depth;
  }
  report.total_ms = total.elapsed_ms();
}

FormResult form_base(const Image<float>& depth, const Image<int32_t>& object_id, const FormParams& params) {
  FormResult result;
  FormBuilder().build(depth, object_id, params, &result);
  return result;
}

FormParams form_defaults(std::string_view style) {
  FormParams params;
  if (style == "clay") {
    params.depth = 0.12f;
  } else if (style == "bronze") {
    params.depth = 0.11f;
  } else if (style == "stone") {
    params.depth = 0.10f;
  } else if (style == "oil") {
    params.mode = FormMode::none;
  } else {
    throw UsageError("unknown style '" + std::string(style) + "' (expected oil, clay, bronze or stone)");
  }
  return params;
}

}  // namespace relievo
