#include "relief/spine_regions.h"

#include <cmath>
#include <numbers>

namespace relievo {

int twin_edge(const FlatMesh& mesh, uint32_t f, int k) {
  const uint32_t g = uint32_t(mesh.neighbors[f][k]);
  const uint32_t a = mesh.triangles[f][k];
  for (int j = 0; j < 3; ++j)
    if (mesh.triangles[g][(j + 1) % 3] == a && mesh.neighbors[g][j] == int(f)) return j;
  return -1;
}

namespace {

class Grower {
 public:
  Grower(const FlatMesh& mesh, const SpineParams& params, SpineReport* report)
      : mesh_(mesh),
        params_(params),
        report_(report),
        mark_(mesh.triangles.size(), 0),
        walking_(mesh.triangles.size(), 0) {
    pruning_.region_of.assign(mesh.triangles.size(), -1);
  }

  Pruning run() {
    const size_t count = mesh_.triangles.size();
    for (uint32_t f = 0; f < count; ++f) {
      if (mesh_.boundary_edge_count(f) == 3) {
        const glm::vec2 c = centroid(f);
        commit({f}, FanRegion{FanCentre::interior_point, f, 0, c, {}});
        ++report_->blob_fans;
      }
    }
    for (uint32_t f = 0; f < count; ++f)
      if (mesh_.boundary_edge_count(f) == 2 && pruning_.region_of[f] < 0) walk(f);
    return std::move(pruning_);
  }

 private:
  glm::vec2 point(uint32_t f, int k) const { return mesh_.vertices[mesh_.triangles[f][k % 3]]; }
  glm::vec2 centroid(uint32_t f) const { return (point(f, 0) + point(f, 1) + point(f, 2)) / 3.0f; }
  glm::vec2 midpoint(uint32_t f, int k) const { return 0.5f * (point(f, k) + point(f, k + 1)); }

  // Adds the wedge (c, u, v) to the angle sum; false when it is not counter-clockwise enough.
  bool wedge(glm::dvec2 c, glm::dvec2 u, glm::dvec2 v, double* sum) const {
    const glm::dvec2 a = u - c, b = v - c;
    const double cross = a.x * b.y - a.y * b.x;
    if (!(cross > double(params_.min_fan_sine) * glm::length(a) * glm::length(b))) return false;
    *sum += std::atan2(cross, glm::dot(a, b));
    return true;
  }

  // The fan of `faces` from c covers the region exactly once: every outer edge's wedge turns
  // counter-clockwise and the wedges add up to `expected` (π from an edge midpoint, 2π from inside).
  bool fan_valid(const std::vector<uint32_t>& faces, glm::vec2 c, int64_t centre_face, int centre_edge,
                 double expected) {
    ++stamp_;
    for (uint32_t f : faces) mark_[f] = stamp_;
    double sum = 0.0;
    for (uint32_t f : faces) {
      for (int k = 0; k < 3; ++k) {
        const int g = mesh_.neighbors[f][k];
        if (g >= 0 && mark_[size_t(g)] == stamp_) continue;
        if (int64_t(f) == centre_face && k == centre_edge) continue;
        const glm::dvec2 u(point(f, k)), v(point(f, k + 1)), cc(c);
        if (g < 0) {
          if (!wedge(cc, u, v, &sum)) return false;
        } else {
          const glm::dvec2 m = 0.5 * (u + v);
          if (!wedge(cc, u, m, &sum) || !wedge(cc, m, v, &sum)) return false;
        }
      }
    }
    return std::abs(sum - expected) < 1e-3;
  }

  void commit(const std::vector<uint32_t>& faces, FanRegion region) {
    const int32_t id = int32_t(pruning_.regions.size());
    region.faces = faces;
    for (uint32_t f : faces) pruning_.region_of[f] = id;
    pruning_.regions.push_back(std::move(region));
  }

  // Teddy's semicircle test: every vertex of the region lies in the disc on edge (f, k) as diameter.
  bool in_disc(const std::vector<uint32_t>& path, uint32_t f, int k) const {
    const glm::dvec2 a(point(f, k)), b(point(f, k + 1)), m = 0.5 * (a + b);
    const double r = 0.5 * glm::distance(a, b) * (1.0 + double(params_.disc_slack));
    for (uint32_t g : path)
      for (int j = 0; j < 3; ++j)
        if (glm::distance(glm::dvec2(point(g, j)), m) > r) return false;
    return true;
  }

  // Fans `path` from the midpoint of its open edge (f, k); retreats one triangle at a time while the
  // region is not star-shaped from that midpoint. The terminal triangle alone is always kept.
  void fan_at_edge(std::vector<uint32_t> path, uint32_t f, int k) {
    while (path.size() > 1 && !fan_valid(path, midpoint(f, k), f, k, std::numbers::pi)) {
      const uint32_t dropped = path.back();
      path.pop_back();
      f = path.back();
      for (int j = 0; j < 3; ++j)
        if (mesh_.neighbors[f][j] == int(dropped)) k = j;
      ++report_->fan_retreats;
    }
    commit(path, FanRegion{FanCentre::edge_midpoint, f, k, midpoint(f, k), {}});
    ++report_->pruned_branches;
  }

  // The branch reached junction triangle j across (f, k): fan it together with j from j's centroid.
  void join_junction(const std::vector<uint32_t>& path, uint32_t j, uint32_t f, int k) {
    const int32_t existing = pruning_.region_of[j];
    std::vector<uint32_t> faces =
        existing >= 0 ? pruning_.regions[size_t(existing)].faces : std::vector<uint32_t>{j};
    faces.insert(faces.end(), path.begin(), path.end());
    const glm::vec2 c = centroid(j);
    if (!fan_valid(faces, c, -1, 0, 2.0 * std::numbers::pi)) {
      ++report_->fan_retreats;
      fan_at_edge(path, f, k);
      return;
    }
    if (existing >= 0) {
      FanRegion& region = pruning_.regions[size_t(existing)];
      for (uint32_t g : path) pruning_.region_of[g] = existing;
      region.faces = std::move(faces);
    } else {
      commit(faces, FanRegion{FanCentre::junction_centroid, j, 0, c, {}});
    }
    ++report_->junction_fans;
  }

  // The semicircle test swallowed a whole sleeve chain: fan it from the midpoint of its widest interior
  // edge, else from its area centroid, else fall back to a fan at the edge the walk stopped on.
  void fan_blob(std::vector<uint32_t> path, uint32_t last, uint32_t f, int k) {
    std::vector<uint32_t> faces = path;
    faces.push_back(last);
    glm::vec2 widest(0.0f);
    float widest_length = -1.0f;
    for (size_t i = 0; i + 1 < faces.size(); ++i)
      for (int j = 0; j < 3; ++j)
        if (mesh_.neighbors[faces[i]][j] == int(faces[i + 1])) {
          const float len = glm::distance(point(faces[i], j), point(faces[i], j + 1));
          if (len > widest_length) widest_length = len, widest = midpoint(faces[i], j);
        }
    glm::dvec2 weighted(0.0);
    double area = 0.0;
    for (uint32_t g : faces) {
      const glm::dvec2 a(point(g, 0)), b(point(g, 1)), c(point(g, 2));
      const double w = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      weighted += w * (a + b + c) / 3.0;
      area += w;
    }
    for (const glm::vec2 c : {widest, glm::vec2(weighted / area)}) {
      if (fan_valid(faces, c, -1, 0, 2.0 * std::numbers::pi)) {
        commit(faces, FanRegion{FanCentre::interior_point, faces.front(), 0, c, {}});
        ++report_->blob_fans;
        return;
      }
    }
    ++report_->fan_retreats;
    fan_at_edge(std::move(path), f, k);
  }

  void walk(uint32_t start) {
    std::vector<uint32_t> path{start};
    uint32_t f = start;
    int k = 0;
    while (mesh_.neighbors[f][k] < 0) ++k;
    walking_[start] = 1;
    for (;;) {
      if (!params_.prune) {
        fan_at_edge(path, f, k);
        break;
      }
      const uint32_t g = uint32_t(mesh_.neighbors[f][k]);
      const int32_t owner = pruning_.region_of[g];
      if (owner >= 0) {
        if (pruning_.regions[size_t(owner)].kind == FanCentre::junction_centroid)
          join_junction(path, g, f, k);
        else
          fan_at_edge(path, f, k);
        break;
      }
      if (walking_[g] || !in_disc(path, f, k)) {
        fan_at_edge(path, f, k);
        break;
      }
      const int type = mesh_.boundary_edge_count(g);
      if (type == 0) {
        join_junction(path, g, f, k);
        break;
      }
      if (type == 2) {
        fan_blob(path, g, f, k);
        break;
      }
      // Sleeve: continue across its other interior edge.
      const int back = twin_edge(mesh_, f, k);
      int next = -1;
      for (int j = 0; j < 3; ++j)
        if (j != back && mesh_.neighbors[g][j] >= 0) next = j;
      path.push_back(g);
      walking_[g] = 1;
      f = g;
      k = next;
    }
    for (uint32_t g : path) walking_[g] = 0;
    walking_[start] = 0;
  }

  const FlatMesh& mesh_;
  const SpineParams& params_;
  SpineReport* report_;
  Pruning pruning_;
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
  std::vector<uint8_t> walking_;
};

}  // namespace

Pruning prune_branches(const FlatMesh& mesh, const SpineParams& params, SpineReport* report) {
  return Grower(mesh, params, report).run();
}

}  // namespace relievo
