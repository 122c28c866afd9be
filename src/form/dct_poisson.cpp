#include "form/dct_poisson.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory.h"

namespace relievo {
namespace {

struct FftwFree {
  void operator()(float* p) const { fftwf_free(p); }
};
struct PlanDestroy {
  void operator()(fftwf_plan_s* p) const { fftwf_destroy_plan(p); }
};
using FftwPlan = std::unique_ptr<fftwf_plan_s, PlanDestroy>;

// FFTW's planner is not thread-safe; executing a plan is.
FftwPlan plan_r2r(int w, int h, float* data, fftwf_r2r_kind kind) {
  static std::mutex planner;
  const std::lock_guard<std::mutex> lock(planner);
  FftwPlan plan(fftwf_plan_r2r_2d(h, w, data, data, kind, kind, FFTW_ESTIMATE));
  if (!plan)
    throw Error("form: FFTW could not plan a " + std::to_string(w) + "x" + std::to_string(h) + " DCT");
  return plan;
}

}  // namespace

struct NeumannDctSolver::Plans {
  int w = 0, h = 0;
  std::unique_ptr<float, FftwFree> data;
  FftwPlan forward, inverse;              // DCT-II and DCT-III in place on data
  // λ_kl = eigenvalue_x[k] + eigenvalue_y[l], each 2 − 2 cos(π k / n), times 4wh (the transforms' gain).
  std::vector<float> eigenvalue_x, eigenvalue_y;
};

NeumannDctSolver::NeumannDctSolver() : plans_(std::make_unique<Plans>()) {}
NeumannDctSolver::~NeumannDctSolver() = default;
NeumannDctSolver::NeumannDctSolver(NeumannDctSolver&&) noexcept = default;
NeumannDctSolver& NeumannDctSolver::operator=(NeumannDctSolver&&) noexcept = default;

void NeumannDctSolver::solve(const Image<float>& b, Image<float>* u) {
  const int w = b.width, h = b.height;
  const size_t n = b.pixels.size();
  Plans& plans = *plans_;
  if (plans.w != w || plans.h != h) {
    plans = Plans{};
    plans.data.reset(fftwf_alloc_real(n));
    if (!plans.data)
      throw Error("form: FFTW could not allocate a " + std::to_string(w) + "x" + std::to_string(h) +
                  " buffer");
    advise_huge_pages(plans.data.get(), n * sizeof(float));
    plans.forward = plan_r2r(w, h, plans.data.get(), FFTW_REDFT10);
    plans.inverse = plan_r2r(w, h, plans.data.get(), FFTW_REDFT01);
    // REDFT10 followed by REDFT01 multiplies by 2w · 2h; fold that into the eigenvalues.
    const double pi = std::numbers::pi, gain = 4.0 * double(w) * double(h);
    const auto eigenvalues = [&](int count, std::vector<float>* out) {
      out->resize(size_t(count));
      for (int k = 0; k < count; ++k) (*out)[size_t(k)] = float(gain * (2.0 - 2.0 * std::cos(pi * k / count)));
    };
    eigenvalues(w, &plans.eigenvalue_x);
    eigenvalues(h, &plans.eigenvalue_y);
    plans.w = w;
    plans.h = h;
  }
  float* data = plans.data.get();
  std::copy(b.pixels.begin(), b.pixels.end(), data);
  fftwf_execute(plans.forward.get());
  for (int l = 0; l < h; ++l) {
    float* row = data + size_t(l) * size_t(w);
    const float ey = plans.eigenvalue_y[size_t(l)];
    const float* ex = plans.eigenvalue_x.data();
    for (int k = l == 0 ? 1 : 0; k < w; ++k) row[k] /= ex[k] + ey;
  }
  data[0] = 0.0f;  // the constant part (λ = 0): u has mean 0
  fftwf_execute(plans.inverse.get());
  u->reset(w, h, 0.0f);
  std::copy(data, data + n, u->pixels.begin());
}

Image<float> solve_neumann_dct(const Image<float>& b) {
  Image<float> u;
  NeumannDctSolver().solve(b, &u);
  return u;
}

}  // namespace relievo
