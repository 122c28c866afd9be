// Benchmarks of the relief stage: one 64-point group outline through triangulate + spine + inflate + 10
// smoothing passes (target ≤ 0.2 ms median), its stages one by one, the outline of a group, and 1,000
// groups through the whole stage on 2 threads (target ≤ 0.2 s).
#include <benchmark/benchmark.h>

#include "relief/build_meshes.h"
#include "mesh/normals.h"
#include "relief/outline_shapes.h"
#include "relief/triangulate.h"

namespace relievo {

namespace {

constexpr int kCanvasWidth = 1024, kCanvasHeight = 768;

// A realistic group (5 merged strokes of ~20 px) and its outline resampled to exactly 64 points.
struct Sample {
  std::vector<Stroke> strokes;
  Group group;
  Polygon polygon;
};

const Sample& sample() {
  static const Sample s = [] {
    Sample out;
    std::vector<glm::vec2> path;
    for (int i = 0; i < 5; ++i) path.push_back({400.0f + 7.0f * float(i), 300.0f + 0.6f * float(i * i)});
    out.strokes =
        test::strokes_along(path, 20.0f, 0.7f, {glm::vec3(0.8f, 0.3f, 0.2f), glm::vec3(0.7f, 0.4f, 0.2f)});
    out.group = test::group_of(0, 5);
    const Outline o = outline_group(out.strokes, out.group, kCanvasWidth, kCanvasHeight);
    out.polygon.add_loop(resample_closed(o.polygons.at(0).loop(0), 0.0f, 64, 64));
    return out;
  }();
  return s;
}

ReliefParams ten_passes() {
  ReliefParams p;
  p.smooth.iterations = 10;
  return p;
}

void BM_Group64_TriangulateSpineInflateSmooth10(benchmark::State& state) {
  const Polygon& polygon = sample().polygon;
  const ReliefParams params = ten_passes();
  size_t triangles = 0;
  for (auto _ : state) {
    StrokeMesh mesh;
    std::string reason;
    if (!mesh_polygon(polygon, {}, glm::vec3(0.5f), params, &mesh, &reason))
      state.SkipWithError(reason.c_str());
    triangles = mesh.triangles.size();
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.counters["points"] = double(polygon.points.size());
  state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_Group64_TriangulateSpineInflateSmooth10)->Unit(benchmark::kMicrosecond);

void BM_Group64_Triangulate(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(triangulate(sample().polygon).mesh.triangles.data());
}
BENCHMARK(BM_Group64_Triangulate)->Unit(benchmark::kMicrosecond);

void BM_Group64_Spine(benchmark::State& state) {
  const FlatMesh flat = triangulate(sample().polygon).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(spine(flat).triangles.data());
}
BENCHMARK(BM_Group64_Spine)->Unit(benchmark::kMicrosecond);

void BM_Group64_Inflate(benchmark::State& state) {
  const SpineMesh s = spine(triangulate(sample().polygon).mesh);
  for (auto _ : state) benchmark::DoNotOptimize(inflate(s, {}, glm::vec3(0.5f)).mesh.positions.data());
}
BENCHMARK(BM_Group64_Inflate)->Unit(benchmark::kMicrosecond);

void BM_Group64_Smooth10(benchmark::State& state) {
  const StrokeMesh mesh = inflate(spine(triangulate(sample().polygon).mesh), {}, glm::vec3(0.5f)).mesh;
  SmoothParams params;
  params.iterations = 10;
  for (auto _ : state) {
    StrokeMesh copy = mesh;
    benchmark::DoNotOptimize(smooth(&copy, params).roughness_after);
  }
}
BENCHMARK(BM_Group64_Smooth10)->Unit(benchmark::kMicrosecond);

void BM_Group64_Normals(benchmark::State& state) {
  StrokeMesh mesh = inflate(spine(triangulate(sample().polygon).mesh), {}, glm::vec3(0.5f)).mesh;
  smooth(&mesh, SmoothParams{.iterations = 10});
  for (auto _ : state) benchmark::DoNotOptimize(fast_vertex_normals(mesh.positions, mesh.triangles).data());
}
BENCHMARK(BM_Group64_Normals)->Unit(benchmark::kMicrosecond);

void BM_OutlineGroup(benchmark::State& state) {
  const Sample& s = sample();
  for (auto _ : state)
    benchmark::DoNotOptimize(outline_group(s.strokes, s.group, kCanvasWidth, kCanvasHeight).polygons.data());
}
BENCHMARK(BM_OutlineGroup)->Unit(benchmark::kMicrosecond);

// 1,000 realistic groups (3–8 strokes each), outline included, on `threads` threads.
void BM_Groups1000(benchmark::State& state) {
  static const auto scene = [] {
    std::pair<std::vector<Stroke>, std::vector<Group>> out;
    Rng rng(1, 0);
    for (int g = 0; g < 1000; ++g) {
      const std::vector<Stroke> strokes =
          test::random_group_strokes(rng, {rng.uniform(40.0f, 980.0f), rng.uniform(40.0f, 720.0f)});
      out.second.push_back(test::group_of(uint32_t(out.first.size()), uint32_t(strokes.size())));
      out.first.insert(out.first.end(), strokes.begin(), strokes.end());
    }
    return out;
  }();
  ReliefParams params;
  params.threads = unsigned(state.range(0));
  size_t meshes = 0, triangles = 0;
  for (auto _ : state) {
    const MeshingResult r =
        build_stroke_meshes(scene.first, scene.second, kCanvasWidth, kCanvasHeight, params);
    meshes = r.meshes.size();
    triangles = r.report.triangles;
  }
  state.counters["meshes"] = double(meshes);
  state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_Groups1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

}  // namespace relievo

BENCHMARK_MAIN();
