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
// half the Galerkin operator of the piecewise-constant transfers used here (R A P = ½ · 5-point), so the
// coarse correction is doubled, which makes up for the weakness of constant interpolation.
constexpr float kCoarseScale = 0.25f;
// Levels stop coarsening below this many cells on the shorter side.
constexpr int kCoarsestSide = 4;
// Symmetric red-black sweeps on the coarsest level (a few dozen cells at most).
constexpr int kCoarsestSweeps = 16;
// Enough levels for any grid side below 2³¹.
constexpr size_t kMaxLevels = 32;
// Red-black sweeps before and after the coarse correction.
constexpr int kSmoothingSweeps = 2;
// The DCT initial guess is solved on a grid this many times coarser per side when the model leaves some
// background (the conjugate gradients then remove the fine error the coarse guess lacks, which the
// multigrid smoother does in few iterations), and on the pixel grid when it covers everything (the DCT
// solution is then the answer). 4 would leave more for the conjugate gradients than it saves.
constexpr int kGuessCoarsening = 2;
// Grids with a shorter side below this get their guess on the pixel grid.
constexpr int kCoarseGuessMinSide = 64;

// Makes *v n zeros, keeping its storage when large enough; new storage is advised as huge pages (every
// buffer here is written all over at once, and first-touch page faults would cost more than the solve).
template <class T>
void assign_zeros(std::vector<T>* v, size_t n) {
  if (v->capacity() < n) {
    v->clear();
    v->shrink_to_fit();
    v->reserve(n);
    advise_huge_pages(v->data(), n * sizeof(T));
  }
  v->assign(n, T(0));
}

// One multigrid level: a grid with a one-cell frame of zeros around it (stride w + 2), so every cell has
// four neighbours in memory. Operator: scale · (degree_p x_p − Σ_{q ~ p} x_q) on active cells; inactive
// cells are Dirichlet zero, the frame is absent (degree counts only neighbours inside the grid). Loops
// run over the rows and columns [i0, i1) × [j0, j1) that hold active cells.
struct Level {
  int w = 0, h = 0, stride = 0;
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  float scale = 1.0f;
  std::vector<uint8_t> degree;  // in-grid neighbours of active cells (1 to 4), 0 elsewhere
  std::vector<float> x, rhs;
  size_t at(int i, int j) const { return size_t(j + 1) * size_t(stride) + size_t(i + 1); }
  bool active(size_t p) const { return degree[p] != 0; }
};

// The levels in use are levels[0, count); the vector keeps kMaxLevels slots so references stay valid and
// the storage of every level is reused by the next solve.
struct Hierarchy {
  std::vector<Level> levels = std::vector<Level>(kMaxLevels);
  size_t count = 0;
};

// Makes *level an all-inactive w × h level, reusing its storage.
void reset_level(int w, int h, float scale, Level* level) {
  level->w = w;
  level->h = h;
  level->stride = w + 2;
  level->scale = scale;
  level->i0 = w;
  level->j0 = h;
  level->i1 = level->j1 = 0;
  const size_t n = size_t(w + 2) * size_t(h + 2);
  assign_zeros(&level->degree, n);
  assign_zeros(&level->x, n);
  assign_zeros(&level->rhs, n);
}

void set_active(Level* level, int i, int j) {
  const int degree = (i > 0) + (i + 1 < level->w) + (j > 0) + (j + 1 < level->h);
  const size_t p = level->at(i, j);
  level->degree[p] = uint8_t(degree);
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

// The hierarchy: level 0 is the covered mask (top_level); a coarse cell is active when every pixel of its 2×2
// block inside the grid is active, so a coarse level keeps an inactive cell wherever the fine one has one and
// every coarse operator stays definite.
void set_top_level(const Image<uint8_t>& covered, Hierarchy* hierarchy) {
  Level& level = hierarchy->levels[0];
  reset_level(covered.width, covered.height, 1.0f, &level);
  for (int j = 0; j < covered.height; ++j)
    for (int i = 0; i < covered.width; ++i)
      if (covered(i, j)) set_active(&level, i, j);
  hierarchy->count = 1;
}

void add_coarse_levels(Hierarchy* hierarchy) {
  std::vector<Level>& levels = hierarchy->levels;
  size_t& count = hierarchy->count;
  while (count < kMaxLevels && std::min(levels[count - 1].w, levels[count - 1].h) >= 2 * kCoarsestSide) {
    const Level& fine = levels[count - 1];
    Level& coarse = levels[count];
    reset_level((fine.w + 1) / 2, (fine.h + 1) / 2, fine.scale * kCoarseScale, &coarse);
    for (int j = fine.j0 / 2; j < (fine.j1 + 1) / 2; ++j)
      for (int i = fine.i0 / 2; i < (fine.i1 + 1) / 2; ++i)
        if (block_active(fine, i, j)) set_active(&coarse, i, j);
    if (coarse.i1 == 0) break;  // nothing is active any more
    ++count;
  }
}

// Gauss-Seidel on the cells of one colour ((i + j) % 2 == colour); inactive cells stay 0.
void sweep(Level* level, int colour) {
  const float inv_scale = 1.0f / level->scale;
  const size_t s = size_t(level->stride);
  float* x = level->x.data();
  const float* rhs = level->rhs.data();
  const uint8_t* degree = level->degree.data();
  // 1 / degree; an inactive cell (degree 0) stays 0.
  constexpr float kInverse[5] = {0.0f, 1.0f, 0.5f, 1.0f / 3.0f, 0.25f};
  for (int j = level->j0; j < level->j1; ++j) {
    const size_t end = level->at(level->i1, j);
    for (size_t p = level->at(level->i0 + ((level->i0 + j + colour) & 1), j); p < end; p += 2)
      x[p] = kInverse[degree[p]] * (rhs[p] * inv_scale + x[p - 1] + x[p + 1] + x[p - s] + x[p + s]);
  }
}

// (scale · A x)_p at an active cell p.
inline float apply_at(const Level& level, const float* x, size_t p) {
  const size_t s = size_t(level.stride);
  return level.scale * (float(level.degree[p]) * x[p] - (x[p - 1] + x[p + 1] + x[p - s] + x[p + s]));
}

// (scale · A x)_p on active cells, 0 on inactive ones.
inline float apply_masked(const Level& level, const float* x, size_t p) {
  return level.degree[p] != 0 ? apply_at(level, x, p) : 0.0f;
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
    const uint8_t* degree = fine->degree.data() + fine->at(0, j);
    for (int i = fine->i0; i < fine->i1; ++i) x[i] += degree[i] != 0 ? from[i / 2] : 0.0f;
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
void v_cycle(Hierarchy* hierarchy, size_t l) {
  Level& level = hierarchy->levels[l];
  std::fill(level.x.begin(), level.x.end(), 0.0f);
  if (l + 1 == hierarchy->count) {
    for (int k = 0; k < kCoarsestSweeps; ++k) smooth(&level, true);
    for (int k = 0; k < kCoarsestSweeps; ++k) smooth(&level, false);
    return;
  }
  smooth(&level, true);
  Level& coarse = hierarchy->levels[l + 1];
  restrict_residual(level, &coarse);
  v_cycle(hierarchy, l + 1);
  prolong_correction(coarse, &level);
  smooth(&level, false);
}

double dot(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (size_t p = 0; p < a.size(); ++p) sum += double(a[p]) * double(b[p]);
  return sum;
}

// b = Σ_{q ~ p} g_{q→p} on covered pixels (edges to uncovered pixels carry no gradient), 0 elsewhere.
// Returns whether any value is non-zero.
bool right_hand_side(const Image<float>& gx, const Image<float>& gy, const Image<uint8_t>& covered,
                     Image<float>* b) {
  const int w = gx.width, h = gx.height;
  b->reset(w, h, 0.0f);
  bool any = false;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (!covered(i, j)) continue;
      float sum = 0.0f;
      if (i > 0 && covered(i - 1, j)) sum += gx(i - 1, j);
      if (i + 1 < w && covered(i + 1, j)) sum -= gx(i, j);
      if (j > 0 && covered(i, j - 1)) sum += gy(i, j - 1);
      if (j + 1 < h && covered(i, j + 1)) sum -= gy(i, j);
      (*b)(i, j) = sum;
      any = any || sum != 0.0f;
    }
  }
  return any;
}

// Shifts the DCT solution u so the ring of background pixels around the model averages 0, and zeroes it
// off the model. When no pixel is uncovered (returns false) the shift puts the minimum at 0 instead, and
// the result is final.
bool shift_to_background(const Image<uint8_t>& covered, Image<float>* u) {
  const int w = u->width, h = u->height;
  double ring_sum = 0.0;
  size_t ring_count = 0;
  bool has_background = false;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (covered(i, j)) continue;
      has_background = true;
      const bool ring = (i > 0 && covered(i - 1, j)) || (i + 1 < w && covered(i + 1, j)) ||
                        (j > 0 && covered(i, j - 1)) || (j + 1 < h && covered(i, j + 1));
      if (!ring) continue;
      ring_sum += (*u)(i, j);
      ++ring_count;
    }
  const float shift = has_background ? (ring_count > 0 ? float(ring_sum / double(ring_count)) : 0.0f)
                                     : *std::min_element(u->pixels.begin(), u->pixels.end());
  for (size_t p = 0; p < u->pixels.size(); ++p)
    u->pixels[p] = covered.pixels[p] ? u->pixels[p] - shift : 0.0f;
  return has_background;
}

// b summed over the f × f blocks of the grid: the right-hand side of the same Poisson problem on the grid
// f times coarser (its 5-point operator is f² times the fine one on smooth functions).
void coarsen_rhs(const Image<float>& b, int f, Image<float>* coarse) {
  coarse->reset((b.width + f - 1) / f, (b.height + f - 1) / f, 0.0f);
  for (int j = 0; j < b.height; ++j) {
    const float* row = &b.pixels[b.index(0, j)];
    float* to = &coarse->pixels[coarse->index(0, j / f)];
    for (int i = 0; i < b.width; ++i) to[i / f] += row[i];
  }
}

// Bilinear interpolation of the cell-centred coarse solution at the pixel centres (pixel i sits at coarse
// position (i + ½) / f − ½), clamped at the border.
void interpolate_guess(const Image<float>& coarse, int f, Image<float>* u) {
  const auto taps = [f](int n, int coarse_n, std::vector<int>* lo, std::vector<float>* weight) {
    lo->resize(size_t(n));
    weight->resize(size_t(n));
    for (int i = 0; i < n; ++i) {
      const float x = std::clamp((float(i) + 0.5f) / float(f) - 0.5f, 0.0f, float(coarse_n - 1));
      const int x0 = std::min(int(x), std::max(coarse_n - 2, 0));
      (*lo)[size_t(i)] = x0;
      (*weight)[size_t(i)] = x - float(x0);
    }
  };
  std::vector<int> x0, y0;
  std::vector<float> wx, wy;
  taps(u->width, coarse.width, &x0, &wx);
  taps(u->height, coarse.height, &y0, &wy);
  const int step_x = coarse.width > 1 ? 1 : 0;
  const size_t step_y = coarse.height > 1 ? size_t(coarse.width) : 0;
  for (int j = 0; j < u->height; ++j) {
    const float* top = &coarse.pixels[coarse.index(0, y0[size_t(j)])];
    const float* bottom = top + step_y;
    const float v = wy[size_t(j)];
    float* out = &u->pixels[u->index(0, j)];
    for (int i = 0; i < u->width; ++i) {
      const int k = x0[size_t(i)];
      const float a = top[k] + (top[k + step_x] - top[k]) * wx[size_t(i)];
      const float c = bottom[k] + (bottom[k + step_x] - bottom[k]) * wx[size_t(i)];
      out[i] = a + (c - a) * v;
    }
  }
}

struct CgOutcome {
  int iterations = 0;
  double residual = 0.0;
};

}  // namespace

// Everything a solve allocates, kept for the next one.
struct PoissonSolver::Workspace {
  NeumannDctSolver dct;
  Image<float> b, coarse_b, coarse_u;
  Hierarchy hierarchy;
  std::vector<float> x, p, q;  // padded like level 0: solution, search direction, A p
};

PoissonSolver::PoissonSolver() : workspace_(std::make_unique<Workspace>()) {}
PoissonSolver::~PoissonSolver() = default;
PoissonSolver::PoissonSolver(PoissonSolver&&) noexcept = default;
PoissonSolver& PoissonSolver::operator=(PoissonSolver&&) noexcept = default;

namespace {

// Multigrid-preconditioned conjugate gradients on level 0 of the hierarchy, from x (in/out, padded). The
// residual lives in level 0's rhs and the preconditioned residual in its x, where the V-cycle reads and
// writes them; p and q are scratch.
CgOutcome conjugate_gradients(Hierarchy* hierarchy, const Image<float>& b, const PoissonParams& params,
                              std::vector<float>* x, std::vector<float>* p_buffer,
                              std::vector<float>* q_buffer) {
  Level& top = hierarchy->levels[0];
  std::vector<float>& r = top.rhs;
  const std::vector<float>& z = top.x;
  double bb = 0.0, rr = 0.0;
  for (int j = top.j0; j < top.j1; ++j)
    for (int i = top.i0; i < top.i1; ++i) {
      const size_t k = top.at(i, j);
      if (!top.active(k)) continue;
      r[k] = b(i, j) - apply_at(top, x->data(), k);
      bb += double(b(i, j)) * double(b(i, j));
      rr += double(r[k]) * double(r[k]);
    }
  const double b_norm = std::sqrt(bb);
  CgOutcome outcome;
  outcome.residual = std::sqrt(rr) / b_norm;
  if (outcome.residual <= params.tolerance) return outcome;  // the initial guess is good enough
  add_coarse_levels(hierarchy);
  const size_t n = r.size();
  std::vector<float>& p = *p_buffer;
  std::vector<float>& q = *q_buffer;
  assign_zeros(&q, n);
  v_cycle(hierarchy, 0);
  p.assign(z.begin(), z.end());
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
    rr = 0.0;
    for (size_t k = 0; k < n; ++k) {
      (*x)[k] += alpha * p[k];
      r[k] -= alpha * q[k];
      rr += double(r[k]) * double(r[k]);
    }
    ++outcome.iterations;
    outcome.residual = std::sqrt(rr) / b_norm;
    if (outcome.residual <= params.tolerance) break;
    v_cycle(hierarchy, 0);
    const double rz_next = dot(r, z);
    const float beta = float(rz_next / rz);
    rz = rz_next;
    for (size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  return outcome;
}

}  // namespace

void PoissonSolver::integrate(const Image<float>& gx, const Image<float>& gy, const Image<uint8_t>& covered,
                              const PoissonParams& params, Image<float>* height, PoissonReport* report) {
  if (gx.empty() || gx.width != gy.width || gx.height != gy.height || gx.width != covered.width ||
      gx.height != covered.height)
    throw InputError("form: gradient and coverage images must have one non-zero size, got " +
                     std::to_string(gx.width) + "x" + std::to_string(gx.height) + ", " +
                     std::to_string(gy.width) + "x" + std::to_string(gy.height) + " and " +
                     std::to_string(covered.width) + "x" + std::to_string(covered.height));
  PoissonReport local;
  PoissonReport& out = report ? *report : local;
  out = PoissonReport{};
  Workspace& ws = *workspace_;
  Image<float>& h = *height;
  Stopwatch clock;
  if (!right_hand_side(gx, gy, covered, &ws.b)) {
    h.reset(gx.width, gx.height, 0.0f);  // a flat field integrates to 0
    out.converged = true;
    return;
  }
  const bool any_background = std::find(covered.pixels.begin(), covered.pixels.end(), 0) != covered.pixels.end();
  if (any_background && std::min(gx.width, gx.height) >= kCoarseGuessMinSide) {
    coarsen_rhs(ws.b, kGuessCoarsening, &ws.coarse_b);
    ws.dct.solve(ws.coarse_b, &ws.coarse_u);
    h.reset(gx.width, gx.height, 0.0f);
    interpolate_guess(ws.coarse_u, kGuessCoarsening, &h);
  } else {
    ws.dct.solve(ws.b, &h);
  }
  const bool has_background = shift_to_background(covered, &h);
  out.dct_ms = clock.lap_ms();
  if (!has_background) {
    out.converged = true;
    return;
  }

  set_top_level(covered, &ws.hierarchy);
  const Level& top = ws.hierarchy.levels[0];
  assign_zeros(&ws.x, top.x.size());
  for (int j = 0; j < h.height; ++j) std::copy_n(&h(0, j), h.width, &ws.x[top.at(0, j)]);
  const CgOutcome outcome = conjugate_gradients(&ws.hierarchy, ws.b, params, &ws.x, &ws.p, &ws.q);
  for (int j = 0; j < h.height; ++j)
    for (int i = 0; i < h.width; ++i) h(i, j) = covered(i, j) ? ws.x[top.at(i, j)] : 0.0f;
  out.iterations = outcome.iterations;
  out.residual = outcome.residual;
  out.converged = outcome.residual <= params.tolerance;
  out.solve_ms = clock.lap_ms();
}

Image<float> integrate_gradients(const Image<float>& gx, const Image<float>& gy,
                                 const Image<uint8_t>& covered, const PoissonParams& params,
                                 PoissonReport* report) {
  Image<float> height;
  PoissonSolver().integrate(gx, gy, covered, params, &height, report);
  return height;
}

}  // namespace relievo
