#include "relief/poisson_profile.h"

#include <algorithm>
#include <cmath>

namespace relievo {

PoissonProfile poisson_profile(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                               std::span<const uint8_t> fixed, double tolerance, size_t max_iterations) {
  const size_t nv = positions.size(), nf = triangles.size();
  // Per triangle, the stiffness weight of the edge opposite each corner: cot(angle) / 2.
  std::vector<glm::dvec3> weight(nf);
  std::vector<double> rhs(nv, 0.0), diagonal(nv, 0.0);
  for (size_t f = 0; f < nf; ++f) {
    const glm::uvec3 t = triangles[f];
    const glm::dvec2 p[3] = {glm::dvec2(positions[t.x]), glm::dvec2(positions[t.y]),
                             glm::dvec2(positions[t.z])};
    const glm::dvec2 e01 = p[1] - p[0], e02 = p[2] - p[0];
    const double area2 = e01.x * e02.y - e01.y * e02.x;
    if (!(area2 > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      weight[f][k] = 0.5 * glm::dot(a, b) / area2;  // cot = dot / |cross|
      rhs[t[k]] += 4.0 * area2 / 6.0;               // c · (lumped mass = area / 3), c = 4
    }
    for (int k = 0; k < 3; ++k) {
      const double w = weight[f][k];
      diagonal[t[(k + 1) % 3]] += w;
      diagonal[t[(k + 2) % 3]] += w;
    }
  }
  const auto apply = [&](const std::vector<double>& x, std::vector<double>* y) {
    std::fill(y->begin(), y->end(), 0.0);
    for (size_t f = 0; f < nf; ++f) {
      const glm::uvec3 t = triangles[f];
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = t[(k + 1) % 3], j = t[(k + 2) % 3];
        const double flow = weight[f][k] * (x[i] - x[j]);
        (*y)[i] += flow;
        (*y)[j] -= flow;
      }
    }
    for (size_t v = 0; v < nv; ++v)
      if (fixed[v]) (*y)[v] = 0.0;
  };
  PoissonProfile out;
  std::vector<double> x(nv, 0.0), r(nv), z(nv), d(nv), q(nv);
  for (size_t v = 0; v < nv; ++v) r[v] = fixed[v] ? 0.0 : rhs[v];
  const auto precondition = [&](const std::vector<double>& in, std::vector<double>* o) {
    for (size_t v = 0; v < nv; ++v) (*o)[v] = !fixed[v] && diagonal[v] > 0.0 ? in[v] / diagonal[v] : 0.0;
  };
  const auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (size_t v = 0; v < nv; ++v) s += a[v] * b[v];
    return s;
  };
  precondition(r, &z);
  d = z;
  double rz = dot(r, z);
  const double target = tolerance * tolerance * std::max(dot(r, r), 1e-300);
  for (; out.iterations < max_iterations; ++out.iterations) {
    if (dot(r, r) <= target) {
      out.converged = true;
      break;
    }
    apply(d, &q);
    const double dq = dot(d, q);
    if (!(dq > 0.0)) break;
    const double alpha = rz / dq;
    for (size_t v = 0; v < nv; ++v) x[v] += alpha * d[v], r[v] -= alpha * q[v];
    precondition(r, &z);
    const double rz_next = dot(r, z);
    const double beta = rz_next / rz;
    rz = rz_next;
    for (size_t v = 0; v < nv; ++v) d[v] = z[v] + beta * d[v];
  }
  out.height.resize(nv);
  for (size_t v = 0; v < nv; ++v) out.height[v] = fixed[v] ? 0.0f : float(std::sqrt(std::max(0.0, x[v])));
  return out;
}

}  // namespace relievo
