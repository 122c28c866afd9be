// Mesh benchmarks: loading the Stanford bunny (OBJ, 35,947 vertices / 69,451 faces) and the bundled painted
// Spot (binary PLY), principal curvatures of the bunny, painting Spot by its rules, and writing PLY / GLB.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "mesh/curvature.h"
#include "mesh/load.h"
#include "mesh/paint.h"
#include "mesh/save.h"
#include "mesh/triangulate_polygon.h"

namespace relievo {
namespace {

const std::filesystem::path kShared(RELIEVO_SHARED_MODELS_DIR);
const std::filesystem::path kModels = std::filesystem::path(RELIEVO_SOURCE_DIR) / "models";

void BM_LoadBunnyObj(benchmark::State& state) {
  const auto path = kShared / "stanford-bunny.obj";
  if (!std::filesystem::exists(path))
    return state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
  for (auto _ : state) benchmark::DoNotOptimize(load_mesh(path));
}
BENCHMARK(BM_LoadBunnyObj)->Unit(benchmark::kMillisecond);

void BM_LoadSpotPly(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(load_mesh(kModels / "spot.ply"));
}
BENCHMARK(BM_LoadSpotPly)->Unit(benchmark::kMillisecond);

void BM_PrincipalCurvaturesBunny(benchmark::State& state) {
  const auto path = kShared / "stanford-bunny.obj";
  if (!std::filesystem::exists(path))
    return state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
  const Mesh bunny = load_mesh(path).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(principal_curvatures(bunny));
}
BENCHMARK(BM_PrincipalCurvaturesBunny)->Unit(benchmark::kMillisecond);

void BM_PaintSpot(benchmark::State& state) {
  const Mesh spot = load_mesh(kModels / "spot.obj").mesh;
  const PaintRules rules = read_paint_rules(kModels / "spot.paint.json");
  for (auto _ : state) benchmark::DoNotOptimize(paint_mesh(spot, rules));
}
BENCHMARK(BM_PaintSpot)->Unit(benchmark::kMillisecond);

// Ear clipping of a comb: `teeth` teeth, 4 corners each, half of them reflex.
void BM_TriangulateComb(benchmark::State& state) {
  const int teeth = int(state.range(0));
  std::vector<glm::vec3> positions = {{0.0f, 0.0f, 0.0f}, {float(2 * teeth - 1), 0.0f, 0.0f}};
  for (int k = teeth - 1; k >= 0; --k) {
    positions.push_back({float(2 * k + 1), 3.0f, 0.0f});
    positions.push_back({float(2 * k), 3.0f, 0.0f});
    if (k > 0) {
      positions.push_back({float(2 * k), 1.0f, 0.0f});
      positions.push_back({float(2 * k - 1), 1.0f, 0.0f});
    }
  }
  std::vector<uint32_t> polygon(positions.size());
  for (size_t k = 0; k < polygon.size(); ++k) polygon[k] = uint32_t(k);
  std::vector<glm::uvec3> triangles;
  for (auto _ : state) {
    triangles.clear();
    benchmark::DoNotOptimize(triangulate_polygon(positions, polygon, triangles));
  }
  state.counters["corners"] = double(polygon.size());
}
BENCHMARK(BM_TriangulateComb)->Arg(10)->Arg(250)->Unit(benchmark::kMicrosecond);

void BM_EncodePlyBunny(benchmark::State& state) {
  const auto path = kShared / "stanford-bunny.obj";
  if (!std::filesystem::exists(path))
    return state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
  const Mesh bunny = load_mesh(path).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(encode_ply(bunny));
}
BENCHMARK(BM_EncodePlyBunny)->Unit(benchmark::kMillisecond);

void BM_EncodeGlbBunny(benchmark::State& state) {
  const auto path = kShared / "stanford-bunny.obj";
  if (!std::filesystem::exists(path))
    return state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
  const Mesh bunny = load_mesh(path).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(encode_glb(bunny));
}
BENCHMARK(BM_EncodeGlbBunny)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
