// Benchmarks of the stroke stage: Poisson sampling, merging.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/image.h"
#include "strokes/make_strokes.h"
#include "strokes/merge_strokes.h"
#include "strokes/planar_render.h"
#include "strokes/poisson_sampler.h"
#include "strokes/shape_strokes.h"
#include "strokes/synthetic_canvas.h"  // tests/strokes: canvases built in code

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

// A 1024² canvas of one shaded disc with the wavy detail field.
const Canvas& disc_canvas() {
  static const Canvas canvas = test::make_disc_canvas(1024, 1024, {{{512.0f, 512.0f}, 490.0f, 0}}, [](float x, float y) {
    return 0.5f + 0.5f * std::sin(x * 0.013f) * std::cos(y * 0.009f);
  });
  return canvas;
}

// Exactly `count` strokes shaped on the disc canvas from seeds of radius r.
std::vector<Stroke> disc_strokes(size_t count, float r) {
  const Canvas& canvas = disc_canvas();
  SamplerParams params;
  params.r_min = params.r_max = r;
  std::vector<Seed> seeds = sample_poisson(canvas.detail, test::coverage_mask(canvas), params).seeds;
  seeds.resize(std::min(seeds.size(), count));
  return shape_strokes(canvas, seeds).strokes;
}

void BM_MergeStrokes(benchmark::State& state) {
  const std::vector<Stroke> strokes = disc_strokes(50000, 3.0f);
  size_t groups = 0;
  for (auto _ : state) {
    MergeResult result = merge_strokes(strokes);
    groups = result.groups.size();
    benchmark::DoNotOptimize(result.groups.data());
  }
  state.counters["strokes"] = double(strokes.size());
  state.counters["groups"] = double(groups);
}
BENCHMARK(BM_MergeStrokes)->Unit(benchmark::kMillisecond);

void BM_ShapeStrokes(benchmark::State& state) {
  const Canvas& canvas = disc_canvas();
  SamplerParams params;
  params.r_min = params.r_max = 3.0f;
  const std::vector<Seed> seeds = sample_poisson(canvas.detail, test::coverage_mask(canvas), params).seeds;
  for (auto _ : state) benchmark::DoNotOptimize(shape_strokes(canvas, seeds).strokes.data());
  state.counters["strokes"] = double(seeds.size());
}
BENCHMARK(BM_ShapeStrokes)->Unit(benchmark::kMillisecond);

void BM_MakeStrokes(benchmark::State& state) {
  size_t strokes = 0;
  for (auto _ : state) {
    StrokeSet set = make_strokes(disc_canvas());
    strokes = set.strokes.size();
    benchmark::DoNotOptimize(set.groups.data());
  }
  state.counters["strokes"] = double(strokes);
}
BENCHMARK(BM_MakeStrokes)->Unit(benchmark::kMillisecond);

void BM_RenderPlanar(benchmark::State& state) {
  const StrokeSet set = make_strokes(disc_canvas());
  for (auto _ : state) benchmark::DoNotOptimize(render_planar(set.strokes, 1024, 1024).color.pixels.data());
  state.counters["strokes"] = double(set.strokes.size());
}
BENCHMARK(BM_RenderPlanar)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo
BENCHMARK_MAIN();
