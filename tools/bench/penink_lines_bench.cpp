// Pen-and-ink outline and shadow benchmarks: extract_outlines (the planar map's edges by type, the
// teapot's creases, linking, smoothing, widths) and shadow_mask (the light's depth map and the test of
// every covered pixel) on the Utah teapot's 1024² canvas with the default light. Run with
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "canvas/render_canvas.h"
#include "mesh/load.h"
#include "penink/outlines.h"
#include "penink/shadow_map.h"

namespace relievo {
namespace {

struct TeapotCanvas {
  Mesh mesh;
  CanvasResult canvas;
};

const TeapotCanvas& teapot() {
  static const TeapotCanvas scene = [] {
    TeapotCanvas s;
    s.mesh = load_mesh(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models" / "teapot.obj").mesh;
    CanvasParams params;  // 1024², default framing and light
    s.canvas = render_canvas(s.mesh, params);
    return s;
  }();
  return scene;
}

void BM_ExtractOutlinesTeapot1024(benchmark::State& state) {
  const TeapotCanvas& s = teapot();
  size_t paths = 0;
  for (auto _ : state) {
    const std::vector<OutlinePath> outlines = extract_outlines(s.canvas.canvas, s.canvas.camera, s.mesh);
    paths = outlines.size();
    benchmark::DoNotOptimize(outlines.data());
  }
  state.counters["paths"] = double(paths);
}
BENCHMARK(BM_ExtractOutlinesTeapot1024)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ShadowMaskTeapot1024(benchmark::State& state) {
  const TeapotCanvas& s = teapot();
  size_t shadowed = 0;
  for (auto _ : state) {
    const ShadowResult shadow = shadow_mask(s.canvas.canvas, s.canvas.camera, s.mesh);
    shadowed = shadow.shadowed_pixels;
    benchmark::DoNotOptimize(shadow.mask.pixels.data());
  }
  state.counters["shadowed"] = double(shadowed);
}
BENCHMARK(BM_ShadowMaskTeapot1024)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
