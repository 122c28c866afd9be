// Line-art benchmarks: the whole `relievo lineart` job after loading — canvas, curvature, frame buffer,
// filters, silhouettes, segmentation, fishbones, tone mapping, the PNG raster and the SVG text — on the
// Stanford bunny at 1024², and the SVG's size; and the engraving's ridges of that drawing (the visible
// black and every piece through the relief path). Run with --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

#include "lineart/lineart.h"
#include "lineart/ridges.h"
#include "mesh/load.h"
#include "pipeline/pipeline.h"
#include "vector/polygon_raster.h"
#include "vector/svg_writer.h"

namespace relievo {
namespace {

const std::optional<Mesh>& bunny() {
  static const std::optional<Mesh> mesh = []() -> std::optional<Mesh> {
    const std::filesystem::path path =
        std::filesystem::path(RELIEVO_SHARED_MODELS_DIR) / "stanford-bunny.obj";
    if (!std::filesystem::exists(path)) return std::nullopt;
    return load_mesh(path).mesh;
  }();
  return mesh;
}

void BM_LineartBunny1024(benchmark::State& state) {
  if (!bunny()) {
    state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
    return;
  }
  PipelineParams params;  // 1024², default framing and light
  size_t svg_bytes = 0, strokes = 0;
  for (auto _ : state) {
    StageTimer timer;
    const PipelineResult canvas = run_pipeline(*bunny(), params, {.until = Stage::canvas, .timer = &timer});
    const LineartResult art = render_lineart(*bunny(), canvas.canvas, LineartParams{}, params.seed, timer);
    benchmark::DoNotOptimize(rasterize_drawing(art.drawing));
    svg_bytes = svg_document(art.drawing).size();
    strokes = art.counts.hatches + art.counts.cross_hatches + art.counts.silhouettes;
  }
  state.counters["svg_MB"] = double(svg_bytes) / 1e6;
  state.counters["strokes"] = double(strokes);
}
BENCHMARK(BM_LineartBunny1024)->Unit(benchmark::kMillisecond);

void BM_LineartRidgesBunny1024(benchmark::State& state) {
  if (!bunny()) {
    state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
    return;
  }
  PipelineParams params;
  StageTimer timer;
  const PipelineResult canvas = run_pipeline(*bunny(), params, {.until = Stage::canvas, .timer = &timer});
  const LineartResult art = render_lineart(*bunny(), canvas.canvas, LineartParams{}, params.seed, timer);
  RidgeReport report;
  for (auto _ : state) {
    const Ridges ridges =
        engrave_ridges(visible_black(painted_strokes(art)), art.drawing.width, art.drawing.height);
    report = ridges.report;
  }
  state.counters["ridges"] = double(report.ridges);
  state.counters["triangles"] = double(report.triangles);
}
BENCHMARK(BM_LineartRidgesBunny1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
