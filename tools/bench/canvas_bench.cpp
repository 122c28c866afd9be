// Canvas benchmarks: the G-buffer pass on the Stanford bunny at 1024², the bare rasterizer, and the exact
// distance transform at 1024². Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <vector>

#include "canvas/distance_transform.h"
#include "canvas/raster.h"
#include "canvas/render_canvas.h"
#include "canvas/tile_order.h"
#include "core/rng.h"
#include "mesh/load.h"

namespace relievo {
namespace {

// The bunny, loaded once; nullopt when the shared models are absent.
const std::optional<Mesh>& bunny() {
  static const std::optional<Mesh> mesh = []() -> std::optional<Mesh> {
    const std::filesystem::path path = std::filesystem::path(RELIEVO_SHARED_MODELS_DIR) / "stanford-bunny.obj";
    if (!std::filesystem::exists(path)) return std::nullopt;
    return load_mesh(path).mesh;
  }();
  return mesh;
}

// The G-buffer pass as render_canvas reports it (raster_ms: transform, draw order, rasterization with
// shading, view depth, silhouettes; no distance transform), on a renderer that keeps its memory, as a
// viewer re-rendering does. Single-threaded.
void BM_CanvasGBufferBunny1024(benchmark::State& state) {
  if (!bunny()) {
    state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
    return;
  }
  CanvasRenderer renderer;
  CanvasResult result;
  const CanvasParams params;  // 1024², default framing and light
  for (auto _ : state) {
    renderer.render(*bunny(), params, &result);
    state.SetIterationTime(result.report.raster_ms / 1000.0);
  }
  state.counters["triangles"] = double(bunny()->triangles.size());
  state.counters["covered_px"] = double(result.report.covered_pixels);
}
BENCHMARK(BM_CanvasGBufferBunny1024)->UseManualTime()->Unit(benchmark::kMillisecond);

// The whole render_canvas call from scratch: fresh layers (allocation and first-touch page faults),
// G-buffer, distance transform, gradient and tangent.
void BM_RenderCanvasBunny1024Fresh(benchmark::State& state) {
  if (!bunny()) {
    state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(render_canvas(*bunny()).report.covered_pixels);
}
BENCHMARK(BM_RenderCanvasBunny1024Fresh)->Unit(benchmark::kMillisecond);

// The bare rasterizer: clip-space triangles in screen-tile order, back faces culled, z-buffer and a
// triangle-id write per fragment (what a visibility buffer or a CPU outline pass costs).
void BM_RasterizeBunnyVisibility1024(benchmark::State& state) {
  if (!bunny()) {
    state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
    return;
  }
  const Mesh& mesh = *bunny();
  const Camera camera = frame_bounding_sphere(bounding_sphere(mesh));
  const glm::mat4 vp = camera.view_projection();
  std::vector<glm::vec4> clip(mesh.positions.size());
  Image<float> depth(camera.width, camera.height);
  Image<int32_t> id(camera.width, camera.height);
  ScreenTileOrder order;
  RasterOptions options;
  options.cull = CullMode::none;  // the order drops back faces
  for (auto _ : state) {
    for (size_t i = 0; i < clip.size(); ++i) clip[i] = vp * glm::vec4(mesh.positions[i], 1.0f);
    std::fill(depth.pixels.begin(), depth.pixels.end(), std::numeric_limits<float>::infinity());
    std::fill(id.pixels.begin(), id.pixels.end(), -1);
    for (const uint32_t f : order.sort(mesh.triangles, clip, camera.width, camera.height, false)) {
      const glm::uvec3 t = mesh.triangles[f];
      rasterize_triangle({clip[t.x], clip[t.y], clip[t.z]}, depth, options,
                         [&](const Fragment& fragment) { id(fragment.x, fragment.y) = int32_t(f); });
    }
    benchmark::DoNotOptimize(id.pixels.data());
  }
}
BENCHMARK(BM_RasterizeBunnyVisibility1024)->Unit(benchmark::kMillisecond);

// The exact distance transform at 1024² of a silhouette-like mask: the outline of the bunny when the
// model is there, else the boundaries of random discs.
void BM_DistanceTransform1024(benchmark::State& state) {
  Image<uint8_t> seeds;
  if (bunny()) {
    CanvasParams params;
    seeds = render_canvas(*bunny(), params).canvas.silhouette;
  } else {
    seeds = Image<uint8_t>(1024, 1024, uint8_t(0));
    Rng rng(1, 0);
    for (int k = 0; k < 40; ++k) {
      const float cx = rng.uniform(0, 1024), cy = rng.uniform(0, 1024), r = rng.uniform(20, 200);
      for (int a = 0; a < 4096; ++a) {
        const float t = float(a) * 6.2831853f / 4096.0f;
        const int x = int(cx + r * std::cos(t)), y = int(cy + r * std::sin(t));
        if (seeds.contains(x, y)) seeds(x, y) = 1;
      }
    }
  }
  Image<float> distance;
  for (auto _ : state) {
    distance_transform(seeds, &distance);
    benchmark::DoNotOptimize(distance.pixels.data());
  }
}
BENCHMARK(BM_DistanceTransform1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
