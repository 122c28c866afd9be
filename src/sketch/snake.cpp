// refine_contour (snake.h): the semi-implicit KWT snake with scale-space continuation.
#include "sketch/snake.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "compose/relief_anisotropy.h"
#include "core/error.h"
#include "relief/polygon.h"

namespace relievo {

namespace {

// The Cholesky factor L (row-major, lower) of the n × n matrix A + γI, A the snake's cyclic pentadiagonal
// internal-energy matrix. Dense: n is a few hundred at most, and the factor's fill-in reaches the last
// columns anyway (the cyclic corners).
struct Factor {
  int n = 0;
  std::vector<double> lower;
  double& at(int i, int j) { return lower[size_t(i) * size_t(n) + size_t(j)]; }
  double at(int i, int j) const { return lower[size_t(i) * size_t(n) + size_t(j)]; }
};

std::vector<double> internal_matrix(int n, double alpha, double beta) {
  std::vector<double> a(size_t(n) * size_t(n), 0.0);
  const double band[5] = {beta, -alpha - 4.0 * beta, 2.0 * alpha + 6.0 * beta, -alpha - 4.0 * beta, beta};
  for (int i = 0; i < n; ++i)
    for (int k = -2; k <= 2; ++k) a[size_t(i) * size_t(n) + size_t((i + k + n) % n)] += band[k + 2];
  return a;
}

Factor cholesky(std::vector<double> m, int n) {
  Factor f{n, std::vector<double>(size_t(n) * size_t(n), 0.0)};
  for (int j = 0; j < n; ++j) {
    double d = m[size_t(j) * size_t(n) + size_t(j)];
    for (int k = 0; k < j; ++k) d -= f.at(j, k) * f.at(j, k);
    f.at(j, j) = std::sqrt(d);  // d > 0: A is positive semi-definite and γ > 0
    for (int i = j + 1; i < n; ++i) {
      double s = m[size_t(i) * size_t(n) + size_t(j)];
      for (int k = 0; k < j; ++k) s -= f.at(i, k) * f.at(j, k);
      f.at(i, j) = s / f.at(j, j);
    }
  }
  return f;
}

// Solves L Lᵀ x = b in place.
void solve(const Factor& f, std::vector<double>& b) {
  const int n = f.n;
  for (int i = 0; i < n; ++i) {
    double s = b[size_t(i)];
    for (int k = 0; k < i; ++k) s -= f.at(i, k) * b[size_t(k)];
    b[size_t(i)] = s / f.at(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[size_t(i)];
    for (int k = i + 1; k < n; ++k) s -= f.at(k, i) * b[size_t(k)];
    b[size_t(i)] = s / f.at(i, i);
  }
}

// ∇P for P the smoothed gradient magnitude, scaled so its longest vector within `margin` px of the
// contour's bounding box has length 1 (all zero on a flat neighbourhood).
Image<glm::vec2> image_force(const Image<float>& luminance, float sigma,
                             const std::vector<glm::vec2>& contour, float margin) {
  const Image<float> edge = smoothed_gradient_magnitude(luminance, sigma);
  const int w = edge.width, h = edge.height;
  Image<glm::vec2> force(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      force(x, y) = 0.5f * glm::vec2(edge.clamped(x + 1, y) - edge.clamped(x - 1, y),
                                     edge.clamped(x, y + 1) - edge.clamped(x, y - 1));
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec2 p : contour) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const int x0 = std::clamp(int(lo.x - margin), 0, w - 1), x1 = std::clamp(int(hi.x + margin), 0, w - 1);
  const int y0 = std::clamp(int(lo.y - margin), 0, h - 1), y1 = std::clamp(int(hi.y + margin), 0, h - 1);
  float strongest = 0.0f;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) strongest = std::max(strongest, glm::length(force(x, y)));
  // Below this the neighbourhood is flat up to rounding: no force rather than amplified noise.
  if (!(strongest > 1e-6f)) strongest = INFINITY;
  for (glm::vec2& f : force.pixels) f /= strongest;
  return force;
}

void check_params(const Image<float>& luminance, const std::vector<glm::vec2>& contour,
                  const SnakeParams& p) {
  if (luminance.empty()) throw InputError("refine_contour: the image is empty");
  if (contour.size() < 3) throw InputError("refine_contour: the contour has fewer than 3 points");
  for (const glm::vec2 q : contour)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) throw InputError("refine_contour: a point is not finite");
  if (!(perimeter(contour) > 0.0)) throw InputError("refine_contour: the contour has no length");
  const bool ok = p.alpha >= 0.0f && p.beta >= 0.0f && p.gamma > 0.0f && p.kappa >= 0.0f &&
                  p.iterations >= 0 && p.spacing > 0.0f && p.min_points >= 4 &&
                  p.max_points >= p.min_points && p.max_displacement >= 0.0f && std::isfinite(p.alpha) &&
                  std::isfinite(p.beta) && std::isfinite(p.gamma) && std::isfinite(p.kappa);
  if (!ok) throw InputError("refine_contour: a parameter is outside its range");
  for (const float sigma : p.sigmas)
    if (!(sigma > 0.0f) || !std::isfinite(sigma)) throw InputError("refine_contour: a sigma is not > 0");
}

// One stage: `iterations` semi-implicit steps at one σ. rest: the starting contour (same size as v), the
// rest shape of the internal energy and the anchors of max_displacement.
void settle(const Image<float>& luminance, float sigma, const SnakeParams& p,
            const std::vector<glm::vec2>& rest, std::vector<glm::vec2>& v) {
  const int n = int(v.size());
  std::vector<double> a = internal_matrix(n, p.alpha, p.beta);
  // A v⁰ per coordinate: the internal force that keeps the rest shape in balance.
  std::vector<double> rest_x(size_t(n), 0.0), rest_y(size_t(n), 0.0);
  if (p.rest_shape)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        rest_x[size_t(i)] += a[size_t(i) * size_t(n) + size_t(j)] * rest[size_t(j)].x;
        rest_y[size_t(i)] += a[size_t(i) * size_t(n) + size_t(j)] * rest[size_t(j)].y;
      }
  for (int i = 0; i < n; ++i) a[size_t(i) * size_t(n) + size_t(i)] += p.gamma;
  const Factor factor = cholesky(std::move(a), n);
  const Image<glm::vec2> force = image_force(luminance, sigma, v, 3.0f * sigma + p.spacing);
  const glm::vec2 extent(float(luminance.width), float(luminance.height));
  std::vector<double> bx(static_cast<size_t>(n)), by(static_cast<size_t>(n));
  for (int t = 0; t < p.iterations; ++t) {
    for (int i = 0; i < n; ++i) {
      const glm::vec2 f = p.kappa * sample_bilinear(force, v[size_t(i)]);
      bx[size_t(i)] = p.gamma * v[size_t(i)].x + f.x + rest_x[size_t(i)];
      by[size_t(i)] = p.gamma * v[size_t(i)].y + f.y + rest_y[size_t(i)];
    }
    solve(factor, bx);
    solve(factor, by);
    for (int i = 0; i < n; ++i) {
      glm::vec2 q(float(bx[size_t(i)]), float(by[size_t(i)]));
      const glm::vec2 from = rest[size_t(i)];
      const float moved = glm::distance(q, from);
      if (moved > p.max_displacement) q = from + (q - from) * (p.max_displacement / moved);
      v[size_t(i)] = glm::clamp(q, glm::vec2(0.0f), extent);
    }
  }
}

}  // namespace

Image<float> smoothed_gradient_magnitude(const Image<float>& luminance, float sigma) {
  const Image<float> smooth = sigma > 0.0f ? gaussian_blur(luminance, sigma) : luminance;
  const int w = smooth.width, h = smooth.height;
  Image<float> magnitude(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int xl = std::max(x - 1, 0), xr = std::min(x + 1, w - 1);
      const int yu = std::max(y - 1, 0), yd = std::min(y + 1, h - 1);
      const float gx = (smooth(xr, y) - smooth(xl, y)) / float(std::max(xr - xl, 1));
      const float gy = (smooth(x, yd) - smooth(x, yu)) / float(std::max(yd - yu, 1));
      magnitude(x, y) = std::sqrt(gx * gx + gy * gy);
    }
  return magnitude;
}

std::vector<glm::vec2> refine_contour(const Image<float>& luminance, std::vector<glm::vec2> contour,
                                      const SnakeParams& params) {
  check_params(luminance, contour, params);
  std::vector<glm::vec2> v = resample_closed(contour, params.spacing, params.min_points, params.max_points);
  const glm::vec2 extent(float(luminance.width), float(luminance.height));
  for (glm::vec2& q : v) q = glm::clamp(q, glm::vec2(0.0f), extent);
  const std::vector<glm::vec2> start = v;
  for (size_t stage = 0; stage < params.sigmas.size(); ++stage) {
    // Between stages the points are re-spaced evenly along the contour (the image force bunches them);
    // the rest shape stays the starting contour.
    if (stage > 0) v = resample_closed(v, 0.0f, int(v.size()), int(v.size()));
    settle(luminance, params.sigmas[stage], params, start, v);
  }
  return v;
}

}  // namespace relievo
