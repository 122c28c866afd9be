// relievo_relief_stress: random outlines (noisy stars, thin slivers, near-touching lobes, spirals, rings,
// random polygons of 3–2,000 points) and random stroke groups through outline → triangulate → spine →
// inflate → smooth, every output checked against the stroke-mesh properties. Exits 0 when nothing threw
// and every output passed its checks or was a counted skip; prints the tally.
//
//   relievo_relief_stress [--count N] [--seed S] [--max-skip-rate F] [--verbose]
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <string>

#include "relief/build_meshes.h"
#include "relief/mesh_checks.h"
#include "relief/outline_shapes.h"

using namespace relievo;

namespace {

int log_uniform(Rng& rng, int lo, int hi) {
  return int(std::lround(std::exp(rng.uniform(std::log(float(lo)), std::log(float(hi))))));
}

// A random outline of kind `kind` (relief space, around (0.5, 0.5)) with 3–2,000 points whose edges are
// 0.6–4 px long on a 1024 px canvas (what the outline stage produces) and no feature thinner than 0.8 px.
Polygon random_outline(Rng& rng, int kind, std::string* name) {
  const glm::vec2 c(0.5f, 0.5f);
  const int n = log_uniform(rng, 3, 2000);
  const float px = 1.0f / 1024.0f, edge = px * std::exp(rng.uniform(std::log(0.6f), std::log(4.0f)));
  const float length = float(n) * edge;  // the perimeter the points will span
  const float thin = 0.4f * px;          // half of the thinnest feature
  switch (kind) {
    case 0: {
      *name = "star";
      const float r1 = std::min(0.45f, std::max(2.0f * px, length / (2.0f * test::kPi * 1.4f)));
      return test::noisy_star(rng, c, r1 * rng.uniform(0.2f, 0.9f), r1, 2 + int(rng.below(9)), std::max(3, n),
                              rng.uniform(0.0f, 0.15f));
    }
    case 1: {
      *name = "sliver";
      const float a = std::min(0.45f, std::max(3.0f * px, length / 4.0f));
      const float b =
          std::max(thin, a * std::exp(rng.uniform(std::log(1.0f / 200.0f), std::log(1.0f / 8.0f))));
      return test::sliver(c, a, b, rng.uniform(0.0f, 6.3f), std::max(4, n));
    }
    case 2: {
      *name = "lobes";
      const float r = std::min(0.2f, std::max(4.0f * px, length / (8.0f * test::kPi)));
      return test::near_touching_lobes(c, r, std::max(thin, r * rng.uniform(0.01f, 0.2f)), std::max(40, n));
    }
    case 3: {
      *name = "spiral";
      const float turns = rng.uniform(1.0f, 4.0f);
      const float pitch = std::min(0.1f, std::max(8.0f * px, length / (2.0f * test::kPi * turns * turns)));
      return test::spiral(c, pitch, std::max(thin, pitch * rng.uniform(0.15f, 0.4f)), turns, std::max(60, n));
    }
    case 4: {
      *name = "ring";
      const int outer = std::max(12, 3 * n / 4), inner = std::max(6, n / 4);
      const float r1 = std::min(0.45f, std::max(6.0f * px, float(outer) * edge / (2.0f * test::kPi * 1.05f)));
      const float r0 = std::max(thin * 4.0f, r1 * rng.uniform(0.2f, 0.7f));
      Polygon p = test::noisy_star(rng, c, r1 * 0.9f, r1, 3 + int(rng.below(5)), outer, 0.03f);
      std::vector<glm::vec2> hole = test::radial_loop(c, inner, [&](float) { return r0; });
      std::reverse(hole.begin(), hole.end());
      p.add_loop(hole);
      return p;
    }
    default: {
      *name = "random polygon";  // star-shaped with independent random radii: wild but simple
      const int m = std::max(3, std::min(n, 60));
      const float scale = std::max(4.0f * px, 2.0f * float(m) * edge / (2.0f * test::kPi));
      std::vector<float> radii(static_cast<size_t>(m));
      for (float& r : radii) r = scale * rng.uniform(0.1f, 1.0f);
      int i = 0;
      return test::polygon_of(test::radial_loop(c, m, [&](float) { return radii[size_t(i++)]; }));
    }
  }
}

ReliefParams random_params(Rng& rng) {
  ReliefParams p;
  p.inflate.height_ratio = height_ratio(kAllStyles[rng.below(4)]);
  p.inflate.profile_samples = int(rng.below(8));
  p.inflate.profile = rng.below(8) == 0 ? Profile::poisson : Profile::ellipse;
  p.smooth.iterations = int(rng.below(11));
  p.spine.prune = rng.below(6) != 0;
  p.spine.edge_swaps = rng.below(6) != 0;
  p.threads = 1;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  long count = 1000;
  uint64_t seed = 1;
  double max_skip_rate = 0.01;
  bool verbose = false;
  long only = -1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--count") && i + 1 < argc)
      count = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--max-skip-rate") && i + 1 < argc)
      max_skip_rate = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--verbose"))
      verbose = true;
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      only = std::atol(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--count N] [--seed S] [--max-skip-rate F] [--verbose]\n", argv[0]);
      return 1;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, size_t> skipped, failed, cases_by_kind, rejected_by_kind;
  size_t meshes = 0, crashes = 0, rejected_inputs = 0, outputs = 0;
  for (long i = 0; i < count; ++i) {
    if (only >= 0 && i != only) continue;
    Rng rng(seed, uint64_t(i));
    const int kind = int(i % 7);
    std::string name;
    try {
      const ReliefParams params = random_params(rng);
      if (verbose && only >= 0)
        std::printf("case %ld: height ratio %g, samples %d, %s, iterations %d, prune %d, swaps %d\n", i,
                    double(params.inflate.height_ratio), params.inflate.profile_samples,
                    params.inflate.profile == Profile::poisson ? "poisson" : "ellipse",
                    params.smooth.iterations, int(params.spine.prune), int(params.spine.edge_swaps));
      if (kind == 6) {
        // A random stroke group through the full stage (outline first).
        name = "stroke group";
        const std::vector<Stroke> strokes =
            test::random_group_strokes(rng, {rng.uniform(100.0f, 900.0f), rng.uniform(100.0f, 600.0f)});
        const std::vector<Group> groups{test::group_of(0, uint32_t(strokes.size()))};
        const MeshingResult r = build_stroke_meshes(strokes, groups, 1024, 768, params);
        for (const auto& [reason, n] : r.report.skipped) skipped[name + ": " + reason] += n;
        for (const StrokeMesh& m : r.meshes) {
          ++outputs;
          const MeshCheck check = check_stroke_mesh(m, nullptr);
          if (check.ok())
            ++meshes;
          else
            ++failed[name + ": " + check.failure];
          if (!check.ok() && verbose)
            std::printf("case %ld (%s): %s\n", i, name.c_str(), check.failure.c_str());
        }
        if (r.meshes.empty()) ++outputs;
        ++cases_by_kind[name];
        continue;
      }
      Polygon outline = random_outline(rng, kind, &name);
      ++cases_by_kind[name];
      if (!is_simple(outline, 0.02f * mean_edge_length(outline))) {
        ++rejected_inputs;  // the generator's fault, not the stage's: counted apart
        ++rejected_by_kind[name];
        continue;
      }
      ++outputs;
      StrokeMesh mesh;
      std::string reason;
      if (!mesh_polygon(outline, {}, glm::vec3(0.5f), params, &mesh, &reason)) {
        ++skipped[name + ": " + reason];
        if (verbose)
          std::printf("case %ld (%s, %zu points): skipped, %s\n", i, name.c_str(), outline.points.size(),
                      reason.c_str());
        continue;
      }
      const MeshCheck check = check_stroke_mesh(mesh, &outline);
      if (check.ok()) {
        ++meshes;
      } else {
        std::string key;
        for (char ch : check.failure)
          if (!std::isdigit(static_cast<unsigned char>(ch)) && ch != '.') key += ch;
        ++failed[name + ": " + key.substr(0, 60)];
        if (verbose)
          std::printf("case %ld (%s, %zu points): %s\n", i, name.c_str(), outline.points.size(),
                      check.failure.c_str());
      }
    } catch (const std::exception& e) {
      ++crashes;
      std::printf("case %ld (%s): exception: %s\n", i, name.c_str(), e.what());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  size_t skips = 0, failures = 0;
  for (const auto& [k, n] : skipped) skips += n;
  for (const auto& [k, n] : failed) failures += n;
  std::printf("relief stress: %ld cases (seed %llu) in %.1f s\n", count, (unsigned long long)seed, seconds);
  for (const auto& [k, n] : cases_by_kind)
    std::printf("  %-16s %zu cases (%zu inputs not simple)\n", k.c_str(), n, rejected_by_kind[k]);
  std::printf("  outputs %zu: %zu meshes pass every check, %zu skipped, %zu fail a check, %zu exceptions\n",
              outputs, meshes, skips, failures, crashes);
  std::printf("  inputs the generator rejected as not simple: %zu\n", rejected_inputs);
  for (const auto& [k, n] : skipped) std::printf("  skipped  %-50s %zu\n", k.c_str(), n);
  for (const auto& [k, n] : failed) std::printf("  FAILED   %-50s %zu\n", k.c_str(), n);
  const double skip_rate = outputs ? double(skips) / double(outputs) : 0.0;
  if (crashes || failures || skip_rate > max_skip_rate) {
    std::printf("relief stress: FAILED (skip rate %.4f, allowed %.4f)\n", skip_rate, max_skip_rate);
    return 1;
  }
  std::printf("relief stress: ok\n");
  return 0;
}
