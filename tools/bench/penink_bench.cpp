// Pen-and-ink benchmarks: the whole `relievo penink` job after loading — canvas with its surface layers,
// target tone, stretching tables, line layout, stroke paths traced and clipped, ink, the PNG raster and
// the SVG text — at 1024² on the textured Spot (its TEXCOORD_0) and on a UV sphere. The Utah teapot has
// no texture coordinates, so it waits for a computed parameterisation. Run with --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "penink/penink_helpers.h"
#include "mesh/load.h"
#include "penink/domain.h"
#include "penink/penink.h"
#include "pipeline/pipeline.h"
#include "vector/polygon_raster.h"
#include "vector/svg_writer.h"

namespace relievo {
namespace {

const Mesh& spot() {
  static const Mesh mesh =
      load_mesh(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models/spot-textured/spot_painted.obj").mesh;
  return mesh;
}

const Mesh& sphere() {
  static const Mesh mesh = test::make_uv_sphere(1.0f, 96, 192);
  return mesh;
}

void run_job(benchmark::State& state, const Mesh& mesh, float yaw, PeninkTexture texture) {
  PipelineParams params;  // 1024², default light
  params.canvas.framing.yaw_degrees = yaw;
  params.canvas.surface_layers = true;
  PeninkParams penink;
  penink.thickness_max = 3.0f;  // the command's default, 0.003 canvas widths
  penink.ink.thickness_min = 0.4f;
  penink.texture = texture;
  size_t svg_bytes = 0, strokes = 0;
  for (auto _ : state) {
    StageTimer timer;
    const SurfaceDomain domain = penink_domain(mesh, nullptr);
    const PipelineResult canvas = run_pipeline(mesh, params, {.until = Stage::canvas, .timer = &timer});
    const PeninkResult art = render_penink(mesh, canvas.canvas, domain, penink, {}, 1, &timer);
    benchmark::DoNotOptimize(grey8(rasterize_drawing(art.drawing)));
    svg_bytes = svg_document(art.drawing).size();
    strokes = art.plotter_strokes.size();
  }
  state.counters["svg_MB"] = double(svg_bytes) / 1e6;
  state.counters["strokes"] = double(strokes);
}

void BM_PeninkSpot1024(benchmark::State& state) { run_job(state, spot(), 150.0f, PeninkTexture::hatch); }
BENCHMARK(BM_PeninkSpot1024)->Unit(benchmark::kMillisecond);

void BM_PeninkSpotCrosshatch1024(benchmark::State& state) {
  run_job(state, spot(), 150.0f, PeninkTexture::crosshatch);
}
BENCHMARK(BM_PeninkSpotCrosshatch1024)->Unit(benchmark::kMillisecond);

void BM_PeninkSphere1024(benchmark::State& state) { run_job(state, sphere(), 30.0f, PeninkTexture::hatch); }
BENCHMARK(BM_PeninkSphere1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
