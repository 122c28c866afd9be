// Benchmarks of the whole `relievo generate` job and of its compose / bake / render / export stages on the
// bundled default model (models/spot.ply) at 1024², plus a stroke-count sweep (2k → 100k strokes) that
// checks the cost per stroke stays flat. Run in a Release build:
//   relievo_bench_pipeline --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "compose/bake.h"
#include "compose/compose.h"
#include "core/report.h"
#include "export/generate.h"
#include "export/outline_glb.h"
#include "export/relief_glb.h"
#include "mesh/load.h"
#include "relief/build_meshes.h"
#include "render/outline_render.h"
#include "render/preview.h"
#include "strokes/make_strokes.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

fs::path default_model() {
  return fs::path(RELIEVO_SOURCE_DIR) / "models" / "spot.ply";
}
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("relievo_bench_" + name);
}

// The default model through canvas, strokes and meshes, once per style (the inputs of the later stages).
struct Fixture {
  LoadedMesh model;
  CanvasResult canvas;
  StrokeSet strokes;
  GenerateParams params;
  std::vector<StrokeMesh> meshes;
  Relief relief;
  ReliefMaps maps;
};

const Fixture& fixture(Style style) {
  static std::unique_ptr<Fixture> cache[4];
  std::unique_ptr<Fixture>& f = cache[int(style)];
  if (!f) {
    f = std::make_unique<Fixture>();
    f->params = style_preset(style);
    f->model = load_mesh(default_model());
    f->canvas = render_canvas(f->model.mesh, f->params.canvas);
    f->strokes = make_strokes(f->canvas.canvas, f->params.strokes, f->params.seed);
    f->meshes = build_stroke_meshes(f->strokes.strokes, f->strokes.groups, f->canvas.canvas.width,
                                    f->canvas.canvas.height, f->params.relief, f->params.style)
                    .meshes;
    f->relief = compose(f->meshes, {f->canvas.canvas.width, f->canvas.canvas.height}, f->params.compose);
    f->maps = bake(f->relief, f->params.bake);
  }
  return *f;
}

void BM_Generate(benchmark::State& state, Style style) {
  const GenerateParams params = style_preset(style);
  GenerateOptions quiet;
  quiet.quiet = true;
  double peak = 0.0;
  for (auto _ : state) {
    const GenerateResult result = generate(default_model(), scratch("generate"), params, quiet);
    benchmark::DoNotOptimize(result.files.size());
    peak = result.report["peak_memory_mib"].get<double>();
  }
  state.counters["peak_rss_mib"] = peak;
}
BENCHMARK_CAPTURE(BM_Generate, oil, Style::oil)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Generate, clay, Style::clay)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Compose(benchmark::State& state) {
  const Fixture& f = fixture(Style::oil);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        compose(f.meshes, {f.canvas.canvas.width, f.canvas.canvas.height}).report.painted_pixels);
  state.counters["meshes"] = double(f.meshes.size());
}
BENCHMARK(BM_Compose)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Bake(benchmark::State& state) {
  const Fixture& f = fixture(Style::oil);
  for (auto _ : state) benchmark::DoNotOptimize(bake(f.relief).report.height_mean);
}
BENCHMARK(BM_Bake)->Unit(benchmark::kMillisecond)->UseRealTime();

// The preview with the default light size (penumbra-filtered occluders) and with a point light; process
// CPU time, as the preview runs on every core.
void BM_Preview(benchmark::State& state, Style style, float light_size) {
  const Fixture& f = fixture(style);
  PreviewParams params;
  params.light = light_from_offset(f.params.light_offset, f.maps.aspect);
  params.light_size = light_size;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render_preview(f.maps, f.params.material.shading, params).report.shadowed_pixels);
}
BENCHMARK_CAPTURE(BM_Preview, oil, Style::oil, PreviewParams{}.light_size)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Preview, clay, Style::clay, PreviewParams{}.light_size)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Preview, oil_point_light, Style::oil, 0.0f)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Preview, clay_point_light, Style::clay, 0.0f)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

void BM_OutlineRender(benchmark::State& state) {
  const Fixture& f = fixture(Style::oil);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render_outline(f.model.mesh, f.canvas.camera, f.params.outline).report.outline_pixels);
}
BENCHMARK(BM_OutlineRender)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReliefGlb(benchmark::State& state) {
  const Fixture& f = fixture(Style::oil);
  fs::create_directories(scratch("glb"));
  size_t bytes = 0;
  for (auto _ : state)
    bytes = write_relief_glb(scratch("glb") / "relief.glb", f.relief, f.params.material).bytes;
  state.counters["mib"] = double(bytes) / (1024.0 * 1024.0);
  state.counters["triangles"] = double(f.relief.report.triangles);
}
BENCHMARK(BM_ReliefGlb)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OutlineGlb(benchmark::State& state) {
  const Fixture& f = fixture(Style::oil);
  fs::create_directories(scratch("glb"));
  for (auto _ : state)
    benchmark::DoNotOptimize(write_outline_glb(scratch("glb") / "outline.glb", f.model.mesh).bytes);
}
BENCHMARK(BM_OutlineGlb)->Unit(benchmark::kMillisecond)->UseRealTime();

// Strokes → meshes → compose at one stroke scale: sampler radii, stroke sizes and the merge window all
// scale with r (pixels), so the stroke count goes as 1/r². Reports the time per stroke.
void BM_StrokeSweep(benchmark::State& state) {
  const float r = float(state.range(0)) / 100.0f;
  const Fixture& f = fixture(Style::oil);
  StrokeParams params = f.params.strokes;
  params.sampler.r_min = params.sampler.r_max = r;
  params.shape.size_min = params.shape.size_max = 5.0f * r;
  params.merge.window_length = 3.0f * r;
  const int w = f.canvas.canvas.width, h = f.canvas.canvas.height;
  size_t strokes = 0, triangles = 0;
  for (auto _ : state) {
    const StrokeSet set = make_strokes(f.canvas.canvas, params);
    MeshingResult meshing = build_stroke_meshes(set.strokes, set.groups, w, h, f.params.relief);
    const Relief relief = compose(std::move(meshing.meshes), {w, h});
    strokes = set.strokes.size();
    triangles = relief.report.triangles;
  }
  state.counters["strokes"] = double(strokes);
  state.counters["triangles"] = double(triangles);
  state.counters["us_per_stroke"] = benchmark::Counter(
      double(strokes) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StrokeSweep)
    ->Arg(1000)
    ->Arg(400)
    ->Arg(200)
    ->Arg(120)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
