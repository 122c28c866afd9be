#include "form/poisson_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "form/dct_poisson.h"
#include "form/form_shapes.h"

namespace relievo {
namespace {

// Forward differences of f on every edge of the grid.
void forward_differences(const Image<float>& f, Image<float>* gx, Image<float>* gy) {
  gx->reset(f.width, f.height, 0.0f);
  gy->reset(f.width, f.height, 0.0f);
  for (int j = 0; j < f.height; ++j)
    for (int i = 0; i < f.width; ++i) {
      if (i + 1 < f.width) (*gx)(i, j) = f(i + 1, j) - f(i, j);
      if (j + 1 < f.height) (*gy)(i, j) = f(i, j + 1) - f(i, j);
    }
}

// A smooth bump that is exactly 0 on the covered pixels next to the background, so its gradient field is
// integrable with h = 0 there: the solver must give it back.
struct Bump {
  Image<float> f;
  Image<uint8_t> covered;
};

// An annulus (a disc with a hole) of outer radius r_out and inner radius r_in, centred on a w×w grid,
// carrying sin²(π (ρ − r_in − 2) / (r_out − r_in − 4)) between its rims.
Bump annulus_bump(int w, float r_in, float r_out) {
  Bump bump{Image<float>(w, w, 0.0f), Image<uint8_t>(w, w, 0)};
  const float c = 0.5f * float(w), pi = 3.14159265f;
  for (int j = 0; j < w; ++j)
    for (int i = 0; i < w; ++i) {
      const float rho = test::pixel_distance(i, j, c, c);
      if (rho <= r_in || rho >= r_out) continue;
      bump.covered(i, j) = 1;
      const float t = (rho - r_in - 2.0f) / (r_out - r_in - 4.0f);
      if (t > 0.0f && t < 1.0f) bump.f(i, j) = 10.0f * std::pow(std::sin(pi * t), 2.0f);
    }
  return bump;
}

TEST(IntegrateGradients, RecoversAnIntegrableFieldOnAnAnnulus) {
  const Bump bump = annulus_bump(160, 20.0f, 70.0f);
  Image<float> gx, gy;
  forward_differences(bump.f, &gx, &gy);
  PoissonParams params;
  params.tolerance = 1e-6f;
  PoissonReport report;
  const Image<float> h = integrate_gradients(gx, gy, bump.covered, params, &report);
  EXPECT_TRUE(report.converged);
  EXPECT_LE(report.residual, 1e-6);
  EXPECT_LE(report.iterations, 20);
  float error = 0.0f;
  for (size_t p = 0; p < h.pixels.size(); ++p) {
    if (!bump.covered.pixels[p]) {
      EXPECT_EQ(h.pixels[p], 0.0f);
    }
    error = std::max(error, std::abs(h.pixels[p] - bump.f.pixels[p]));
  }
  EXPECT_LT(error, 1e-3f * 10.0f);
}

TEST(IntegrateGradients, ConvergesFastOnAnIrregularMask) {
  // A gradient field that is not integrable (a constant slope on an L shape with Dirichlet rims): the
  // least-squares solve must still reach a small residual in few multigrid-preconditioned iterations.
  const int w = 200;
  Image<uint8_t> covered(w, w, 0);
  for (int j = 10; j < 190; ++j)
    for (int i = 10; i < 190; ++i) covered(i, j) = (i < 90 || j > 110) ? 1 : 0;
  Image<float> gx(w, w, 1.0f), gy(w, w, 0.5f);
  PoissonParams params;
  params.tolerance = 1e-5f;
  PoissonReport report;
  const Image<float> h = integrate_gradients(gx, gy, covered, params, &report);
  EXPECT_TRUE(report.converged) << report.residual;
  EXPECT_LE(report.iterations, 15);
  for (size_t p = 0; p < h.pixels.size(); ++p) {
    if (!covered.pixels[p]) {
      EXPECT_EQ(h.pixels[p], 0.0f);
    }
  }
  // The slope rises to the right and down, away from the rims at 0 on the left and top.
  EXPECT_GT(h(150, 150), h(30, 150));
  EXPECT_GT(h(50, 100), h(50, 30));
}

TEST(IntegrateGradients, FullyCoveredGridIsThePureNeumannSolution) {
  // Without background the least-squares integral of a ramp's gradient is the ramp, up to a constant:
  // the minimum is put at 0.
  Image<float> ramp(32, 24, 0.0f);
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 32; ++i) ramp(i, j) = 0.5f * float(i) + 0.25f * float(j);
  Image<float> gx, gy;
  forward_differences(ramp, &gx, &gy);
  PoissonReport report;
  const Image<float> h = integrate_gradients(gx, gy, Image<uint8_t>(32, 24, 1), {}, &report);
  EXPECT_TRUE(report.converged);
  for (size_t p = 0; p < h.pixels.size(); ++p) EXPECT_NEAR(h.pixels[p], ramp.pixels[p], 1e-3f);
}

TEST(IntegrateGradients, RejectsMismatchedSizes) {
  EXPECT_THROW(integrate_gradients(Image<float>(8, 8), Image<float>(8, 7), Image<uint8_t>(8, 8)), InputError);
  EXPECT_THROW(integrate_gradients(Image<float>(), Image<float>(), Image<uint8_t>()), InputError);
}

TEST(SolveNeumannDct, InvertsTheNeumannLaplacian) {
  // b = A u for a known zero-mean u; the DCT solve must return u.
  const int w = 24, h = 17;
  Image<float> u(w, h);
  double mean = 0.0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      u(i, j) = std::sin(0.3f * float(i)) + std::cos(0.5f * float(j)) * float(i) / float(w);
      mean += u(i, j);
    }
  for (float& v : u.pixels) v -= float(mean / double(w * h));
  Image<float> b(w, h, 0.0f);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (u.contains(i + di, j + dj)) b(i, j) += u(i, j) - u(i + di, j + dj);
  const Image<float> solved = solve_neumann_dct(b);
  for (size_t p = 0; p < u.pixels.size(); ++p) EXPECT_NEAR(solved.pixels[p], u.pixels[p], 1e-4f);
}

}  // namespace
}  // namespace relievo
