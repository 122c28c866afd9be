// refine_contour (snake.h): the semi-implicit KWT snake with scale-space continuation.
#include "sketch/snake.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/blur.h"
#include "core/error.h"
#include "relief/polygon.h"

namespace relievo {

namespace {

// The snake's internal-energy matrix A: cyclic pentadiagonal, row i holding band[k + 2] at column
// (i + k) mod n for k = −2 … 2 (entries that wrap onto one column add up, as for n = 4).
struct Pentadiagonal {
  int n = 0;
  double band[5] = {};
  double operator()(int i, int j) const {
    double sum = 0.0;
    for (int k = -2; k <= 2; ++k) sum += (i + k + n) % n == j ? band[k + 2] : 0.0;
    return sum;
  }
  glm::dvec2 times(const std::vector<glm::vec2>& v, int i) const {
    glm::dvec2 sum(0.0);
    for (int k = -2; k <= 2; ++k) sum += band[k + 2] * glm::dvec2(v[size_t((i + k + n) % n)]);
    return sum;
  }
};

Pentadiagonal internal_matrix(int n, double alpha, double beta) {
  return {n, {beta, -alpha - 4.0 * beta, 2.0 * alpha + 6.0 * beta, -alpha - 4.0 * beta, beta}};
}

// The Cholesky factor L of A + γI (symmetric positive definite: A is positive semi-definite, γ > 0). A
// factor keeps its matrix's envelope: below the diagonal A reaches two columns back, except in its last
// two rows, which the cyclic corners fill from column 0. So row i of L is stored from column first(i) on,
// and factoring and each solve take O(n).
struct Factor {
  int n = 0;
  std::vector<double> values;
  std::vector<size_t> row_start;  // values[row_start[i] + j − first(i)] = L(i, j)
  int first(int i) const { return i >= n - 2 ? 0 : std::max(0, i - 2); }
  double& at(int i, int j) { return values[row_start[size_t(i)] + size_t(j - first(i))]; }
  double at(int i, int j) const { return values[row_start[size_t(i)] + size_t(j - first(i))]; }
};

Factor cholesky(const Pentadiagonal& a, double gamma) {
  const int n = a.n;
  Factor f{n, {}, {}};
  for (int i = 0; i < n; ++i) {
    f.row_start.push_back(f.values.size());
    f.values.resize(f.values.size() + size_t(i - f.first(i) + 1), 0.0);
  }
  for (int i = 0; i < n; ++i)
    for (int j = f.first(i); j <= i; ++j) {
      double s = a(i, j) + (i == j ? gamma : 0.0);
      for (int k = std::max(f.first(i), f.first(j)); k < j; ++k) s -= f.at(i, k) * f.at(j, k);
      f.at(i, j) = i == j ? std::sqrt(s) : s / f.at(j, j);
    }
  return f;
}

// Solves L Lᵀ x = b in place: forward along the rows of L, backward along its columns.
void solve(const Factor& f, std::vector<double>& b) {
  const int n = f.n;
  for (int i = 0; i < n; ++i) {
    double s = b[size_t(i)];
    for (int k = f.first(i); k < i; ++k) s -= f.at(i, k) * b[size_t(k)];
    b[size_t(i)] = s / f.at(i, i);
  }
  // Column i of L below the diagonal: rows i + 1, i + 2 and the last two.
  for (int i = n - 1; i >= 0; --i) {
    double s = b[size_t(i)];
    for (int k = i + 1; k <= std::min(i + 2, n - 1); ++k) s -= f.at(k, i) * b[size_t(k)];
    for (int k = std::max(i + 3, n - 2); k < n; ++k) s -= f.at(k, i) * b[size_t(k)];
    b[size_t(i)] = s / f.at(i, i);
  }
}

// ∇P over the part of the image the contour can reach, on a grid `step` px apart (a wide σ needs no
// fine grid: the blur costs O(σ) per pixel, so it runs on the coarse grid with σ / step).
struct ForceField {
  Image<glm::vec2> force;  // longest vector 1 (all zero on a flat field)
  glm::vec2 origin{0.0f};  // image position of the grid's corner
  float step = 1.0f;
  glm::vec2 at(glm::vec2 p) const { return sample_bilinear(force, (p - origin) / step); }
};

// The mean of each step × step block of the image's [x0, x1) × [y0, y1) (blocks clipped at the end).
Image<float> block_means(const Image<float>& image, int x0, int y0, int x1, int y1, int step) {
  Image<float> out((x1 - x0 + step - 1) / step, (y1 - y0 + step - 1) / step);
  for (int j = 0; j < out.height; ++j)
    for (int i = 0; i < out.width; ++i) {
      float sum = 0.0f;
      int count = 0;
      for (int y = y0 + j * step; y < std::min(y1, y0 + (j + 1) * step); ++y)
        for (int x = x0 + i * step; x < std::min(x1, x0 + (i + 1) * step); ++x, ++count) sum += image(x, y);
      out(i, j) = sum / float(count);
    }
  return out;
}

// The field for one σ around the contour: its bounding box grown by `reach` (how far points may move)
// and 6σ (the capture range and the blur's support), clipped to the image.
ForceField image_force(const Image<float>& luminance, float sigma, const std::vector<glm::vec2>& contour,
                       float reach) {
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec2 p : contour) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float margin = std::min(reach, float(luminance.width + luminance.height)) + 6.0f * sigma;
  const auto clip = [](float v, int size) { return int(std::clamp(v, 0.0f, float(size))); };
  const int x0 = clip(std::floor(lo.x - margin), luminance.width),
            x1 = clip(std::ceil(hi.x + margin), luminance.width);
  const int y0 = clip(std::floor(lo.y - margin), luminance.height),
            y1 = clip(std::ceil(hi.y + margin), luminance.height);
  ForceField field;
  field.step = std::max(1.0f, std::floor(0.5f * sigma));
  field.origin = glm::vec2(float(x0), float(y0));
  if (x1 <= x0 || y1 <= y0) return field;
  const int step = int(field.step);
  const Image<float> edge =
      smoothed_gradient_magnitude(block_means(luminance, x0, y0, x1, y1, step), sigma / field.step);
  field.force.reset(edge.width, edge.height);
  float strongest = 0.0f;
  for (int y = 0; y < edge.height; ++y)
    for (int x = 0; x < edge.width; ++x) {
      const glm::vec2 f = 0.5f * glm::vec2(edge.clamped(x + 1, y) - edge.clamped(x - 1, y),
                                           edge.clamped(x, y + 1) - edge.clamped(x, y - 1));
      field.force(x, y) = f;
      strongest = std::max(strongest, glm::length(f));
    }
  // Below this the field is flat up to rounding: no force rather than amplified noise.
  if (!(strongest > 1e-6f)) strongest = INFINITY;
  for (glm::vec2& f : field.force.pixels) f /= strongest;
  return field;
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
  const Pentadiagonal a = internal_matrix(n, p.alpha, p.beta);
  // A v⁰: the internal force that keeps the rest shape in balance.
  std::vector<glm::dvec2> rest_force(size_t(n), glm::dvec2(0.0));
  if (p.rest_shape)
    for (int i = 0; i < n; ++i) rest_force[size_t(i)] = a.times(rest, i);
  const Factor factor = cholesky(a, p.gamma);
  const ForceField force = image_force(luminance, sigma, v, p.max_displacement);
  const glm::vec2 extent(float(luminance.width), float(luminance.height));
  std::vector<double> bx(static_cast<size_t>(n)), by(static_cast<size_t>(n));
  for (int t = 0; t < p.iterations; ++t) {
    for (int i = 0; i < n; ++i) {
      const glm::vec2 f = force.force.empty() ? glm::vec2(0.0f) : p.kappa * force.at(v[size_t(i)]);
      bx[size_t(i)] = p.gamma * v[size_t(i)].x + f.x + rest_force[size_t(i)].x;
      by[size_t(i)] = p.gamma * v[size_t(i)].y + f.y + rest_force[size_t(i)].y;
    }
    solve(factor, bx);
    solve(factor, by);
    for (int i = 0; i < n; ++i) {
      glm::vec2 q{float(bx[size_t(i)]), float(by[size_t(i)])};
      const glm::vec2 from = rest[size_t(i)];
      const float moved = glm::distance(q, from);
      if (moved > p.max_displacement) q = from + (q - from) * (p.max_displacement / moved);
      v[size_t(i)] = glm::clamp(q, glm::vec2(0.0f), extent);
    }
  }
}

constexpr double kUneven = 1.5;

// The longest step between consecutive points over the shortest (∞ when two coincide).
double unevenness(const std::vector<glm::vec2>& v) {
  double shortest = INFINITY, longest = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const double step = glm::distance(glm::dvec2(v[i]), glm::dvec2(v[(i + 1) % v.size()]));
    shortest = std::min(shortest, step);
    longest = std::max(longest, step);
  }
  return shortest > 0.0 ? longest / shortest : INFINITY;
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
    // Where the image force has bunched the points (steps unequal by more than kUneven), they are
    // re-spaced evenly before the next stage; an even contour is left as it is, so on a flat image the
    // snake keeps its start.
    if (stage > 0 && unevenness(v) > kUneven) v = resample_closed(v, 0.0f, int(v.size()), int(v.size()));
    settle(luminance, params.sigmas[stage], params, start, v);
  }
  return v;
}

}  // namespace relievo
