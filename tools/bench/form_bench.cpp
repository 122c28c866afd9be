// Form benchmarks: the bas-relief form base (gradients, compression, DCT guess, multigrid-preconditioned
// conjugate gradients) of a synthetic sphere-and-box canvas at 512² and 1024², reusing memory and from
// scratch, and its parts at 1024².
// The Spot benchmarks take the canvas `relievo generate models/spot-textured/spot_painted.obj --style clay`
// renders at 1024² and time what that command's form and agreement stages do.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "canvas/render_canvas.h"
#include "export/generate_params.h"
#include "form/dct_poisson.h"
#include "form/form_agreement.h"
#include "form/form_balance.h"
#include "form/form_base.h"
#include "form/form_shapes.h"
#include "form/gradient_field.h"
#include "mesh/load.h"
#include "pipeline/pipeline.h"

namespace relievo {
namespace {

// The form base with the default parameters (compression α = 1, no unsharp masking) on a builder that
// keeps its memory between calls, as a viewer re-computing the form after a camera move does.
void BM_FormBuilderSphereAndBox(benchmark::State& state) {
  const int side = int(state.range(0));
  const test::DepthScene scene = test::sphere_and_box(side, side);
  FormBuilder builder;
  FormResult result;
  for (auto _ : state) {
    builder.build(scene.depth, scene.object_id, FormParams{}, &result);
    benchmark::DoNotOptimize(result.height.pixels.data());
  }
  state.counters["iterations"] = result.report.iterations;
  state.counters["residual"] = result.report.residual;
  state.counters["gradient_ms"] = result.report.gradient_ms;
  state.counters["dct_ms"] = result.report.dct_ms;
  state.counters["solve_ms"] = result.report.solve_ms;
}
BENCHMARK(BM_FormBuilderSphereAndBox)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

// The whole form_base call from scratch: fresh buffers (allocation and first-touch page faults) every time.
void BM_FormBaseSphereAndBox(benchmark::State& state) {
  const int side = int(state.range(0));
  const test::DepthScene scene = test::sphere_and_box(side, side);
  FormReport report;
  for (auto _ : state) {
    FormResult result = form_base(scene.depth, scene.object_id);
    benchmark::DoNotOptimize(result.height.pixels.data());
    report = result.report;
  }
  state.counters["iterations"] = report.iterations;
  state.counters["residual"] = report.residual;
  state.counters["covered_px"] = double(report.covered_pixels);
}
BENCHMARK(BM_FormBaseSphereAndBox)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

// The same with unsharp masking of the compressed gradients (σ = 0.004 canvas widths).
void BM_FormBaseUnsharpSphereAndBox1024(benchmark::State& state) {
  const test::DepthScene scene = test::sphere_and_box(1024, 1024);
  FormParams params;
  params.unsharp_amount = 0.5f;
  for (auto _ : state)
    benchmark::DoNotOptimize(form_base(scene.depth, scene.object_id, params).height.pixels.data());
}
BENCHMARK(BM_FormBaseUnsharpSphereAndBox1024)->Unit(benchmark::kMillisecond);

// One DCT-II / DCT-III Poisson solve of the whole 1024² rectangle, plans and buffer kept.
void BM_NeumannDct1024(benchmark::State& state) {
  const test::DepthScene scene = test::sphere_and_box(1024, 1024);
  const GradientField field = depth_gradients(scene.depth, scene.object_id, 0.05f);
  NeumannDctSolver solver;
  Image<float> u;
  for (auto _ : state) {
    solver.solve(field.x, &u);
    benchmark::DoNotOptimize(u.pixels.data());
  }
}
BENCHMARK(BM_NeumannDct1024)->Unit(benchmark::kMillisecond);

// The agreement score of a 1024² form with its canvas (σ = 8 px blur, cosines, rank correlation).
void BM_FormAgreement1024(benchmark::State& state) {
  const test::DepthScene scene = test::sphere_and_box(1024, 1024);
  const Image<float> height = form_base(scene.depth, scene.object_id).height;
  for (auto _ : state)
    benchmark::DoNotOptimize(form_agreement(height, scene.depth, scene.object_id).spearman);
}
BENCHMARK(BM_FormAgreement1024)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The clay canvas of the default model (textured Spot) at 1024², rendered once.
const Canvas& spot_canvas() {
  static std::unique_ptr<CanvasResult> canvas;
  if (!canvas) {
    const GenerateParams params = style_preset(Style::clay);
    const LoadedMesh model =
        load_mesh(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models" / "spot-textured" / "spot_painted.obj");
    canvas = std::make_unique<CanvasResult>(render_canvas(model.mesh, params.canvas));
  }
  return canvas->canvas;
}

// The clay form of Spot from scratch, as the pipeline's form stage computes it.
void BM_FormBaseSpot1024(benchmark::State& state) {
  const Canvas& canvas = spot_canvas();
  const FormParams params = form_defaults("clay");
  FormReport report;
  for (auto _ : state) {
    FormResult result = form_base(canvas, params);
    benchmark::DoNotOptimize(result.height.pixels.data());
    report = result.report;
  }
  state.counters["iterations"] = report.iterations;
  state.counters["gradient_ms"] = report.gradient_ms;
  state.counters["dct_ms"] = report.dct_ms;
  state.counters["solve_ms"] = report.solve_ms;
}
BENCHMARK(BM_FormBaseSpot1024)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The agreement of Spot's clay form with its canvas (what the pipeline scores after baking).
void BM_FormAgreementSpot1024(benchmark::State& state) {
  const Canvas& canvas = spot_canvas();
  const Image<float> height = form_base(canvas, form_defaults("clay")).height;
  Agreement agreement;
  for (auto _ : state) {
    agreement = form_agreement(height, canvas.depth, canvas.object_id);
    benchmark::DoNotOptimize(agreement.spearman);
  }
  state.counters["cosine"] = agreement.gradient_cosine;
  state.counters["spearman"] = agreement.spearman;
}
BENCHMARK(BM_FormAgreementSpot1024)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Balancing Spot's clay form under its ~1500 stroke meshes (~0.9 M triangles), as the pipeline does
// after the meshes stage; every repetition starts from the unbalanced base.
void BM_FormBalanceSpot1024(benchmark::State& state) {
  static std::unique_ptr<PipelineResult> run;
  if (!run) {
    GenerateParams params = style_preset(Style::clay);
    params.form.balance = 0.0f;  // the base as solved
    const LoadedMesh model =
        load_mesh(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models" / "spot-textured" / "spot_painted.obj");
    run = std::make_unique<PipelineResult>(
        run_pipeline(model.mesh, params, {.until = Stage::meshes, .keep_canvas = true}));
  }
  Image<uint8_t> covered(run->width, run->height);
  for (size_t k = 0; k < covered.pixels.size(); ++k) covered.pixels[k] = run->canvas.canvas.object_id.pixels[k] >= 0;
  FormBalanceParams params;
  params.depth = form_defaults("clay").depth;
  Image<float> base;
  FormBalanceReport report;
  for (auto _ : state) {
    state.PauseTiming();
    base = run->form.height;
    state.ResumeTiming();
    report = balance_form(run->meshing.meshes, covered, params, &base);
    benchmark::DoNotOptimize(base.pixels.data());
  }
  state.counters["mean_thickness"] = report.mean_thickness;
}
BENCHMARK(BM_FormBalanceSpot1024)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
