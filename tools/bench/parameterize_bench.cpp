// Parameterisation benchmarks: the computed atlas (chart growing, LSCM per chart in parallel, distortion
// measures) of the Stanford bunny (69,451 triangles) and the Utah teapot (6,320), and Spot's texture
// coordinates cut into islands. The meshes are loaded once, outside the timing.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "mesh/load.h"
#include "parameterize/parameterize.h"

namespace relievo {
namespace {

const std::filesystem::path kShared(RELIEVO_SHARED_MODELS_DIR);
const std::filesystem::path kModels = std::filesystem::path(RELIEVO_SOURCE_DIR) / "models";

void run_computed(benchmark::State& state, const Mesh& mesh) {
  Parameterization p;
  for (auto _ : state) {
    p = compute_parameterization(mesh);
    benchmark::DoNotOptimize(p.corner_uv.data());
  }
  state.counters["charts"] = double(p.chart_count);
  state.counters["angle_deg"] = p.report.mean_angle_distortion;
  state.counters["area"] = p.report.mean_area_distortion;
  state.counters["flips"] = double(p.report.flipped_faces);
}

void BM_ParameterizeBunny(benchmark::State& state) {
  const auto path = kShared / "stanford-bunny.obj";
  if (!std::filesystem::exists(path))
    return state.SkipWithError("stanford-bunny.obj not found in the shared models folder");
  run_computed(state, load_mesh(path).mesh);
}
BENCHMARK(BM_ParameterizeBunny)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParameterizeTeapot(benchmark::State& state) { run_computed(state, load_mesh(kModels / "teapot.obj").mesh); }
BENCHMARK(BM_ParameterizeTeapot)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TexcoordIslandsSpot(benchmark::State& state) {
  const Mesh spot = load_mesh(kModels / "spot-textured" / "spot.obj").mesh;
  for (auto _ : state) benchmark::DoNotOptimize(texcoord_parameterization(spot, 0, nullptr));
}
BENCHMARK(BM_TexcoordIslandsSpot)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
