// Texture benchmarks: the appearance pass of the canvas (materials and texture sampling into the albedo)
// at 1024² on a textured sphere filling the view, and the sampler alone, one point at a time and in spans.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <vector>

#include "canvas/render_canvas.h"
#include "core/rng.h"
#include "helpers.h"
#include "mesh/texture.h"
#include "texture_helpers.h"

namespace relievo {
namespace {

// A UV sphere with longitude/latitude texture coordinates and a 2048² texture of 64 cells, so the
// texture is finer than the canvas (minification through the mip chain) over most of the sphere.
const Mesh& textured_sphere() {
  static const Mesh mesh = [] {
    Mesh sphere = test::make_sphere(1.0f, 96, 192);
    std::vector<std::array<glm::vec2, 3>> uv;
    for (const glm::uvec3& t : sphere.triangles) {
      std::array<glm::vec2, 3> corners{};
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 p = sphere.positions[t[k]];
        corners[size_t(k)] = {0.5f + std::atan2(p.x, p.z) / glm::two_pi<float>(),
                              std::acos(std::clamp(p.y, -1.0f, 1.0f)) / glm::pi<float>()};
      }
      uv.push_back(corners);
    }
    sphere.corner_texcoords = {uv};
    MeshTexture texture{"checker", test::checkerboard(8, 256), {}};
    build_mips(&texture);
    sphere.textures.push_back(std::move(texture));
    MeshMaterial material;
    material.texture = 0;
    sphere.materials = {material};
    sphere.face_materials.assign(sphere.triangles.size(), 0);
    return sphere;
  }();
  return mesh;
}

// The appearance pass alone, as render_canvas times it (appearance_ms), on a renderer that keeps its
// memory; all cores (it runs over row bands).
void BM_CanvasAppearanceSphere1024(benchmark::State& state) {
  CanvasRenderer renderer;
  CanvasResult result;
  const CanvasParams params;  // 1024², auto albedo
  for (auto _ : state) {
    renderer.render(textured_sphere(), params, &result);
    state.SetIterationTime(result.report.appearance_ms / 1000.0);
  }
  state.counters["covered_px"] = double(result.report.covered_pixels);
}
BENCHMARK(BM_CanvasAppearanceSphere1024)->UseManualTime()->Unit(benchmark::kMillisecond);

// One million trilinear samples at random points with a 3-texel footprint (levels 1 and 2).
void BM_TextureSampleTrilinear(benchmark::State& state) {
  const MeshTexture& texture = textured_sphere().textures[0];
  const TextureSampler sampler(texture, MeshMaterial{});
  Rng rng(1, 2);
  std::vector<glm::vec2> points(1 << 20);
  for (glm::vec2& p : points) p = {rng.uniform(), rng.uniform()};
  const glm::vec2 dx(3.0f / 2048.0f, 0.0f), dy(0.0f, 3.0f / 2048.0f);
  for (auto _ : state) {
    glm::vec4 sum(0.0f);
    for (const glm::vec2& p : points) sum += sampler.sample(p, dx, dy);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(points.size()));
}
BENCHMARK(BM_TextureSampleTrilinear)->Unit(benchmark::kMillisecond);

// The same million samples through the span form (four at a time), as the appearance pass calls it.
void BM_TextureSampleTrilinearSpan(benchmark::State& state) {
  const MeshTexture& texture = textured_sphere().textures[0];
  const TextureSampler sampler(texture, MeshMaterial{});
  Rng rng(1, 2);
  const size_t n = size_t(1) << 20;
  std::vector<float> u(n), v(n), du_dx(n, 3.0f / 2048.0f), dv_dx(n, 0.0f), du_dy(n, 0.0f),
      dv_dy(n, 3.0f / 2048.0f);
  for (size_t i = 0; i < n; ++i) {
    u[i] = rng.uniform();
    v[i] = rng.uniform();
  }
  const TexcoordSpan span{n, u.data(), v.data(), du_dx.data(), dv_dx.data(), du_dy.data(), dv_dy.data()};
  std::vector<glm::vec4> colors(n);
  for (auto _ : state) {
    sampler.sample(span, colors.data());
    benchmark::DoNotOptimize(colors.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}
BENCHMARK(BM_TextureSampleTrilinearSpan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace relievo

BENCHMARK_MAIN();
