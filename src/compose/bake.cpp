#include "compose/bake.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "core/srgb.h"

namespace relievo {
namespace {

// The relief's layers resampled to a map of width w (same relief rectangle), or copies when w matches.
struct Layers {
  Image<float> height;
  Image<glm::vec3> color;
  Image<uint8_t> painted;
};

struct LayerView {
  const Image<float>& height;
  const Image<glm::vec3>& color;
  const Image<uint8_t>& painted;
};

Layers resample(const Relief& relief, int w) {
  const int h = std::max(1, int(std::lround(double(w) * double(relief.aspect))));
  Layers out{Image<float>(w, h), Image<glm::vec3>(w, h), Image<uint8_t>(w, h)};
  const float cell = 1.0f / float(w);
  parallel_for(size_t(h), 0, [&](size_t row) {
    const int j = int(row);
    for (int i = 0; i < w; ++i) {
      const glm::vec2 xy((float(i) + 0.5f) * cell, relief.aspect - (float(j) + 0.5f) * cell);
      const glm::vec2 p = relief.relief_to_pixel(xy);
      out.height(i, j) = sample_bilinear(relief.height, p);
      out.color(i, j) = sample_bilinear(relief.color, p);
      out.painted(i, j) = relief.painted.clamped(int(std::floor(p.x)), int(std::floor(p.y)));
    }
  });
  return out;
}

}  // namespace

glm::vec3 height_field_normal(const Image<float>& height, float cell, int i, int j) {
  const int im = std::max(i - 1, 0), ip = std::min(i + 1, height.width - 1);
  const int jm = std::max(j - 1, 0), jp = std::min(j + 1, height.height - 1);
  const float dx = ip > im ? (height(ip, j) - height(im, j)) / (float(ip - im) * cell) : 0.0f;
  const float dy = jp > jm ? (height(i, jm) - height(i, jp)) / (float(jp - jm) * cell) : 0.0f;
  return glm::normalize(glm::vec3(-dx, -dy, 1.0f));
}

ReliefMaps bake(const Relief& relief, const BakeParams& params) {
  Stopwatch clock;
  if (relief.height.empty() || relief.cell <= 0.0f) throw InputError("bake", "empty relief");
  if (params.resolution < 0) throw InputError("bake", "negative map resolution");
  // The relief's own layers, or resampled ones for another map width.
  const int width = params.resolution > 0 ? params.resolution : relief.height.width;
  Layers resampled;
  if (width != relief.height.width) resampled = resample(relief, width);
  const bool own = width == relief.height.width;
  const LayerView layers{own ? relief.height : resampled.height, own ? relief.color : resampled.color,
                         own ? relief.painted : resampled.painted};
  const int w = layers.height.width, h = layers.height.height;

  ReliefMaps maps;
  maps.cell = 1.0f / float(w);
  maps.aspect = relief.aspect;
  float max_height = 0.0f;
  for (float v : layers.height.pixels) max_height = std::max(max_height, v);
  maps.height_scale = max_height > 0.0f ? max_height : 1.0f;
  maps.height = Image<uint16_t>(w, h);
  maps.normal = Image<Rgb8>(w, h);
  maps.albedo = Image<Rgb8>(w, h);
  maps.painted = layers.painted;

  const float to_unit = 1.0f / maps.height_scale;
  parallel_for(size_t(h), 0, [&](size_t row) {
    const int j = int(row);
    for (int i = 0; i < w; ++i) {
      const float unit = std::clamp(layers.height(i, j) * to_unit, 0.0f, 1.0f);
      maps.height(i, j) = uint16_t(std::lround(unit * 65535.0f));
      const glm::vec3 n = height_field_normal(layers.height, maps.cell, i, j);
      maps.normal(i, j) = to_rgb8((n + 1.0f) * 0.5f);
      maps.albedo(i, j) = to_srgb8(layers.color(i, j));
    }
  });

  double sum = 0.0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float value = maps.height_at(i, j);
      maps.report.height_max = std::max(maps.report.height_max, value);
      if (!maps.painted(i, j)) continue;
      ++maps.report.painted_pixels;
      sum += value;
    }
  maps.report.width = w;
  maps.report.height = h;
  maps.report.height_scale = maps.height_scale;
  maps.report.height_mean =
      maps.report.painted_pixels ? float(sum / double(maps.report.painted_pixels)) : 0.0f;
  maps.report.ms = clock.elapsed_ms();
  return maps;
}

void write_relief_maps(const ReliefMaps& maps, const std::filesystem::path& folder) {
  write_png16(folder / "height.png", maps.height);
  write_png(folder / "normal.png", maps.normal);
  write_png(folder / "albedo.png", maps.albedo);
}

}  // namespace relievo
