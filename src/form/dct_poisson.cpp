#include "form/dct_poisson.h"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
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
using FftwBuffer = std::unique_ptr<float, FftwFree>;
using FftwPlan = std::unique_ptr<fftwf_plan_s, PlanDestroy>;

// FFTW's planner is not thread-safe; executing a plan is.
FftwPlan plan_r2r(int w, int h, float* data, fftwf_r2r_kind kind) {
  static std::mutex planner;
  const std::lock_guard<std::mutex> lock(planner);
  FftwPlan plan(fftwf_plan_r2r_2d(h, w, data, data, kind, kind, FFTW_ESTIMATE));
  if (!plan) throw Error("form: FFTW could not plan a " + std::to_string(w) + "x" + std::to_string(h) + " DCT");
  return plan;
}

}  // namespace

Image<float> solve_neumann_dct(const Image<float>& b) {
  const int w = b.width, h = b.height;
  const size_t n = b.pixels.size();
  FftwBuffer data(fftwf_alloc_real(n));
  if (!data) throw Error("form: FFTW could not allocate a " + std::to_string(w) + "x" + std::to_string(h) + " buffer");
  advise_huge_pages(data.get(), n * sizeof(float));
  const FftwPlan forward = plan_r2r(w, h, data.get(), FFTW_REDFT10);
  const FftwPlan inverse = plan_r2r(w, h, data.get(), FFTW_REDFT01);

  std::copy(b.pixels.begin(), b.pixels.end(), data.get());
  fftwf_execute(forward.get());
  // REDFT10 followed by REDFT01 multiplies by 2W · 2H; fold that into the eigenvalue division.
  const double pi = std::numbers::pi;
  std::vector<float> column_term(static_cast<size_t>(w)), row_term(static_cast<size_t>(h));
  for (int k = 0; k < w; ++k) column_term[size_t(k)] = float(2.0 - 2.0 * std::cos(pi * k / w));
  for (int l = 0; l < h; ++l) row_term[size_t(l)] = float(2.0 - 2.0 * std::cos(pi * l / h));
  const float normalisation = 1.0f / float(4.0 * double(w) * double(h));
  float* spectrum = data.get();
  for (int l = 0; l < h; ++l) {
    float* row = spectrum + size_t(l) * size_t(w);
    for (int k = 0; k < w; ++k) {
      const float eigenvalue = column_term[size_t(k)] + row_term[size_t(l)];
      row[k] = eigenvalue > 0.0f ? row[k] * normalisation / eigenvalue : 0.0f;
    }
  }
  fftwf_execute(inverse.get());

  Image<float> u(w, h);
  std::copy(data.get(), data.get() + n, u.pixels.begin());
  return u;
}

}  // namespace relievo
