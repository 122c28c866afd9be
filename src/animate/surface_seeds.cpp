#include "animate/surface_seeds.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/report.h"
#include "core/rng.h"

namespace relievo {
namespace {

constexpr float kPi = 3.14159265358979f;

float vertex_detail(const Mesh& mesh, uint32_t v) {
  return v < mesh.colors.size() ? std::clamp(mesh.colors[v].r, 0.0f, 1.0f) : 0.5f;
}

float radius_at(float detail, const SurfaceSeedParams& p) {
  return p.radius_max + (p.radius_min - p.radius_max) * detail;
}

void check(const Mesh& mesh, const SurfaceSeedParams& p) {
  if (mesh.triangles.empty()) throw InputError("surface seeds", "the mesh has no triangles");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= mesh.positions.size() || t.y >= mesh.positions.size() || t.z >= mesh.positions.size())
      throw InputError("surface seeds", "a triangle index is out of range");
  if (!(p.radius_min > 0.0f) || !(p.radius_max >= p.radius_min) || !(p.radius_max <= 64.0f * p.radius_min))
    throw InputError("surface seeds", "the radii must satisfy 0 < radius_min <= radius_max <= 64 radius_min");
  if (p.levels < 1 || p.levels > 16) throw InputError("surface seeds", "levels must be in [1, 16]");
  if (!(p.level_ratio > 1.0f && p.level_ratio <= 2.0f))
    throw InputError("surface seeds", "level_ratio must be in (1, 2]");
  if (!(p.candidates_per_disk >= 1.0f) || !(p.candidates_per_disk <= 100.0f))
    throw InputError("surface seeds", "candidates_per_disk must be in [1, 100]");
}

// Area-weighted candidates: per triangle a count proportional to its area over the disk area of its mean
// radius (rounded by a random draw), each uniform on the triangle; then a random order.
std::vector<SurfaceSeed> throw_candidates(const Mesh& mesh, const SurfaceSeedParams& p, uint64_t seed) {
  Rng rng(seed, 0x5eed5u);
  std::vector<SurfaceSeed> candidates;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    const float area = 0.5f * glm::length(cross);
    if (!(area > 0.0f)) continue;
    const float da = vertex_detail(mesh, t.x), db = vertex_detail(mesh, t.y), dc = vertex_detail(mesh, t.z);
    const float r = radius_at((da + db + dc) / 3.0f, p);
    const float expected = p.candidates_per_disk * area / (kPi * r * r);
    const size_t count = size_t(expected + rng.uniform());
    for (size_t k = 0; k < count; ++k) {
      float u = rng.uniform(), v = rng.uniform();
      if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
      SurfaceSeed s;
      s.position = a + u * (b - a) + v * (c - a);
      s.normal = cross / (2.0f * area);
      s.detail = (1.0f - u - v) * da + u * db + v * dc;
      s.face = f;
      s.object = mesh.object_of(f);
      candidates.push_back(s);
    }
  }
  std::vector<uint32_t> keys(candidates.size());
  for (uint32_t& key : keys) key = rng.next();
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return keys[i] < keys[j]; });
  std::vector<SurfaceSeed> shuffled;
  shuffled.reserve(order.size());
  for (size_t i : order) shuffled.push_back(candidates[i]);
  return shuffled;
}

// Accepted seeds hashed into cubic cells.
class SeedGrid {
 public:
  explicit SeedGrid(float cell) : cell_(cell) {}
  void insert(const std::vector<SurfaceSeed>& seeds, uint32_t index) {
    cells_[key(cell_of(seeds[index].position))].push_back(index);
  }
  // The smallest distance to an accepted seed q over min(radius, q.radius), searched within
  // scale · radius (huge when none is that near); stops early below 1, where no level accepts the point.
  float clearance(const std::vector<SurfaceSeed>& seeds, glm::vec3 position, float radius,
                  float scale) const {
    const glm::ivec3 centre = cell_of(position);
    const int reach = int(std::ceil(scale * radius / cell_));
    float nearest = 1e30f;
    for (int z = -reach; z <= reach; ++z)
      for (int y = -reach; y <= reach; ++y)
        for (int x = -reach; x <= reach; ++x) {
          const auto it = cells_.find(key(centre + glm::ivec3(x, y, z)));
          if (it == cells_.end()) continue;
          for (uint32_t q : it->second) {
            const float limit = std::min(radius, seeds[q].radius);
            const glm::vec3 d = seeds[q].position - position;
            nearest = std::min(nearest, std::sqrt(glm::dot(d, d)) / limit);
            if (nearest < 1.0f) return nearest;
          }
        }
    return nearest;
  }

 private:
  glm::ivec3 cell_of(glm::vec3 p) const { return glm::ivec3(glm::floor(p / cell_)); }
  static uint64_t key(glm::ivec3 c) {
    return (uint64_t(uint32_t(c.x) & 0x1fffffu) << 42) | (uint64_t(uint32_t(c.y) & 0x1fffffu) << 21) |
           uint64_t(uint32_t(c.z) & 0x1fffffu);
  }
  float cell_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

}  // namespace

SurfaceSeeds sample_surface_seeds(const Mesh& mesh, const SurfaceSeedParams& p, uint64_t seed) {
  check(mesh, p);
  Stopwatch clock;
  std::vector<SurfaceSeed> candidates = throw_candidates(mesh, p, seed);
  SurfaceSeeds result;
  result.report.candidates = candidates.size();
  std::vector<uint8_t> taken(candidates.size(), 0);
  for (int level = 0; level < p.levels; ++level) {
    const float scale = std::pow(p.level_ratio, float(p.levels - 1 - level));
    // The grid holds every seed accepted so far, with cells of twice the finest spacing of this level.
    SeedGrid grid(2.0f * scale * p.radius_min);
    for (uint32_t i = 0; i < result.seeds.size(); ++i) grid.insert(result.seeds, i);
    size_t accepted = 0;
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (taken[i]) continue;
      SurfaceSeed s = candidates[i];
      s.radius = radius_at(s.detail, p);
      s.spacing = scale * s.radius;
      const float clear = grid.clearance(result.seeds, s.position, s.radius, scale);
      if (clear < scale) {
        if (clear < 1.0f) taken[i] = 1;  // within the finest spacing of a seed: no later level takes it
        continue;
      }
      taken[i] = 1;
      result.seeds.push_back(s);
      grid.insert(result.seeds, uint32_t(result.seeds.size() - 1));
      ++accepted;
    }
    result.report.per_level.push_back(accepted);
  }
  result.report.seeds = result.seeds.size();
  result.report.ms = clock.lap_ms();
  return result;
}

SurfaceSeedParams seed_radii_for_camera(float r_min_px, float r_max_px, float nearest_depth, float focal_px,
                                        float fraction) {
  SurfaceSeedParams p;
  const float to_model = fraction * nearest_depth / focal_px;
  p.radius_min = r_min_px * to_model;
  p.radius_max = r_max_px * to_model;
  return p;
}

void write_surface_seeds(const std::filesystem::path& path, const SurfaceSeeds& seeds) {
  nlohmann::json list = nlohmann::json::array();
  for (const SurfaceSeed& s : seeds.seeds)
    list.push_back({s.position.x, s.position.y, s.position.z, s.normal.x, s.normal.y, s.normal.z, s.detail,
                    s.radius, s.spacing, s.face, s.object});
  write_json(path, {{"version", 1}, {"seeds", list}});
}

SurfaceSeeds read_surface_seeds(const std::filesystem::path& path) {
  const nlohmann::json file = read_json(path);
  SurfaceSeeds result;
  try {
    if (file.at("version").get<int>() != 1) throw InputError(path.string(), "unknown seeds version");
    for (const nlohmann::json& row : file.at("seeds")) {
      if (row.size() != 11) throw InputError(path.string(), "a seed must have 11 fields");
      SurfaceSeed s;
      s.position = {row[0].get<float>(), row[1].get<float>(), row[2].get<float>()};
      s.normal = {row[3].get<float>(), row[4].get<float>(), row[5].get<float>()};
      s.detail = row[6].get<float>();
      s.radius = row[7].get<float>();
      s.spacing = row[8].get<float>();
      s.face = row[9].get<uint32_t>();
      s.object = row[10].get<uint32_t>();
      result.seeds.push_back(s);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), std::string("not a seeds file: ") + e.what());
  }
  result.report.seeds = result.seeds.size();
  return result;
}

}  // namespace relievo
