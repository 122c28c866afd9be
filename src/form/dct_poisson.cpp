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
  std::vector<float> inverse_eigenvalue;  // w × h: 1 / (4wh · λ_kl), 0 for the constant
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
    // REDFT10 followed by REDFT01 multiplies by 2w · 2h; fold that into the eigenvalue division.
    const double pi = std::numbers::pi;
    plans.inverse_eigenvalue.resize(n);
    for (int l = 0; l < h; ++l)
      for (int k = 0; k < w; ++k) {
        const double eigenvalue = 4.0 - 2.0 * std::cos(pi * k / w) - 2.0 * std::cos(pi * l / h);
        plans.inverse_eigenvalue[size_t(l) * size_t(w) + size_t(k)] =
            k + l > 0 ? float(1.0 / (4.0 * double(w) * double(h) * eigenvalue)) : 0.0f;
      }
    plans.w = w;
    plans.h = h;
  }
  float* data = plans.data.get();
  std::copy(b.pixels.begin(), b.pixels.end(), data);
  fftwf_execute(plans.forward.get());
  for (size_t p = 0; p < n; ++p) data[p] *= plans.inverse_eigenvalue[p];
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
