// Benchmarks of the stroke stage: Poisson sampling, merging.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/image.h"
#include "strokes/poisson_sampler.h"

namespace relievo {
namespace {

// A smooth detail field over the whole range [0, 1].
Image<float> wavy_detail(int size) {
  Image<float> detail(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      detail(x, y) = 0.5f + 0.5f * std::sin(float(x) * 0.013f) * std::cos(float(y) * 0.009f);
  return detail;
}

void BM_SamplePoisson(benchmark::State& state, float detail_value, int size = 1024) {
  Image<float> detail = detail_value < 0.0f ? wavy_detail(size) : Image<float>(size, size, detail_value);
  const Image<uint8_t> mask(size, size, 1);
  SamplerParams params;
  params.r_min = 2.0f;
  params.r_max = 8.0f;
  size_t samples = 0;
  for (auto _ : state) {
    SampleResult result = sample_poisson(detail, mask, params);
    samples += result.seeds.size();
    benchmark::DoNotOptimize(result.seeds.data());
  }
  state.counters["samples_per_s"] = benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
  state.counters["samples"] = double(samples) / double(state.iterations());
}
BENCHMARK_CAPTURE(BM_SamplePoisson, wavy_1024, -1.0f)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SamplePoisson, dense_1024, 1.0f)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SamplePoisson, sparse_1024, 0.0f)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SamplePoisson, dense_256, 1.0f, 256)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo
BENCHMARK_MAIN();
