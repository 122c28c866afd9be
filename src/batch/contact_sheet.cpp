#include "batch/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "core/error.h"

namespace relievo {

namespace fs = std::filesystem;

fs::path job_picture(const fs::path& folder) {
  for (const char* name : {"preview.png", "lineart.png", "penink.png", "sketch.png", "shade.png", "strokes.png"}) {
    std::error_code ec;
    if (fs::is_regular_file(folder / name, ec)) return folder / name;
  }
  return {};
}

Image<Rgb8> thumbnail(const Image<Rgba8>& image, int tile, Rgb8 paper) {
  if (image.empty()) return {};
  const double scale = std::min(1.0, double(tile) / double(std::max(image.width, image.height)));
  const int w = std::max(1, int(std::lround(image.width * scale))), h = std::max(1, int(std::lround(image.height * scale)));
  Image<Rgb8> out(w, h, paper);
  const glm::dvec3 back(paper);
  for (int y = 0; y < h; ++y) {
    const int y0 = y * image.height / h, y1 = std::max(y0 + 1, (y + 1) * image.height / h);
    for (int x = 0; x < w; ++x) {
      const int x0 = x * image.width / w, x1 = std::max(x0 + 1, (x + 1) * image.width / w);
      glm::dvec3 sum(0.0);
      for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx) {
          const Rgba8 p = image(sx, sy);
          const double a = p.a / 255.0;
          sum += glm::dvec3(p.r, p.g, p.b) * a + back * (1.0 - a);
        }
      const glm::dvec3 mean = sum / double((x1 - x0) * (y1 - y0));
      out(x, y) = Rgb8(glm::clamp(glm::round(mean), 0.0, 255.0));
    }
  }
  return out;
}

Image<Rgb8> contact_sheet(const std::vector<fs::path>& pictures, const ContactSheetParams& params) {
  const int n = int(pictures.size());
  const int columns = std::max(1, int(std::ceil(std::sqrt(double(n)))));
  const int rows = std::max(1, (n + columns - 1) / columns);
  const int cell = params.tile + params.gap;
  Image<Rgb8> sheet(columns * cell + params.gap, rows * cell + params.gap, params.paper);
  for (int i = 0; i < n; ++i) {
    const int cx = params.gap + (i % columns) * cell, cy = params.gap + (i / columns) * cell;
    Image<Rgb8> thumb;
    if (!pictures[size_t(i)].empty()) {
      try {
        thumb = thumbnail(read_png_rgba(pictures[size_t(i)]), params.tile, params.paper);
      } catch (const InputError&) {
        thumb = {};  // an unreadable picture shows as a missing one
      }
    }
    if (thumb.empty()) {
      for (int y = 0; y < params.tile; ++y)
        for (int x = 0; x < params.tile; ++x) sheet(cx + x, cy + y) = params.missing;
      continue;
    }
    const int ox = cx + (params.tile - thumb.width) / 2, oy = cy + (params.tile - thumb.height) / 2;
    for (int y = 0; y < thumb.height; ++y)
      for (int x = 0; x < thumb.width; ++x) sheet(ox + x, oy + y) = thumb(x, y);
  }
  return sheet;
}

}  // namespace relievo
