#include "form/form_balance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "form/gradient_field.h"

namespace relievo {

namespace {

void check(const Image<uint8_t>& covered, const FormBalanceParams& params, const Image<float>* base) {
  const auto fail = [](const std::string& why) { throw InputError("form balance", why); };
  if (!base || base->empty() || covered.empty()) fail("empty base or coverage");
  if (covered.width != base->width || covered.height != base->height) fail("coverage and base differ in size");
  if (!(params.amount >= 0.0f && params.amount <= 1.0f)) fail("amount must lie in [0, 1]");
  if (!(params.radius > 0.0f) || !std::isfinite(params.radius)) fail("radius must be positive");
  if (!(params.ramp > 0.0f && params.ramp <= 1.0f)) fail("ramp must lie in (0, 1]");
  if (params.coarsening < 1) fail("coarsening must be at least 1");
  if (!std::isfinite(params.depth)) fail("depth must be finite");
}

constexpr size_t kVolumeChunks = 8;  // fixed, so the sums do not depend on the thread count
constexpr int kBandRows = 32;        // canvas rows per work item of the per-pixel passes

// The paint volume above the canvas in each cell of the coarse grid (relief units³): every triangle's
// volume goes to the cell under its centroid. The meshes are split into a fixed number of chunks, each
// summed into its own grid on any thread, the grids then added in chunk order.
Image<float> paint_volume(std::span<const StrokeMesh> meshes, int canvas_width, int canvas_height, int factor,
                          int cells_x, int cells_y) {
  std::vector<Image<float>> parts(kVolumeChunks);
  const float to_pixel = float(canvas_width), to_cell = 1.0f / float(factor);
  const float aspect = float(canvas_height) / float(canvas_width);
  parallel_for(kVolumeChunks, 0, [&](size_t chunk) {
    Image<float>& volume = parts[chunk];
    volume.reset(cells_x, cells_y, 0.0f);
    const size_t first = meshes.size() * chunk / kVolumeChunks, last = meshes.size() * (chunk + 1) / kVolumeChunks;
    for (size_t m = first; m < last; ++m)
      for (const glm::uvec3& t : meshes[m].triangles) {
        const glm::vec3 &a = meshes[m].positions[t.x], &b = meshes[m].positions[t.y], &c = meshes[m].positions[t.z];
        const float area = 0.5f * std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
        const float z = std::max(0.0f, (a.z + b.z + c.z) * (1.0f / 3.0f));
        const float px = (a.x + b.x + c.x) * (1.0f / 3.0f) * to_pixel * to_cell;
        const float py = (aspect - (a.y + b.y + c.y) * (1.0f / 3.0f)) * to_pixel * to_cell;
        if (!(px >= 0.0f && py >= 0.0f && px < float(cells_x) && py < float(cells_y))) continue;
        volume(int(px), int(py)) += area * z;
      }
  });
  Image<float> volume = std::move(parts[0]);
  for (size_t chunk = 1; chunk < kVolumeChunks; ++chunk)
    for (size_t k = 0; k < volume.pixels.size(); ++k) volume.pixels[k] += parts[chunk].pixels[k];
  return volume;
}

// Covered canvas pixels per coarse cell, a row of cells per work item.
Image<float> covered_count(const Image<uint8_t>& covered, int factor, int cells_x, int cells_y) {
  Image<float> count(cells_x, cells_y, 0.0f);
  parallel_for(size_t(cells_y), 0, [&](size_t row) {
    const int y_end = std::min(covered.height, int(row + 1) * factor);
    for (int y = int(row) * factor; y < y_end; ++y)
      for (int x = 0; x < covered.width; ++x)
        if (covered(x, y)) count(x / factor, int(row)) += 1.0f;
  });
  return count;
}

// The extremes of the smoothed thickness over the covered pixels and of the balanced base.
struct BandExtremes {
  float thickness_min = std::numeric_limits<float>::max();
  float thickness_max = 0.0f;
  float base_max = 0.0f;
};

// b ← max(0, b + amount · min(1, b / ramp) · (mean − T)) over the covered pixels, by bands of rows.
BandExtremes balance_pixels(const Image<uint8_t>& covered, const Image<float>& smooth, int factor, float mean,
                            float amount, float ramp, Image<float>* base) {
  const size_t bands = size_t((base->height + kBandRows - 1) / kBandRows);
  std::vector<BandExtremes> extremes(bands);
  const float to_cell = 1.0f / float(factor);
  parallel_for(bands, 0, [&](size_t band) {
    BandExtremes& e = extremes[band];
    const int y_end = std::min(base->height, int(band + 1) * kBandRows);
    for (int y = int(band) * kBandRows; y < y_end; ++y)
      for (int x = 0; x < base->width; ++x) {
        if (!covered(x, y)) continue;
        const float t = sample_bilinear(smooth, {(float(x) + 0.5f) * to_cell, (float(y) + 0.5f) * to_cell});
        e.thickness_min = std::min(e.thickness_min, t);
        e.thickness_max = std::max(e.thickness_max, t);
        float& b = (*base)(x, y);
        b = std::max(0.0f, b + amount * std::min(1.0f, b / ramp) * (mean - t));
        e.base_max = std::max(e.base_max, b);
      }
  });
  BandExtremes all;
  for (const BandExtremes& e : extremes) {
    all.thickness_min = std::min(all.thickness_min, e.thickness_min);
    all.thickness_max = std::max(all.thickness_max, e.thickness_max);
    all.base_max = std::max(all.base_max, e.base_max);
  }
  return all;
}

}  // namespace

FormBalanceReport balance_form(std::span<const StrokeMesh> meshes, const Image<uint8_t>& covered,
                               const FormBalanceParams& params, Image<float>* base) {
  check(covered, params, base);
  const Stopwatch clock;
  FormBalanceReport report;
  const int w = base->width, h = base->height, f = params.coarsening;
  const int cells_x = (w + f - 1) / f, cells_y = (h + f - 1) / f;
  const Image<float> count = covered_count(covered, f, cells_x, cells_y);
  Image<float> thickness = paint_volume(meshes, w, h, f, cells_x, cells_y);
  Image<uint8_t> mask(cells_x, cells_y, 0);
  const float pixel_area = 1.0f / (float(w) * float(w));  // relief units² per canvas pixel
  double volume_sum = 0.0, area_sum = 0.0;
  for (size_t k = 0; k < thickness.pixels.size(); ++k) {
    volume_sum += thickness.pixels[k];
    area_sum += double(count.pixels[k]) * pixel_area;
    mask.pixels[k] = count.pixels[k] > 0.0f;
    thickness.pixels[k] = mask.pixels[k] ? thickness.pixels[k] / (count.pixels[k] * pixel_area) : 0.0f;
  }
  float base_max = 0.0f;
  for (const float b : base->pixels) base_max = std::max(base_max, b);
  if (params.amount == 0.0f || !(volume_sum > 0.0) || !(area_sum > 0.0) || !(base_max > 0.0f)) {
    report.ms = clock.elapsed_ms();
    return report;
  }
  const float mean = float(volume_sum / area_sum);
  Image<float> smooth = masked_gaussian_blur(thickness, mask, params.radius * float(w) / float(f));
  for (size_t k = 0; k < smooth.pixels.size(); ++k)
    if (!mask.pixels[k]) smooth.pixels[k] = mean;  // neutral where the model is absent

  const BandExtremes e =
      balance_pixels(covered, smooth, f, mean, params.amount, params.ramp * base_max, base);
  report.mean_thickness = mean;
  report.min_thickness = e.thickness_min;
  report.max_thickness = e.thickness_max;
  if (params.depth > 0.0f && e.base_max > 0.0f) {
    const float scale = params.depth / e.base_max;
    for (float& b : base->pixels) b *= scale;
  }
  report.ms = clock.elapsed_ms();
  return report;
}

}  // namespace relievo
