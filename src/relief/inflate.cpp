#include "relief/inflate.h"

#include <algorithm>
#include <cmath>

#include "mesh/normals.h"
#include "relief/poisson_profile.h"
#include "relief/spine_jags.h"
#include "relief/style.h"

namespace relievo {

Footprint footprint_in_relief(const Footprint& f, int canvas_width, int canvas_height) {
  Footprint r = f;
  const float w = float(canvas_width);
  r.center = {f.center.x / w, (float(canvas_height) - f.center.y) / w};
  r.direction = {f.direction.x, -f.direction.y};
  r.half_length = f.half_length / w;
  r.half_width = f.half_width / w;
  for (int k = 0; k < f.path_points; ++k)
    r.path[size_t(k)] = {f.path[size_t(k)].x / w, (float(canvas_height) - f.path[size_t(k)].y) / w};
  return r;
}

namespace {

// Splits the quad (a, b, c, d), counter-clockwise and convex, along its shorter diagonal.
void emit_quad(std::vector<glm::uvec3>* out, const std::vector<glm::vec3>& p, uint32_t a, uint32_t b,
               uint32_t c, uint32_t d) {
  const glm::vec3 ac = p[c] - p[a], bd = p[d] - p[b];
  if (glm::dot(ac, ac) <= glm::dot(bd, bd)) {
    out->push_back({a, b, c});
    out->push_back({a, c, d});
  } else {
    out->push_back({a, b, d});
    out->push_back({b, c, d});
  }
}

// One chain per spine–boundary edge, from its spine vertex out to its boundary vertex.
struct Chains {
  std::vector<int32_t> chain_of;  ///< per half-edge: its chain, or −1
  std::vector<glm::uvec2> ends;   ///< (spine vertex, boundary vertex)
  std::vector<float> height;      ///< per spine-mesh vertex: the mean length of its chains (0 off the spine)
};

Chains spine_chains(const SpineMesh& spine, InflateReport* report) {
  const auto& tri = spine.triangles;
  const size_t nv = spine.vertices.size(), nf = tri.size();
  Chains chains;
  chains.chain_of.assign(nf * 3, -1);
  chains.height.assign(nv, 0.0f);
  std::vector<float> distance_sum(nv, 0.0f);
  std::vector<uint32_t> joined(nv, 0);
  for (size_t he = 0; he < nf * 3; ++he) {
    const uint32_t u = tri[he / 3][he % 3], v = tri[he / 3][(he % 3 + 1) % 3];
    if (spine.is_spine(u) == spine.is_spine(v) || chains.chain_of[he] >= 0) continue;
    const uint32_t s = spine.is_spine(u) ? u : v, b = spine.is_spine(u) ? v : u;
    chains.chain_of[he] = int32_t(chains.ends.size());
    if (spine.opposite[he] >= 0) chains.chain_of[size_t(spine.opposite[he])] = int32_t(chains.ends.size());
    chains.ends.push_back({s, b});
    distance_sum[s] += glm::distance(spine.vertices[s], spine.vertices[b]);
    ++joined[s];
  }
  for (size_t v = spine.boundary_count; v < nv; ++v) {
    chains.height[v] = joined[v] ? distance_sum[v] / float(joined[v]) : 0.0f;
    ++report->spine_vertices;
  }
  return chains;
}

// Triangles of the inflated mesh: the spine mesh's triangles with a spine–boundary edge become fans and
// quad strips along its chains. `point(he, j)` is point j (0 = spine … n + 1 = boundary) of the chain on
// half-edge he.
template <class ChainPoint>
void emit_triangles(const SpineMesh& spine, uint32_t n, const ChainPoint& point, StrokeMesh* mesh) {
  const size_t nf = spine.triangles.size();
  mesh->triangles.reserve(nf * (2 * n + 1));
  for (size_t f = 0; f < nf; ++f) {
    const glm::uvec3 t = spine.triangles[f];
    const int spines = int(spine.is_spine(t[0])) + int(spine.is_spine(t[1])) + int(spine.is_spine(t[2]));
    if (spines == 0 || spines == 3) {
      mesh->triangles.push_back(t);
      continue;
    }
    // Rotate so that corner r is the lone spine vertex (one spine) or the lone boundary vertex (two).
    int r = 0;
    while ((spine.is_spine(t[r]) ? 1 : 2) != spines) ++r;
    const size_t he0 = 3 * f + size_t(r), he2 = 3 * f + size_t((r + 2) % 3);
    if (spines == 1) {
      // (s, b1, b2): chains along he0 (s→b1) and he2 (b2→s).
      const uint32_t s = t[r];
      mesh->triangles.push_back({s, point(he0, 1), point(he2, 1)});
      for (uint32_t j = 1; j <= n; ++j)
        emit_quad(&mesh->triangles, mesh->positions, point(he0, j), point(he0, j + 1), point(he2, j + 1),
                  point(he2, j));
    } else {
      // (b, s1, s2): chains along he0 (b→s1) for s1 and he2 (s2→b) for s2.
      const uint32_t b = t[r];
      for (uint32_t j = 0; j < n; ++j)
        emit_quad(&mesh->triangles, mesh->positions, point(he0, j), point(he2, j), point(he2, j + 1),
                  point(he0, j + 1));
      mesh->triangles.push_back({point(he0, n), point(he2, n), b});
    }
  }
}

// Heights from the Poisson profile instead of the spine's elliptic ones, jag fix repeated on them.
void poisson_heights(const SpineMesh& spine, float ratio, const InflateParams& params, StrokeMesh* mesh,
                     InflateReport* report) {
  const size_t nv = spine.vertices.size();
  const PoissonProfile p = poisson_profile(mesh->positions, mesh->triangles, mesh->boundary);
  report->poisson_iterations = p.iterations;
  for (size_t v = 0; v < mesh->positions.size(); ++v) mesh->positions[v].z = ratio * p.height[v];
  if (params.fix_jags) {
    // The Poisson crest is not the spine: keep the no-dip promise on the new heights.
    std::vector<float> z(nv);
    for (size_t v = 0; v < nv; ++v) z[v] = mesh->positions[v].z;
    report->jags_fixed += raise_spine_dips(spine.spine_edges, spine.vertices, z);
    for (size_t v = 0; v < nv; ++v) mesh->positions[v].z = z[v];
  }
}

// Each vertex takes the colour of the footprint under it (the fallback when there is none).
void paint_vertices(std::span<const Footprint> footprints, glm::vec3 fallback_color, FootprintShape shape,
                    StrokeMesh* mesh) {
  mesh->colors.resize(mesh->positions.size());
  if (footprints.empty()) {
    std::fill(mesh->colors.begin(), mesh->colors.end(), fallback_color);
  } else if (footprints.size() == 1) {
    std::fill(mesh->colors.begin(), mesh->colors.end(), footprints[0].color);
  } else {
    // The footprint under each vertex also frames its brush marks (compose).
    mesh->footprint_of.resize(mesh->positions.size());
    for (size_t v = 0; v < mesh->positions.size(); ++v) {
      const size_t under = footprint_under(footprints, glm::vec2(mesh->positions[v]), shape);
      mesh->colors[v] = footprints[under].color;
      mesh->footprint_of[v] = uint8_t(std::min<size_t>(under, 255));
    }
  }
  if (footprints.size() == 1) mesh->footprint_of.assign(mesh->positions.size(), 0);
}

}  // namespace

InflateResult inflate(const SpineMesh& spine, std::span<const Footprint> footprints, glm::vec3 fallback_color,
                      const InflateParams& params, FootprintShape shape) {
  InflateResult result;
  StrokeMesh& mesh = result.mesh;
  const size_t nv = spine.vertices.size();
  const uint32_t n = uint32_t(std::max(0, params.profile_samples));

  // Chains: one per spine–boundary edge; spine heights = mean length of those edges.
  Chains chains = spine_chains(spine, &result.report);
  if (params.fix_jags)
    result.report.jags_fixed = raise_spine_dips(spine.spine_edges, spine.vertices, chains.height);
  const float ratio = params.height_ratio > 0.0f ? params.height_ratio : height_ratio(Style::oil);

  // Vertices: the spine mesh's, then n profile points per chain from the spine outwards.
  mesh.positions.resize(nv + chains.ends.size() * n);
  for (size_t v = 0; v < nv; ++v) mesh.positions[v] = glm::vec3(spine.vertices[v], ratio * chains.height[v]);
  for (size_t c = 0; c < chains.ends.size(); ++c) {
    const glm::vec3 s = mesh.positions[chains.ends[c].x], b = mesh.positions[chains.ends[c].y];
    for (uint32_t j = 1; j <= n; ++j) {
      const float t = float(j) / float(n + 1);
      const glm::vec2 xy = glm::mix(glm::vec2(s), glm::vec2(b), t);
      mesh.positions[nv + c * n + (j - 1)] = glm::vec3(xy, s.z * std::sqrt(std::max(0.0f, 1.0f - t * t)));
    }
  }
  const auto chain_point = [&](size_t he, uint32_t j) -> uint32_t {
    const size_t c = size_t(chains.chain_of[he]);
    if (j == 0) return chains.ends[c].x;
    if (j == n + 1) return chains.ends[c].y;
    return uint32_t(nv + c * n + (j - 1));
  };
  emit_triangles(spine, n, chain_point, &mesh);

  mesh.boundary.assign(mesh.positions.size(), 0);
  mesh.spine.assign(mesh.positions.size(), 0);
  for (size_t v = 0; v < nv; ++v) (spine.is_spine(uint32_t(v)) ? mesh.spine : mesh.boundary)[v] = 1;
  if (params.profile == Profile::poisson) poisson_heights(spine, ratio, params, &mesh, &result.report);
  for (const glm::vec3& p : mesh.positions)
    result.report.height_max = std::max(result.report.height_max, p.z);

  paint_vertices(footprints, fallback_color, shape, &mesh);
  if (params.normals) mesh.normals = fast_vertex_normals(mesh.positions, mesh.triangles);
  return result;
}

}  // namespace relievo
