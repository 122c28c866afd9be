// Pencil-sketch benchmarks: the whole sketch after loading — tone, L/L feature lines, stroke paths,
// paper, pencil deposit, wiping — of a bundled photograph (models/photos/coffee.jpg) resampled to
// 512² and 1024², and the L/L operators alone at 1024². Run with --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true (medians).
#include <benchmark/benchmark.h>

#include <string>

#include "core/file_io.h"
#include "mesh/texture.h"
#include "sketch/sketch.h"

namespace relievo {
namespace {

const Image<float>& coffee() {
  static const Image<float> image = [] {
    const std::vector<uint8_t> bytes =
        read_file(std::string(RELIEVO_SOURCE_DIR) + "/models/photos/coffee.jpg");
    return luminance_of(decode_texture(bytes.data(), bytes.size()).image);
  }();
  return image;
}

void BM_SketchCoffee(benchmark::State& state) {
  const int size = int(state.range(0));
  SketchInput input;
  input.luminance = resample(coffee(), size, size);
  SketchCounts counts;
  for (auto _ : state) {
    const SketchResult sketch = render_sketch(input, SketchParams{}, 1);
    benchmark::DoNotOptimize(sketch.picture.pixels.data());
    counts = sketch.counts;
  }
  state.counters["strokes"] = double(counts.strokes);
  state.counters["graphite_points"] = double(counts.graphite_points);
}
BENCHMARK(BM_SketchCoffee)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FeatureLinesCoffee1024(benchmark::State& state) {
  const Image<float> image = resample(coffee(), 1024, 1024);
  for (auto _ : state) benchmark::DoNotOptimize(feature_lines(image).edges);
}
BENCHMARK(BM_FeatureLinesCoffee1024)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
