#include "form/form_base.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
  require(params.max_solve_width >= 16,
          "solve width must be >= 16, got " + std::to_string(params.max_solve_width));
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

// The depth and object ids reduced by f×f blocks: a block is covered when any of its pixels is, and takes
// the object id of its nearest pixel and the mean depth of its pixels of that id that are no step away
// from the nearest (one surface), so occlusion steps stay steps.
void reduce_blocks(const Image<float>& depth, const Image<int32_t>& object_id, int f, float step_threshold,
                   Image<float>* small_depth, Image<int32_t>* small_id) {
  const int w = (depth.width + f - 1) / f, h = (depth.height + f - 1) / f;
  small_depth->reset(w, h, 0.0f);
  small_id->reset(w, h, -1);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int x1 = std::min(depth.width, (i + 1) * f), y1 = std::min(depth.height, (j + 1) * f);
      float nearest = std::numeric_limits<float>::max();
      int32_t id = -1;
      for (int y = j * f; y < y1; ++y)
        for (int x = i * f; x < x1; ++x)
          if (object_id(x, y) >= 0 && depth(x, y) < nearest) {
            nearest = depth(x, y);
            id = object_id(x, y);
          }
      if (id < 0) continue;
      double sum = 0.0;
      int count = 0;
      for (int y = j * f; y < y1; ++y)
        for (int x = i * f; x < x1; ++x)
          if (object_id(x, y) == id && !is_depth_step(nearest, depth(x, y), step_threshold)) {
            sum += depth(x, y);
            ++count;
          }
      (*small_depth)(i, j) = float(sum / count);
      (*small_id)(i, j) = id;
    }
}

// The solve grid's height interpolated back onto the canvas's covered pixels (0 elsewhere).
void expand_blocks(const Image<float>& small, const Image<int32_t>& object_id, int f, Image<float>* height) {
  height->reset(object_id.width, object_id.height, 0.0f);
  const float to_small = 1.0f / float(f);
  for (int y = 0; y < height->height; ++y)
    for (int x = 0; x < height->width; ++x)
      if (object_id(x, y) >= 0)
        (*height)(x, y) = sample_bilinear(small, {(float(x) + 0.5f) * to_small, (float(y) + 0.5f) * to_small});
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
  int f = 1;
  while ((depth.width + f - 1) / f > params.max_solve_width) f *= 2;
  report.solve_factor = f;
  if (f > 1) reduce_blocks(depth, object_id, f, params.step_threshold, &small_depth_, &small_id_);
  const Image<float>& solve_depth = f > 1 ? small_depth_ : depth;
  const Image<int32_t>& solve_id = f > 1 ? small_id_ : object_id;
  depth_gradients(solve_depth, solve_id, params.step_threshold, &field_);
  compress_gradients(params.compression, &field_);
  unsharp_gradients(params.unsharp_amount, params.unsharp_radius * float(solve_depth.width), &field_);
  report.step_edges = field_.step_edges;
  report.gradient_ms = clock.lap_ms();

  PoissonParams solver;
  solver.tolerance = params.tolerance;
  solver.max_iterations = params.max_iterations;
  PoissonReport solved;
  coverage_mask(solve_id, &covered_);
  Image<float>& solved_height = f > 1 ? small_height_ : result.height;
  solver_.integrate(field_.x, field_.y, covered_, solver, &solved_height, &solved);
  if (f > 1) expand_blocks(small_height_, object_id, f, &result.height);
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
  report.raw_max = raw_max / float(solve_depth.width);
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
