#include "form/poisson_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory.h"
#include "core/report.h"
#include "form/dct_poisson.h"

namespace relievo {
namespace {

// The coarse operator is the 5-point operator rediscretised on the 2h grid, scale ¼ per level. That is
// twice the Galerkin operator of the piecewise-constant transfers used here (R A P = ½ · 5-point): the
// coarse correction is doubled, which makes up for the weakness of constant interpolation.
constexpr float kCoarseScale = 0.25f;
// Levels stop coarsening below this many cells on the shorter side.
constexpr int kCoarsestSide = 4;
// Symmetric red-black sweeps on the coarsest level (a few dozen cells at most).
constexpr int kCoarsestSweeps = 16;
// Red-black sweeps before and after the coarse correction.
constexpr int kSmoothingSweeps = 2;

// n zeros in storage backed by huge pages where possible: every buffer here is written all over at once,
// and a page fault per 4 KiB page would cost more than the solve.
std::vector<float> zeros(size_t n) {
  std::vector<float> v;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(float));
  v.assign(n, 0.0f);
  return v;
}

// One multigrid level: a grid with a one-cell frame of zeros around it (stride w + 2), so every cell has
// four neighbours in memory. Operator: scale · (degree_p x_p − Σ_{q ~ p} x_q) on active cells; inactive
// cells are Dirichlet zero, the frame is absent (degree counts only neighbours inside the grid). Loops
// run over the rows and columns [i0, i1) × [j0, j1) that hold active cells.
struct Level {
  int w = 0, h = 0, stride = 0;
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  float scale = 1.0f;
  std::vector<float> degree;      // in-grid neighbours of active cells (> 0), 0 elsewhere
  std::vector<float> inv_degree;  // 1 / degree on active cells, 0 elsewhere
  std::vector<float> x, rhs;
  size_t at(int i, int j) const { return size_t(j + 1) * size_t(stride) + size_t(i + 1); }
  bool active(size_t p) const { return degree[p] > 0.0f; }
};

Level make_level(int w, int h, float scale) {
  Level level;
  level.w = w;
  level.h = h;
  level.stride = w + 2;
  level.scale = scale;
  level.i0 = w;
  level.j0 = h;
  const size_t n = size_t(w + 2) * size_t(h + 2);
  for (auto* v : {&level.degree, &level.inv_degree, &level.x, &level.rhs}) *v = zeros(n);
  return level;
}

void set_active(Level* level, int i, int j) {
  const int degree = (i > 0) + (i + 1 < level->w) + (j > 0) + (j + 1 < level->h);
  const size_t p = level->at(i, j);
  level->degree[p] = float(degree);
  level->inv_degree[p] = degree > 0 ? 1.0f / float(degree) : 0.0f;
  level->i0 = std::min(level->i0, i);
  level->i1 = std::max(level->i1, i + 1);
  level->j0 = std::min(level->j0, j);
  level->j1 = std::max(level->j1, j + 1);
}

bool block_active(const Level& fine, int i, int j) {
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di)
      if (2 * i + di < fine.w && 2 * j + dj < fine.h && !fine.active(fine.at(2 * i + di, 2 * j + dj)))
        return false;
  return true;
}

// The hierarchy: level 0 is the covered mask (top_level); a coarse cell is active when every pixel of its 2×2 block
// inside the grid is active, so a coarse level keeps an inactive cell wherever the fine one has one and
// every coarse operator stays definite.
Level top_level(const Image<uint8_t>& covered) {
  Level level = make_level(covered.width, covered.height, 1.0f);
  for (int j = 0; j < covered.height; ++j)
    for (int i = 0; i < covered.width; ++i)
      if (covered(i, j)) set_active(&level, i, j);
  return level;
}

void add_coarse_levels(std::vector<Level>* hierarchy) {
  std::vector<Level>& levels = *hierarchy;
  while (std::min(levels.back().w, levels.back().h) >= 2 * kCoarsestSide) {
    const Level& fine = levels.back();
    Level coarse = make_level((fine.w + 1) / 2, (fine.h + 1) / 2, fine.scale * kCoarseScale);
    for (int j = fine.j0 / 2; j < (fine.j1 + 1) / 2; ++j)
      for (int i = fine.i0 / 2; i < (fine.i1 + 1) / 2; ++i)
        if (block_active(fine, i, j)) set_active(&coarse, i, j);
    if (coarse.i1 == 0) break;  // nothing is active any more
    levels.push_back(std::move(coarse));
  }
}

// Gauss-Seidel on the cells of one colour ((i + j) % 2 == colour); inactive cells stay 0.
void sweep(Level* level, int colour) {
  const float inv_scale = 1.0f / level->scale;
  const size_t s = size_t(level->stride);
  float* x = level->x.data();
  const float* rhs = level->rhs.data();
  const float* inv_degree = level->inv_degree.data();
  for (int j = level->j0; j < level->j1; ++j) {
    const size_t end = level->at(level->i1, j);
    for (size_t p = level->at(level->i0 + ((level->i0 + j + colour) & 1), j); p < end; p += 2)
      x[p] = inv_degree[p] * (rhs[p] * inv_scale + x[p - 1] + x[p + 1] + x[p - s] + x[p + s]);
  }
}

// (scale · A x)_p at an active cell p.
inline float apply_at(const Level& level, const float* x, size_t p) {
  const size_t s = size_t(level.stride);
  return level.scale * (level.degree[p] * x[p] - (x[p - 1] + x[p + 1] + x[p - s] + x[p + s]));
}

// (scale · A x)_p on active cells, 0 on inactive ones.
inline float apply_masked(const Level& level, const float* x, size_t p) {
  return level.degree[p] > 0.0f ? apply_at(level, x, p) : 0.0f;
}

// The coarse right-hand side: ¼ Σ of the fine residual rhs − A x over each active coarse cell's block.
void restrict_residual(const Level& fine, Level* coarse) {
  const float* x = fine.x.data();
  for (int j = coarse->j0; j < coarse->j1; ++j)
    for (int i = coarse->i0; i < coarse->i1; ++i) {
      const size_t c = coarse->at(i, j);
      if (!coarse->active(c)) continue;
      float sum = 0.0f;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int fi = 2 * i + di, fj = 2 * j + dj;
          if (fi >= fine.w || fj >= fine.h) continue;
          const size_t p = fine.at(fi, fj);
          sum += fine.rhs[p] - apply_at(fine, x, p);
        }
      coarse->rhs[c] = 0.25f * sum;
    }
}

// x += P x_coarse: every active fine cell takes its block's correction.
void prolong_correction(const Level& coarse, Level* fine) {
  for (int j = fine->j0; j < fine->j1; ++j) {
    const float* from = coarse.x.data() + coarse.at(0, j / 2);
    float* x = fine->x.data() + fine->at(0, j);
    const float* degree = fine->degree.data() + fine->at(0, j);
    for (int i = fine->i0; i < fine->i1; ++i) x[i] += degree[i] > 0.0f ? from[i / 2] : 0.0f;
  }
}

void smooth(Level* level, bool forward) {
  for (int k = 0; k < kSmoothingSweeps; ++k) {
    sweep(level, forward ? 0 : 1);
    sweep(level, forward ? 1 : 0);
  }
}

// One V-cycle from x = 0: red-black before, black-red after the coarse correction, so the cycle is a
// symmetric operator (a valid conjugate-gradient preconditioner).
void v_cycle(std::vector<Level>* levels, size_t l) {
  Level& level = (*levels)[l];
  std::fill(level.x.begin(), level.x.end(), 0.0f);
  if (l + 1 == levels->size()) {
    for (int k = 0; k < kCoarsestSweeps; ++k) smooth(&level, true);
    for (int k = 0; k < kCoarsestSweeps; ++k) smooth(&level, false);
    return;
  }
  smooth(&level, true);
  Level& coarse = (*levels)[l + 1];
  restrict_residual(level, &coarse);
  v_cycle(levels, l + 1);
  prolong_correction(coarse, &level);
  smooth(&level, false);
}

double dot(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (size_t p = 0; p < a.size(); ++p) sum += double(a[p]) * double(b[p]);
  return sum;
}

// b = Σ_{q ~ p} g_{q→p} on covered pixels (edges to uncovered pixels carry no gradient), 0 elsewhere.
Image<float> right_hand_side(const Image<float>& gx, const Image<float>& gy, const Image<uint8_t>& covered) {
  const int w = gx.width, h = gx.height;
  Image<float> b(w, h, 0.0f);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (!covered(i, j)) continue;
      float sum = 0.0f;
      if (i > 0 && covered(i - 1, j)) sum += gx(i - 1, j);
      if (i + 1 < w && covered(i + 1, j)) sum -= gx(i, j);
      if (j > 0 && covered(i, j - 1)) sum += gy(i, j - 1);
      if (j + 1 < h && covered(i, j + 1)) sum -= gy(i, j);
      b(i, j) = sum;
    }
  }
  return b;
}

// The DCT solution shifted so the ring of background pixels around the model averages 0, 0 off the model.
// When no pixel is uncovered (*has_background false) the shift puts the minimum at 0 instead, and the
// result is final.
Image<float> initial_guess(const Image<float>& b, const Image<uint8_t>& covered, bool* has_background) {
  Image<float> u = solve_neumann_dct(b);
  const int w = u.width, h = u.height;
  double ring_sum = 0.0;
  size_t ring_count = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (covered(i, j)) continue;
      const bool ring = (i > 0 && covered(i - 1, j)) || (i + 1 < w && covered(i + 1, j)) ||
                        (j > 0 && covered(i, j - 1)) || (j + 1 < h && covered(i, j + 1));
      if (!ring) continue;
      ring_sum += u(i, j);
      ++ring_count;
    }
  *has_background = std::find(covered.pixels.begin(), covered.pixels.end(), uint8_t(0)) != covered.pixels.end();
  const float shift = *has_background ? (ring_count > 0 ? float(ring_sum / double(ring_count)) : 0.0f)
                                      : *std::min_element(u.pixels.begin(), u.pixels.end());
  for (size_t p = 0; p < u.pixels.size(); ++p) u.pixels[p] = covered.pixels[p] ? u.pixels[p] - shift : 0.0f;
  return u;
}

struct CgOutcome {
  int iterations = 0;
  double residual = 0.0;
};

// Multigrid-preconditioned conjugate gradients on level 0 of the hierarchy, from x (in/out, padded). The
// residual lives in level 0's rhs and the preconditioned residual in its x, where the V-cycle reads and
// writes them.
CgOutcome conjugate_gradients(std::vector<Level>* levels, const std::vector<float>& b, const PoissonParams& params,
                              std::vector<float>* x) {
  const size_t n = b.size();
  std::vector<float> initial_residual = zeros(n);
  {
    const Level& top = (*levels)[0];
    for (int j = top.j0; j < top.j1; ++j)
      for (size_t k = top.at(top.i0, j); k < top.at(top.i1, j); ++k)
        initial_residual[k] = top.active(k) ? b[k] - apply_at(top, x->data(), k) : 0.0f;
  }
  const double b_norm = std::sqrt(dot(b, b));
  CgOutcome outcome;
  outcome.residual = std::sqrt(dot(initial_residual, initial_residual)) / b_norm;
  if (outcome.residual <= params.tolerance) return outcome;  // the initial guess is good enough
  add_coarse_levels(levels);
  Level& top = (*levels)[0];
  std::vector<float>& r = top.rhs;
  const std::vector<float>& z = top.x;
  r = std::move(initial_residual);
  std::vector<float> p = zeros(n), q = zeros(n);
  v_cycle(levels, 0);
  p = z;
  double rz = dot(r, z);
  while (outcome.iterations < params.max_iterations) {
    double pq = 0.0;
    for (int j = top.j0; j < top.j1; ++j)
      for (size_t k = top.at(top.i0, j); k < top.at(top.i1, j); ++k) {
        q[k] = apply_masked(top, p.data(), k);
        pq += double(p[k]) * double(q[k]);
      }
    if (!(pq > 0.0)) break;
    const float alpha = float(rz / pq);
    double rr = 0.0;
    for (size_t k = 0; k < n; ++k) {
      (*x)[k] += alpha * p[k];
      r[k] -= alpha * q[k];
      rr += double(r[k]) * double(r[k]);
    }
    ++outcome.iterations;
    outcome.residual = std::sqrt(rr) / b_norm;
    if (outcome.residual <= params.tolerance) break;
    v_cycle(levels, 0);
    const double rz_next = dot(r, z);
    const float beta = float(rz_next / rz);
    rz = rz_next;
    for (size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  return outcome;
}

}  // namespace

Image<float> integrate_gradients(const Image<float>& gx, const Image<float>& gy, const Image<uint8_t>& covered,
                                 const PoissonParams& params, PoissonReport* report) {
  if (gx.empty() || gx.width != gy.width || gx.height != gy.height || gx.width != covered.width ||
      gx.height != covered.height)
    throw InputError("form: gradient and coverage images must have one non-zero size, got " +
                     std::to_string(gx.width) + "x" + std::to_string(gx.height) + ", " + std::to_string(gy.width) +
                     "x" + std::to_string(gy.height) + " and " + std::to_string(covered.width) + "x" +
                     std::to_string(covered.height));
  PoissonReport local;
  PoissonReport& out = report ? *report : local;
  out = PoissonReport{};
  Stopwatch clock;
  const Image<float> b = right_hand_side(gx, gy, covered);
  if (std::all_of(b.pixels.begin(), b.pixels.end(), [](float v) { return v == 0.0f; })) {
    out.converged = true;  // a flat field integrates to 0
    return Image<float>(gx.width, gx.height, 0.0f);
  }
  bool has_background = false;
  Image<float> h = initial_guess(b, covered, &has_background);
  out.dct_ms = clock.lap_ms();
  if (!has_background) {
    out.converged = true;
    return h;
  }

  std::vector<Level> levels;
  levels.push_back(top_level(covered));
  const int stride = levels[0].stride;
  const auto at = [stride](int i, int j) { return size_t(j + 1) * size_t(stride) + size_t(i + 1); };
  std::vector<float> b_padded = zeros(levels[0].x.size()), x = zeros(levels[0].x.size());
  for (int j = 0; j < h.height; ++j)
    for (int i = 0; i < h.width; ++i) {
      b_padded[at(i, j)] = b(i, j);
      x[at(i, j)] = h(i, j);
    }
  const CgOutcome outcome = conjugate_gradients(&levels, b_padded, params, &x);
  for (int j = 0; j < h.height; ++j)
    for (int i = 0; i < h.width; ++i) h(i, j) = covered(i, j) ? x[at(i, j)] : 0.0f;
  out.iterations = outcome.iterations;
  out.residual = outcome.residual;
  out.converged = outcome.residual <= params.tolerance;
  out.solve_ms = clock.lap_ms();
  return h;
}

}  // namespace relievo
