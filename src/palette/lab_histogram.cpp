#include "palette/lab_histogram.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/srgb.h"

namespace relievo {
namespace {

// Lab's f(t) over t in [0, 1] as a table with linear interpolation: a cube root per channel per pixel
// would dominate the histogram of a large image set. Between the table's nodes the error stays below
// 1e-5 in f (1e-3 in L*), far under a just-noticeable difference.
constexpr int kCurveNodes = 4096;

struct LabTables {
  std::array<float, 256> decode{};             ///< linear value of each 8-bit sRGB code
  std::array<float, kCurveNodes + 2> curve{};  ///< f(k / kCurveNodes), one spare node for t = 1
  float to_xyz[3][3]{};                        ///< linear sRGB → XYZ / white (D65), row by row
};

const LabTables& tables() {
  static const LabTables t = [] {
    LabTables built;
    for (int k = 0; k < 256; ++k) built.decode[size_t(k)] = srgb_decode(float(k) / 255.0f);
    constexpr float epsilon = 216.0f / 24389.0f, kappa = 24389.0f / 27.0f;
    for (int k = 0; k <= kCurveNodes + 1; ++k) {
      const float x = float(k) / float(kCurveNodes);
      built.curve[size_t(k)] = x > epsilon ? std::cbrt(x) : (kappa * x + 16.0f) / 116.0f;
    }
    // The rows of the sRGB → XYZ matrix divided by the D65 white's components.
    const float matrix[3][3] = {{0.4124564f, 0.3575761f, 0.1804375f},
                                {0.2126729f, 0.7151522f, 0.0721750f},
                                {0.0193339f, 0.1191920f, 0.9503041f}};
    const float white[3] = {0.95047f, 1.0f, 1.08883f};
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) built.to_xyz[row][col] = matrix[row][col] / white[row];
    return built;
  }();
  return t;
}

float curve(const LabTables& t, float x) {
  const float position = std::clamp(x, 0.0f, 1.0f) * float(kCurveNodes);
  const int node = std::min(int(position), kCurveNodes);
  const float fraction = position - float(node);
  return t.curve[size_t(node)] + fraction * (t.curve[size_t(node) + 1] - t.curve[size_t(node)]);
}

Lab fast_lab(const LabTables& t, Rgba8 p) {
  const float r = t.decode[p.r], g = t.decode[p.g], b = t.decode[p.b];
  const auto row = [&](int k) { return t.to_xyz[k][0] * r + t.to_xyz[k][1] * g + t.to_xyz[k][2] * b; };
  const float fx = curve(t, row(0)), fy = curve(t, row(1)), fz = curve(t, row(2));
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

int bin_of(float value, float lo, float hi, int bins) {
  return std::clamp(int((value - lo) / (hi - lo) * float(bins)), 0, bins - 1);
}

}  // namespace

LabHistogram::LabHistogram(const LabHistogramParams& params)
    : bins_(params.bins), min_alpha_(params.min_alpha) {
  if (bins_ < 2 || bins_ > 256)
    throw InputError("histogram bins " + std::to_string(bins_) + " are outside [2, 256]");
  const size_t cells = size_t(bins_) * size_t(bins_) * size_t(bins_);
  counts_.assign(cells, 0);
  sums_.assign(cells, glm::dvec3(0.0));
}

void LabHistogram::add(const Image<Rgba8>& image) {
  const LabTables& t = tables();
  // Paintings and textures repeat a colour over runs of pixels: the previous pixel's conversion is reused.
  Rgb8 previous(0);
  Lab lab = fast_lab(t, Rgba8(previous, 255));
  size_t cell = 0;
  bool have_cell = false;
  for (const Rgba8& p : image.pixels) {
    if (p.a < min_alpha_) continue;
    if (!have_cell || Rgb8(p) != previous) {
      previous = Rgb8(p);
      lab = fast_lab(t, p);
      cell = (size_t(bin_of(lab.x, 0.0f, 100.0f, bins_)) * size_t(bins_) +
              size_t(bin_of(lab.y, -128.0f, 128.0f, bins_))) *
                 size_t(bins_) +
             size_t(bin_of(lab.z, -128.0f, 128.0f, bins_));
      have_cell = true;
    }
    ++counts_[cell];
    // Sums in double: a bin may collect millions of pixels, whose float sum would drift.
    sums_[cell] += glm::dvec3(lab);
    ++pixels_;
  }
}

void LabHistogram::merge(const LabHistogram& other) {
  if (other.bins_ != bins_) throw InputError("histograms of different bin counts cannot be merged");
  for (size_t k = 0; k < counts_.size(); ++k) {
    counts_[k] += other.counts_[k];
    sums_[k] += other.sums_[k];
  }
  pixels_ += other.pixels_;
}

LabHistogram::Occupied LabHistogram::occupied() const {
  Occupied result;
  for (size_t k = 0; k < counts_.size(); ++k) {
    if (counts_[k] == 0) continue;
    result.colors.push_back(Lab(sums_[k] / double(counts_[k])));
    result.counts.push_back(double(counts_[k]));
  }
  return result;
}

}  // namespace relievo
