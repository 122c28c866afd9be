#include "penink/line_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relievo {

namespace {

constexpr size_t kMaxBins = size_t(1) << 16;

// Per covered pixel: its chart, line coordinate s and stretching factor.
struct PixelSample {
  uint32_t chart;
  float s;
  float rho;
};

std::vector<PixelSample> pixel_samples(const Canvas& canvas, const Mesh& mesh, const SurfaceDomain& domain,
                                       const std::vector<FaceFrame>& frames, const PixelProjection& projection,
                                       const std::vector<glm::vec2>& normals) {
  std::vector<PixelSample> samples;
  for (size_t i = 0; i < canvas.face.pixels.size(); ++i) {
    const int32_t f = canvas.face.pixels[i];
    if (f < 0) continue;
    const glm::vec3 b = canvas.barycentric.pixels[i];
    const glm::uvec3 t = mesh.triangles[size_t(f)];
    const std::array<glm::vec2, 3>& uv = domain.corner_uv[size_t(f)];
    const glm::vec3 p = b.x * mesh.positions[t.x] + b.y * mesh.positions[t.y] + b.z * mesh.positions[t.z];
    const glm::vec2 w = b.x * uv[0] + b.y * uv[1] + b.z * uv[2];
    const uint32_t chart = domain.face_chart[size_t(f)];
    const float rho = stretching_factor(image_jacobian(projection, p, frames[size_t(f)]), normals[chart]);
    samples.push_back({chart, glm::dot(normals[chart], w), rho});
  }
  return samples;
}

}  // namespace

float StretchTable::at(float s) const {
  const float k = std::floor((s - s_min) / bin);
  if (!(k >= 0.0f) || k >= float(rho_bar.size())) return 0.0f;
  return rho_bar[size_t(k)];
}

std::vector<StretchTable> stretch_tables(const Canvas& canvas, const Mesh& mesh, const SurfaceDomain& domain,
                                         const std::vector<FaceFrame>& frames,
                                         const PixelProjection& projection,
                                         const std::vector<glm::vec2>& normals) {
  const std::vector<PixelSample> samples = pixel_samples(canvas, mesh, domain, frames, projection, normals);
  const uint32_t charts = domain.chart_count;
  std::vector<float> lo(charts, std::numeric_limits<float>::infinity()), hi(charts, -lo[0]), rho_max(charts, 0.0f);
  std::vector<StretchTable> tables(charts);
  for (const PixelSample& p : samples) {
    lo[p.chart] = std::min(lo[p.chart], p.s);
    hi[p.chart] = std::max(hi[p.chart], p.s);
    rho_max[p.chart] = std::max(rho_max[p.chart], p.rho);
    tables[p.chart].rho_mean += p.rho;
    ++tables[p.chart].pixels;
  }
  for (uint32_t c = 0; c < charts; ++c) {
    StretchTable& table = tables[c];
    if (table.pixels == 0 || !(rho_max[c] > 0.0f)) {
      table = StretchTable{};
      continue;
    }
    table.rho_mean /= double(table.pixels);
    const float range = std::max(hi[c] - lo[c], 1e-12f);
    const size_t bins = std::clamp<size_t>(size_t(std::ceil(range * rho_max[c] * 4.0f)), 1, kMaxBins);
    table.bin = range / float(bins) * (1.0f + 1e-6f);
    table.s_min = lo[c];
    table.rho_bar.assign(bins, 0.0f);
  }
  for (const PixelSample& p : samples) {
    StretchTable& table = tables[p.chart];
    if (table.rho_bar.empty()) continue;
    const size_t k = std::min(table.rho_bar.size() - 1, size_t(std::max(0.0f, (p.s - table.s_min) / table.bin)));
    table.rho_bar[k] = std::max(table.rho_bar[k], p.rho);
  }
  // The sup along a line also sees its neighbours' samples: pixel centres fall between the bins.
  for (StretchTable& table : tables) {
    std::vector<float> widened = table.rho_bar;
    for (size_t k = 0; k < widened.size(); ++k) {
      if (k > 0) widened[k] = std::max(widened[k], table.rho_bar[k - 1]);
      if (k + 1 < widened.size()) widened[k] = std::max(widened[k], table.rho_bar[k + 1]);
    }
    table.rho_bar = std::move(widened);
  }
  return tables;
}

int max_filler_level(float spreading) {
  int level = 0;
  while (std::ldexp(1.0f, level) < spreading) ++level;  // 2^(ℓ+1−1) < σ
  return level;
}

namespace {

// Accumulated image distance D(s) = Σ ρ̄ · bin at the bin edges, for the filler midpoints.
std::vector<double> accumulated_distance(const StretchTable& table) {
  std::vector<double> d(table.rho_bar.size() + 1, 0.0);
  for (size_t k = 0; k < table.rho_bar.size(); ++k) d[k + 1] = d[k] + double(table.rho_bar[k]) * table.bin;
  return d;
}

double distance_at(const StretchTable& table, const std::vector<double>& d, float s) {
  const double x = std::clamp(double(s - table.s_min) / table.bin, 0.0, double(table.rho_bar.size()));
  const size_t k = std::min(size_t(x), table.rho_bar.size() - 1);
  return d[k] + (x - double(k)) * (d[k + 1] - d[k]);
}

float offset_at_distance(const StretchTable& table, const std::vector<double>& d, double target) {
  const size_t k = size_t(std::upper_bound(d.begin(), d.end(), target) - d.begin());
  const size_t bin = std::clamp<size_t>(k, 1, table.rho_bar.size()) - 1;
  const double span = d[bin + 1] - d[bin];
  const double t = span > 0.0 ? std::clamp((target - d[bin]) / span, 0.0, 1.0) : 0.5;
  return table.s_min + float((double(bin) + t) * table.bin);
}

// Level-0 lines by the stepping technique.
std::vector<float> stepped_offsets(const StretchTable& table, const LayoutParams& params) {
  std::vector<float> offsets;
  const float target = params.spreading * params.spacing, s_end = table.s_max();
  float s = table.s_min;
  while (s < s_end) {
    offsets.push_back(s);
    const float rho_i = table.at(s);
    const float delta = rho_i > 0.0f ? std::min(params.step_fraction * params.spacing / rho_i, table.bin) : table.bin;
    float travelled = 0.0f;
    while (travelled < target && s < s_end) {
      s += delta;
      travelled += table.at(s) * delta;
    }
  }
  return offsets;
}

}  // namespace

std::vector<HatchLine> layout_lines(const StretchTable& table, uint32_t chart, const LayoutParams& params) {
  std::vector<HatchLine> lines;
  if (table.rho_bar.empty()) return lines;
  if (params.constant) {
    const float step = params.spacing / float(table.rho_mean);
    if (!(step > 0.0f) || !std::isfinite(step)) return lines;
    for (float s = table.s_min + 0.5f * step; s < table.s_max(); s += step)
      lines.push_back({chart, s, 0, table.at(s)});
    return lines;
  }
  for (float s : stepped_offsets(table, params)) lines.push_back({chart, s, 0, table.at(s)});
  if (lines.empty()) return lines;  // a chart too small on screen for a line
  const std::vector<double> d = accumulated_distance(table);
  const int levels = max_filler_level(params.spreading);
  for (int level = 1; level <= levels; ++level) {
    std::vector<HatchLine> next;
    for (size_t i = 0; i + 1 < lines.size(); ++i) {
      next.push_back(lines[i]);
      const double a = distance_at(table, d, lines[i].offset), b = distance_at(table, d, lines[i + 1].offset);
      const float s = offset_at_distance(table, d, 0.5 * (a + b));
      if (s > lines[i].offset && s < lines[i + 1].offset) next.push_back({chart, s, level, table.at(s)});
    }
    next.push_back(lines.back());
    lines = std::move(next);
  }
  return lines;
}

float hatch_thickness(int level, float tone, float tone_max, float rho_ratio, float spreading,
                      float thickness_max) {
  if (!(tone_max > 0.0f) || !(tone > 0.0f)) return 0.0f;
  const float share = tone / tone_max * std::clamp(rho_ratio, 0.0f, 1.0f);
  if (level == 0) return std::min(thickness_max, spreading * share * thickness_max);
  const float filler = (spreading * share / std::ldexp(1.0f, level - 1) - 1.0f) * thickness_max;
  return std::clamp(filler, 0.0f, thickness_max);
}

}  // namespace relievo
