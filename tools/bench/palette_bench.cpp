// Palette benchmarks: a colour chart from 20 images of 1024² — decoded in memory (CIELAB histogram and
// weighted k-means) and read from PNG files (the bundled Spot texture, 1024², twenty times: decoding
// included) — and the mapping of a painting's stroke colours onto a chart. Run with
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/rng.h"
#include "helpers.h"
#include "palette/apply_palette.h"
#include "palette/chart_from_images.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

constexpr int kImages = 20;
constexpr int kSide = 1024;

// Smooth colour fields with noise, like photographs of paintings: many distinct colours per image.
Image<Rgba8> painting_like(uint64_t seed) {
  Image<Rgba8> image(kSide, kSide);
  Rng rng(seed);
  const float phase[3] = {rng.uniform(0.0f, 6.3f), rng.uniform(0.0f, 6.3f), rng.uniform(0.0f, 6.3f)};
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      Rgba8& p = image(x, y);
      for (int c = 0; c < 3; ++c) {
        const float wave =
            0.5f + 0.45f * std::sin(phase[c] + 0.004f * float(x * (c + 1)) + 0.003f * float(y * (3 - c)));
        p[c] = uint8_t(std::clamp(int(wave * 255.0f) + int(rng.below(17)) - 8, 0, 255));
      }
      p.a = 255;
    }
  return image;
}

void BM_ChartFrom20DecodedImages1024(benchmark::State& state) {
  std::vector<Image<Rgba8>> images;
  for (int k = 0; k < kImages; ++k) images.push_back(painting_like(uint64_t(k + 1)));
  ChartFromImagesParams params;
  params.colors = int(state.range(0));
  ChartFromImagesReport report;
  for (auto _ : state) benchmark::DoNotOptimize(chart_from_images(images, params, 1, &report));
  state.counters["bins"] = double(report.occupied_bins);
  state.counters["iterations"] = report.iterations;
  state.counters["Mpixels/s"] = benchmark::Counter(double(kImages) * kSide * kSide * 1e-6,
                                                   benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ChartFrom20DecodedImages1024)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ChartFrom20SpotTexturePngs(benchmark::State& state) {
  const fs::path texture = fs::path(RELIEVO_SOURCE_DIR) / "models/spot-textured/spot_texture.png";
  const std::vector<fs::path> files(kImages, texture);
  ChartFromImagesParams params;
  params.colors = 8;
  for (auto _ : state) benchmark::DoNotOptimize(chart_from_image_files(files, params, 1));
}
BENCHMARK(BM_ChartFrom20SpotTexturePngs)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ApplyPalette(benchmark::State& state) {
  StrokeSet strokes;
  Rng rng(2);
  strokes.strokes.resize(size_t(state.range(0)));
  for (Stroke& s : strokes.strokes) s.color = {rng.uniform(), rng.uniform(), rng.uniform()};
  strokes.groups.resize(strokes.strokes.size() / 8);
  PaletteParams params;
  params.chart = "vangogh";
  resolve_palette(&params);
  params.mood.energetic = 0.5f;
  for (auto _ : state) {
    StrokeSet copy = strokes;
    benchmark::DoNotOptimize(apply_palette(params, &copy));
  }
}
BENCHMARK(BM_ApplyPalette)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
