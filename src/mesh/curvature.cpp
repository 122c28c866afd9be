#include "mesh/curvature.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mesh/normals.h"
#include "mesh/vertex_adjacency.h"

namespace relievo {

namespace {

// Any unit vector perpendicular to n.
glm::dvec3 perpendicular(const glm::dvec3& n) {
  const glm::dvec3 other = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, other));
}

// Solves the n×n system A x = b (A symmetric positive semi-definite, lightly regularised) by Gaussian
// elimination with partial pivoting. Returns false when A is singular.
template <size_t N>
bool solve(std::array<std::array<double, N>, N> a, std::array<double, N> b, std::array<double, N>* x) {
  for (size_t col = 0; col < N; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < N; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (std::abs(a[pivot][col]) < 1e-12) return false;
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    for (size_t r = col + 1; r < N; ++r) {
      const double f = a[r][col] / a[col][col];
      for (size_t c = col; c < N; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  for (size_t i = N; i-- > 0;) {
    double s = b[i];
    for (size_t c = i + 1; c < N; ++c) s -= a[i][c] * (*x)[c];
    (*x)[i] = s / a[i][i];
  }
  return true;
}

// Least-squares fit of w = a u² + b uv + c v² (+ d u + e v when `linear`). Returns false when singular.
template <size_t N>
bool fit_quadric(const std::vector<glm::dvec3>& points, std::array<double, 5>* coefficients) {
  std::array<std::array<double, N>, N> normal{};
  std::array<double, N> rhs{};
  for (const glm::dvec3& q : points) {
    const double row[5] = {q.x * q.x, q.x * q.y, q.y * q.y, q.x, q.y};
    for (size_t i = 0; i < N; ++i) {
      rhs[i] += row[i] * q.z;
      for (size_t j = 0; j < N; ++j) normal[i][j] += row[i] * row[j];
    }
  }
  for (size_t i = 0; i < N; ++i) normal[i][i] += 1e-9;  // keeps exactly planar rings solvable
  std::array<double, N> x{};
  if (!solve<N>(normal, rhs, &x)) return false;
  *coefficients = {};
  for (size_t i = 0; i < N; ++i) (*coefficients)[i] = x[i];
  return true;
}

struct VertexCurvature {
  double k1 = 0.0, k2 = 0.0;  // |k1| >= |k2|, convex positive
  glm::dvec3 d1{0.0}, d2{0.0};
  bool fallback = true;
};

// Curvature of the graph w(u, v) with the given coefficients at the origin, in the frame (t1, t2, n).
VertexCurvature shape_operator(const std::array<double, 5>& q, const glm::dvec3& t1, const glm::dvec3& t2,
                               const glm::dvec3& n) {
  const double fu = q[3], fv = q[4], fuu = 2.0 * q[0], fuv = q[1], fvv = 2.0 * q[2];
  const double E = 1.0 + fu * fu, F = fu * fv, G = 1.0 + fv * fv;
  const double scale = 1.0 / std::sqrt(1.0 + fu * fu + fv * fv);
  // The graph's normal is (-fu, -fv, 1): it bends toward n where w grows, so flip the sign for convex > 0.
  const double L = -fuu * scale, M = -fuv * scale, N = -fvv * scale;
  const double det_first = E * G - F * F;
  const double H = (E * N + G * L - 2.0 * F * M) / (2.0 * det_first);
  const double K = (L * N - M * M) / det_first;
  const double root = std::sqrt(std::max(0.0, H * H - K));
  VertexCurvature c;
  c.fallback = false;
  const double ka = H + root, kb = H - root;
  c.k1 = std::abs(ka) >= std::abs(kb) ? ka : kb;
  c.k2 = std::abs(ka) >= std::abs(kb) ? kb : ka;
  // Eigenvector of (II - k I) x = 0: the longer of the two rows' null vectors, for numerical safety.
  const glm::dvec2 from_first(M - c.k1 * F, -(L - c.k1 * E)), from_second(N - c.k1 * G, -(M - c.k1 * F));
  const glm::dvec2 x =
      glm::dot(from_first, from_first) >= glm::dot(from_second, from_second) ? from_first : from_second;
  glm::dvec3 direction = x.x * (t1 + fu * n) + x.y * (t2 + fv * n);
  direction -= glm::dot(direction, n) * n;
  c.d1 = glm::length(direction) > 1e-12 ? glm::normalize(direction) : t1;
  c.d2 = glm::normalize(glm::cross(n, c.d1));
  return c;
}

}  // namespace

PrincipalCurvatures principal_curvatures(const Mesh& mesh) {
  const size_t vertex_count = mesh.positions.size();
  const std::vector<glm::vec3> normals =
      mesh.normals.size() == vertex_count ? mesh.normals : vertex_normals(mesh.positions, mesh.triangles);
  const VertexAdjacency adjacency = vertex_adjacency(mesh.positions, mesh.triangles);
  const size_t groups = adjacency.group_count();

  // One normal per welded group: the mean of its copies' normals.
  std::vector<glm::dvec3> group_normal(groups, glm::dvec3(0.0));
  for (size_t v = 0; v < vertex_count; ++v) group_normal[adjacency.group[v]] += glm::dvec3(normals[v]);

  std::vector<VertexCurvature> curvature(groups);
  std::vector<uint32_t> stamp(groups, UINT32_MAX);
  std::vector<uint32_t> ring;
  std::vector<glm::dvec3> local;
  for (uint32_t g = 0; g < groups; ++g) {
    const glm::dvec3 p(mesh.positions[adjacency.representative[g]]);
    if (glm::length(group_normal[g]) < 1e-12) continue;
    const glm::dvec3 n = glm::normalize(group_normal[g]);
    // The two-ring: neighbours and their neighbours, without g itself.
    ring.clear();
    stamp[g] = g;
    for (const uint32_t* a = adjacency.begin(g); a != adjacency.end(g); ++a) {
      if (stamp[*a] != g) ring.push_back(*a), stamp[*a] = g;
      for (const uint32_t* b = adjacency.begin(*a); b != adjacency.end(*a); ++b)
        if (stamp[*b] != g) ring.push_back(*b), stamp[*b] = g;
    }
    if (ring.size() < 3) continue;
    const glm::dvec3 t1 = perpendicular(n), t2 = glm::cross(n, t1);
    double spread = 0.0;
    for (uint32_t r : ring)
      spread += glm::length(glm::dvec3(mesh.positions[adjacency.representative[r]]) - p);
    spread /= double(ring.size());
    if (!(spread > 0.0)) continue;
    local.clear();
    for (uint32_t r : ring) {  // coordinates in the tangent frame, scaled to unit spread for conditioning
      const glm::dvec3 d = (glm::dvec3(mesh.positions[adjacency.representative[r]]) - p) / spread;
      local.emplace_back(glm::dot(d, t1), glm::dot(d, t2), glm::dot(d, n));
    }
    std::array<double, 5> q{};
    const bool fitted = local.size() >= 5 ? fit_quadric<5>(local, &q) || fit_quadric<3>(local, &q)
                                          : fit_quadric<3>(local, &q);
    if (!fitted) continue;
    for (int k = 0; k < 3; ++k)
      q[size_t(k)] /= spread;  // back to model units (the linear terms are unitless)
    curvature[g] = shape_operator(q, t1, t2, n);
  }

  PrincipalCurvatures result;
  result.max_curvature.resize(vertex_count);
  result.min_curvature.resize(vertex_count);
  result.max_direction.resize(vertex_count);
  result.min_direction.resize(vertex_count);
  for (size_t v = 0; v < vertex_count; ++v) {
    const VertexCurvature& c = curvature[adjacency.group[v]];
    const glm::dvec3 n = glm::length(glm::dvec3(normals[v])) > 0.0 ? glm::normalize(glm::dvec3(normals[v]))
                                                                   : glm::dvec3(0, 0, 1);
    glm::dvec3 d1 = c.fallback ? perpendicular(n) : c.d1;
    d1 -= glm::dot(d1, n) * n;  // tangent to this copy's own normal
    d1 = glm::length(d1) > 1e-12 ? glm::normalize(d1) : perpendicular(n);
    result.max_curvature[v] = float(c.k1);
    result.min_curvature[v] = float(c.k2);
    result.max_direction[v] = glm::vec3(d1);
    result.min_direction[v] = glm::vec3(glm::normalize(glm::cross(n, d1)));
  }
  for (const VertexCurvature& c : curvature) result.fallback_vertices += c.fallback ? 1 : 0;
  return result;
}

std::vector<glm::vec3> principal_directions(const Mesh& mesh) {
  return principal_curvatures(mesh).max_direction;
}

std::vector<float> mean_curvature(const Mesh& mesh) {
  const PrincipalCurvatures c = principal_curvatures(mesh);
  std::vector<float> mean(c.max_curvature.size());
  for (size_t v = 0; v < mean.size(); ++v) mean[v] = 0.5f * (c.max_curvature[v] + c.min_curvature[v]);
  return mean;
}

}  // namespace relievo
