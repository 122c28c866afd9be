#include "form/form_balance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "../compose/stroke_domes.h"
#include "core/error.h"

namespace relievo {
namespace {

constexpr int kSize = 256;

// A w×w canvas covered but for a 16-pixel frame, with a base rising from 0 at the frame to a plateau.
struct Plate {
  Image<uint8_t> covered{kSize, kSize, 0};
  Image<float> base{kSize, kSize, 0.0f};
  Plate() {
    for (int y = 16; y < kSize - 16; ++y)
      for (int x = 16; x < kSize - 16; ++x) {
        covered(x, y) = 1;
        const int rim = std::min({x - 16, y - 16, kSize - 17 - x, kSize - 17 - y});
        base(x, y) = 0.1f * std::min(1.0f, float(rim) / 24.0f);
      }
  }
};

// A grid of domes over the covered square: tall ones left of the middle, low ones right of it.
std::vector<StrokeMesh> thick_left_thin_right() {
  std::vector<StrokeMesh> meshes;
  const float r = 0.02f;
  for (float y = 0.08f; y < 0.93f; y += 1.8f * r)
    for (float x = 0.08f; x < 0.93f; x += 1.8f * r)
      meshes.push_back(test::make_dome({x, y}, r, x < 0.5f ? 0.04f : 0.01f));
  return meshes;
}

// Mean base over a column band of the plateau.
float band_mean(const Image<float>& base, int x0, int x1) {
  double sum = 0.0;
  int n = 0;
  for (int y = 64; y < kSize - 64; ++y)
    for (int x = x0; x < x1; ++x, ++n) sum += base(x, y);
  return float(sum / n);
}

TEST(FormBalance, LowersTheBaseUnderThickPaintAndRaisesItUnderThin) {
  Plate plate;
  const std::vector<StrokeMesh> meshes = thick_left_thin_right();
  FormBalanceParams params;
  params.depth = 0.1f;
  const FormBalanceReport report = balance_form(meshes, plate.covered, params, &plate.base);
  // A dome of height H and radius R holds (2/3)πR²H; spread over its (1.8R)² cell that is ≈ 0.65 H.
  EXPECT_NEAR(report.max_thickness, 0.65f * 0.04f, 0.35f * 0.65f * 0.04f);
  EXPECT_LT(report.min_thickness, 1.35f * 0.65f * 0.01f);  // the thin half, or the bare band by the rim
  EXPECT_GT(report.mean_thickness, report.min_thickness);
  EXPECT_LT(report.mean_thickness, report.max_thickness);
  const float left = band_mean(plate.base, 48, 100), right = band_mean(plate.base, 156, 208);
  EXPECT_LT(left, right);
  // Base + paint: the two halves stand level again (the paint differs by ≈ 0.65 · 0.03 ≈ 0.02).
  const float paint_left = 0.65f * 0.04f, paint_right = 0.65f * 0.01f;
  EXPECT_NEAR(left + paint_left, right + paint_right, 0.25f * (paint_left - paint_right));
  EXPECT_NEAR(*std::max_element(plate.base.pixels.begin(), plate.base.pixels.end()), 0.1f, 1e-5f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      EXPECT_GE(plate.base(x, y), 0.0f);
      if (!plate.covered(x, y)) {
        EXPECT_EQ(plate.base(x, y), 0.0f);
      }
    }
  // The rim stays at the background's level.
  EXPECT_LT(plate.base(16, kSize / 2), 0.01f);
}

TEST(FormBalance, EvenPaintAndZeroAmountLeaveTheBaseAsItWas) {
  Plate plate;
  const Image<float> before = plate.base;
  std::vector<StrokeMesh> even;
  for (float y = 0.08f; y < 0.93f; y += 0.036f)
    for (float x = 0.08f; x < 0.93f; x += 0.036f) even.push_back(test::make_dome({x, y}, 0.02f, 0.02f));
  FormBalanceParams params;
  params.amount = 0.0f;
  balance_form(thick_left_thin_right(), plate.covered, params, &plate.base);
  EXPECT_EQ(plate.base.pixels, before.pixels);
  params.amount = 1.0f;
  balance_form(even, plate.covered, params, &plate.base);
  const float left = band_mean(plate.base, 64, 100), right = band_mean(plate.base, 156, 192);
  EXPECT_NEAR(left, band_mean(before, 64, 100), 0.002f);
  EXPECT_NEAR(right, band_mean(before, 156, 192), 0.002f);
  balance_form({}, plate.covered, params, &plate.base);  // no paint: nothing to even out
}

TEST(FormBalance, RefusesBadInput) {
  Plate plate;
  FormBalanceParams params;
  Image<uint8_t> small(8, 8, 1);
  EXPECT_THROW(balance_form({}, small, params, &plate.base), InputError);
  params.amount = 1.5f;
  EXPECT_THROW(balance_form({}, plate.covered, params, &plate.base), InputError);
  params = {};
  params.radius = 0.0f;
  EXPECT_THROW(balance_form({}, plate.covered, params, &plate.base), InputError);
  params = {};
  params.coarsening = 0;
  EXPECT_THROW(balance_form({}, plate.covered, params, &plate.base), InputError);
  EXPECT_THROW(balance_form({}, plate.covered, {}, nullptr), InputError);
}

}  // namespace
}  // namespace relievo
