#include "palette/chart_swatch.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "core/srgb.h"

namespace relievo {
namespace {

void draw_strip(const ColorChart& chart, int strip_height, Image<Rgb8>* image) {
  const size_t n = chart.colors.size();
  std::vector<double> widths(n);
  for (size_t k = 0; k < n; ++k) widths[k] = std::max(double(chart.colors[k].weight), 0.25 / double(n));
  const double total = std::accumulate(widths.begin(), widths.end(), 0.0);
  double x0 = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const double x1 = x0 + widths[k] / total * double(image->width);
    const Rgb8 color = to_srgb8(linear_in_gamut(chart.colors[k].lab));
    for (int y = 0; y < strip_height; ++y)
      for (int x = int(std::lround(x0)); x < std::min(int(std::lround(x1)), image->width); ++x)
        (*image)(x, y) = color;
    x0 = x1;
  }
}

void draw_scatter(const ColorChart& chart, int top, Image<Rgb8>* image) {
  const int height = image->height - top;
  const float scale = 0.5f * float(std::min(image->width, height)) / 110.0f;  // pixels per Lab unit
  const glm::vec2 centre(0.5f * float(image->width), float(top) + 0.5f * float(height));
  const Rgb8 axis(128, 128, 128);
  for (int x = 0; x < image->width; ++x) (*image)(x, int(centre.y)) = axis;
  for (int y = top; y < image->height; ++y) (*image)(int(centre.x), y) = axis;
  std::vector<size_t> order(chart.colors.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return chart.colors[a].lab.x < chart.colors[b].lab.x; });
  for (size_t k : order) {
    const ChartColor& c = chart.colors[k];
    const glm::vec2 p = centre + scale * glm::vec2(c.lab.y, -c.lab.z);
    const float radius = 4.0f + 28.0f * std::sqrt(std::max(c.weight, 0.0f));
    const Rgb8 fill = to_srgb8(linear_in_gamut(c.lab));
    for (int y = std::max(top, int(p.y - radius - 2)); y < std::min(image->height, int(p.y + radius + 2));
         ++y)
      for (int x = std::max(0, int(p.x - radius - 2)); x < std::min(image->width, int(p.x + radius + 2));
           ++x) {
        const float d = glm::length(glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - p);
        if (d <= radius) (*image)(x, y) = d > radius - 1.5f ? Rgb8(40, 40, 40) : fill;
      }
  }
}

}  // namespace

Image<Rgb8> chart_swatch(const ColorChart& chart, int width, int height) {
  if (chart.empty()) throw InputError("the chart has no colours to draw");
  if (width < 16 || height < 16) throw InputError("a swatch needs at least 16 x 16 pixels");
  Image<Rgb8> image(width, height, Rgb8(224, 224, 224));
  const int strip = std::max(1, height * 2 / 5);
  draw_strip(chart, strip, &image);
  draw_scatter(chart, strip, &image);
  return image;
}

}  // namespace relievo
