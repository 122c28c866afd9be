#include "palette/color_space.h"

#include <algorithm>
#include <cmath>

namespace relievo {
namespace {

constexpr float kPi = 3.14159265358979f;
// D65 reference white (CIE 1931 2°), Y = 1.
constexpr glm::vec3 kWhite{0.95047f, 1.0f, 1.08883f};
constexpr float kEpsilon = 216.0f / 24389.0f;  // (6/29)³: where Lab's cube root meets its linear segment
constexpr float kKappa = 24389.0f / 27.0f;

float lab_f(float t) {
  return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0f) / 116.0f;
}
float lab_f_inverse(float f) {
  const float cube = f * f * f;
  return cube > kEpsilon ? cube : (116.0f * f - 16.0f) / kKappa;
}

float degrees(float radians) {
  return radians * 180.0f / kPi;
}
float radians(float degrees_value) {
  return degrees_value * kPi / 180.0f;
}

}  // namespace

Lab lab_from_linear(glm::vec3 c) {
  const glm::vec3 xyz{0.4124564f * c.r + 0.3575761f * c.g + 0.1804375f * c.b,
                      0.2126729f * c.r + 0.7151522f * c.g + 0.0721750f * c.b,
                      0.0193339f * c.r + 0.1191920f * c.g + 0.9503041f * c.b};
  const float fx = lab_f(xyz.x / kWhite.x), fy = lab_f(xyz.y / kWhite.y), fz = lab_f(xyz.z / kWhite.z);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

glm::vec3 linear_from_lab(Lab lab) {
  const float fy = (lab.x + 16.0f) / 116.0f;
  const float fx = fy + lab.y / 500.0f, fz = fy - lab.z / 200.0f;
  const glm::vec3 xyz{kWhite.x * lab_f_inverse(fx), kWhite.y * lab_f_inverse(fy),
                      kWhite.z * lab_f_inverse(fz)};
  return {3.2404542f * xyz.x - 1.5371385f * xyz.y - 0.4985314f * xyz.z,
          -0.9692660f * xyz.x + 1.8760108f * xyz.y + 0.0415560f * xyz.z,
          0.0556434f * xyz.x - 0.2040259f * xyz.y + 1.0572252f * xyz.z};
}

Lch lch_from_lab(Lab lab) {
  float hue = degrees(std::atan2(lab.z, lab.y));
  if (hue < 0.0f) hue += 360.0f;
  return {lab.x, std::hypot(lab.y, lab.z), hue};
}

Lab lab_from_lch(Lch lch) {
  const float h = radians(lch.z);
  return {lch.x, lch.y * std::cos(h), lch.y * std::sin(h)};
}

float delta_e76(Lab a, Lab b) {
  return glm::length(a - b);
}

float delta_e2000(Lab lab1, Lab lab2) {
  // Computed in double: the formula subtracts nearby angles and the test data of Sharma et al. are given
  // to four decimals.
  const double L1 = lab1.x, a1 = lab1.y, b1 = lab1.z, L2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
  const double pi = 3.14159265358979323846;
  const double c_mean = (std::hypot(a1, b1) + std::hypot(a2, b2)) / 2.0;
  const double c7 = std::pow(c_mean, 7.0);
  const double g = 0.5 * (1.0 - std::sqrt(c7 / (c7 + std::pow(25.0, 7.0))));
  const double a1p = (1.0 + g) * a1, a2p = (1.0 + g) * a2;
  const double c1p = std::hypot(a1p, b1), c2p = std::hypot(a2p, b2);
  const auto hue = [pi](double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;
    const double h = std::atan2(b, a) * 180.0 / pi;
    return h < 0.0 ? h + 360.0 : h;
  };
  const double h1p = hue(b1, a1p), h2p = hue(b2, a2p);
  const double dLp = L2 - L1, dCp = c2p - c1p;
  double dhp = 0.0;
  if (c1p * c2p != 0.0) {
    dhp = h2p - h1p;
    if (dhp > 180.0) dhp -= 360.0;
    if (dhp < -180.0) dhp += 360.0;
  }
  const double dHp = 2.0 * std::sqrt(c1p * c2p) * std::sin(dhp * pi / 360.0);
  const double Lp_mean = (L1 + L2) / 2.0, Cp_mean = (c1p + c2p) / 2.0;
  double hp_mean = h1p + h2p;
  if (c1p * c2p != 0.0) {
    if (std::abs(h1p - h2p) <= 180.0)
      hp_mean /= 2.0;
    else
      hp_mean = (hp_mean < 360.0) ? (hp_mean + 360.0) / 2.0 : (hp_mean - 360.0) / 2.0;
  }
  const double rad = pi / 180.0;
  const double t = 1.0 - 0.17 * std::cos((hp_mean - 30.0) * rad) + 0.24 * std::cos(2.0 * hp_mean * rad) +
                   0.32 * std::cos((3.0 * hp_mean + 6.0) * rad) -
                   0.20 * std::cos((4.0 * hp_mean - 63.0) * rad);
  const double d_theta = 30.0 * std::exp(-std::pow((hp_mean - 275.0) / 25.0, 2.0));
  const double cp7 = std::pow(Cp_mean, 7.0);
  const double rc = 2.0 * std::sqrt(cp7 / (cp7 + std::pow(25.0, 7.0)));
  const double l50 = (Lp_mean - 50.0) * (Lp_mean - 50.0);
  const double sl = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double sc = 1.0 + 0.045 * Cp_mean, sh = 1.0 + 0.015 * Cp_mean * t;
  const double rt = -std::sin(2.0 * d_theta * rad) * rc;
  const double l = dLp / sl, c = dCp / sc, h = dHp / sh;
  return float(std::sqrt(l * l + c * c + h * h + rt * c * h));
}

bool in_srgb_gamut(Lab lab, float tolerance) {
  const glm::vec3 c = linear_from_lab(lab);
  return glm::all(glm::greaterThanEqual(c, glm::vec3(-tolerance))) &&
         glm::all(glm::lessThanEqual(c, glm::vec3(1.0f + tolerance)));
}

Lab fit_to_srgb_gamut(Lab lab) {
  if (!std::isfinite(lab.x) || !std::isfinite(lab.y) || !std::isfinite(lab.z)) return Lab(0.0f);
  Lch lch = lch_from_lab(lab);
  lch.x = std::clamp(lch.x, 0.0f, 100.0f);
  if (in_srgb_gamut(lab_from_lch(lch))) return lab_from_lch(lch);
  float lo = 0.0f, hi = lch.y;  // chroma 0 (grey) is always in gamut
  for (int step = 0; step < 24; ++step) {
    const float mid = 0.5f * (lo + hi);
    if (in_srgb_gamut(lab_from_lch({lch.x, mid, lch.z})))
      lo = mid;
    else
      hi = mid;
  }
  return lab_from_lch({lch.x, lo, lch.z});
}

glm::vec3 linear_in_gamut(Lab lab) {
  return glm::clamp(linear_from_lab(fit_to_srgb_gamut(lab)), glm::vec3(0.0f), glm::vec3(1.0f));
}

}  // namespace relievo
