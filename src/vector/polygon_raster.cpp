#include "vector/polygon_raster.h"

#include <algorithm>
#include <cmath>

namespace relievo {

namespace {

constexpr int kSubScanlines = 4;

struct Edge {
  glm::vec2 a, b;  // a.y < b.y
  int winding;     // +1 downward in the polygon's order, -1 upward
};

struct Crossing {
  float x;
  int winding;
};

// Adds weight × the covered fraction of every pixel in [xa, xb) to cover (indexed from x0).
void add_span(float xa, float xb, float weight, int x0, std::vector<float>& cover) {
  const float lo = std::max(xa, float(x0)), hi = std::min(xb, float(x0) + float(cover.size()));
  if (!(hi > lo)) return;
  const int ia = int(std::floor(lo)), ib = int(std::floor(hi));
  if (ia == ib) {
    cover[size_t(ia - x0)] += (hi - lo) * weight;
    return;
  }
  cover[size_t(ia - x0)] += (float(ia + 1) - lo) * weight;
  for (int i = ia + 1; i < ib; ++i) cover[size_t(i - x0)] += weight;
  if (ib - x0 < int(cover.size())) cover[size_t(ib - x0)] += (hi - float(ib)) * weight;
}

}  // namespace

void fill_polygon(const std::vector<glm::vec2>& polygon, float ink, Image<float>* image) {
  const size_t n = polygon.size();
  if (n < 3 || image->empty()) return;
  std::vector<Edge> edges;
  edges.reserve(n);
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 p = polygon[i], q = polygon[(i + 1) % n];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    if (p.y == q.y) continue;
    edges.push_back(p.y < q.y ? Edge{p, q, 1} : Edge{q, p, -1});
  }
  const int x0 = std::max(0, int(std::floor(lo.x))), x1 = std::min(image->width - 1, int(std::floor(hi.x)));
  const int y0 = std::max(0, int(std::floor(lo.y))), y1 = std::min(image->height - 1, int(std::floor(hi.y)));
  if (x0 > x1 || y0 > y1) return;
  std::sort(edges.begin(), edges.end(), [](const Edge& e, const Edge& f) { return e.a.y < f.a.y; });
  std::vector<float> cover(size_t(x1 - x0 + 1));
  std::vector<const Edge*> active;
  std::vector<Crossing> crossings;
  size_t next = 0;
  const float weight = 1.0f / float(kSubScanlines);
  for (int y = y0; y <= y1; ++y) {
    // Edges that reach into this row join; those that ended above leave.
    while (next < edges.size() && edges[next].a.y < float(y + 1)) active.push_back(&edges[next++]);
    std::erase_if(active, [y](const Edge* e) { return e->b.y < float(y); });
    if (active.empty()) continue;
    std::fill(cover.begin(), cover.end(), 0.0f);
    for (int s = 0; s < kSubScanlines; ++s) {
      const float ys = float(y) + (float(s) + 0.5f) * weight;
      crossings.clear();
      for (const Edge* e : active)
        if (e->a.y <= ys && ys < e->b.y)
          crossings.push_back({e->a.x + (ys - e->a.y) * (e->b.x - e->a.x) / (e->b.y - e->a.y), e->winding});
      std::sort(crossings.begin(), crossings.end(),
                [](const Crossing& c, const Crossing& d) { return c.x < d.x; });
      int winding = 0;
      for (size_t k = 0; k + 1 < crossings.size(); ++k) {
        winding += crossings[k].winding;
        if (winding != 0) add_span(crossings[k].x, crossings[k + 1].x, weight, x0, cover);
      }
    }
    float* row = &(*image)(0, y);
    for (int x = x0; x <= x1; ++x) {
      const float a = std::min(cover[size_t(x - x0)], 1.0f);
      if (a > 0.0f) row[x] += a * (ink - row[x]);
    }
  }
}

std::vector<PixelSpan> even_odd_spans(const std::vector<glm::vec2>& polygon, int width, int height) {
  std::vector<PixelSpan> spans;
  if (polygon.size() < 3 || width <= 0 || height <= 0) return spans;
  float lo = INFINITY, hi = -INFINITY;
  for (const glm::vec2 p : polygon) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return spans;
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  }
  // Rows whose centres can meet the polygon: lo <= y + 0.5 < hi (clamped as floats: coordinates may be
  // far outside the grid).
  const float rows = float(height - 1);
  const int y0 = int(std::clamp(std::floor(lo), 0.0f, rows)), y1 = int(std::clamp(std::ceil(hi), 0.0f, rows));
  std::vector<float> xs;
  for (int y = y0; y <= y1; ++y) {
    const float yc = float(y) + 0.5f;
    xs.clear();
    for (size_t i = 0; i < polygon.size(); ++i) {
      const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      if ((a.y <= yc) == (b.y <= yc)) continue;
      const float x = a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y);
      xs.push_back(std::isnan(x) ? a.x : x);  // NaN only where float overflows (|coordinates| ~ 1e19+)
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int from = int(std::clamp(std::ceil(xs[k] - 0.5f), 0.0f, float(width)));
      const int to = int(std::clamp(std::ceil(xs[k + 1] - 0.5f), 0.0f, float(width)));
      if (from < to) spans.push_back({y, from, to});
    }
  }
  return spans;
}

Image<float> rasterize_drawing(const Drawing& drawing) {
  Image<float> image(drawing.width, drawing.height, 1.0f);
  for (const DrawingGroup& group : drawing.groups)
    for (const InkPolygon& polygon : group.polygons)
      fill_polygon(polygon.points, polygon.ink == Ink::white ? 1.0f : 0.0f, &image);
  return image;
}

Image<uint8_t> grey8(const Image<float>& image) {
  Image<uint8_t> out(image.width, image.height);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    out.pixels[i] = uint8_t(std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f));
  return out;
}

}  // namespace relievo
